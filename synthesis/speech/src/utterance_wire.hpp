// How an Utterance crosses a pipe between the espeak-ng processes (espeak_engine.cpp): samples
// (count, then int16s), then events (count, then per event the mnemonic's length and bytes and
// its start in seconds), all in the machine's own byte order (both ends are the same program).
// Internal to vl_speech.
#pragma once
#include <string>

#include "visemelab/speech/espeak_engine.hpp"

namespace vl::espeak::wire {

std::string encode(const Utterance& u);

/// Throws std::runtime_error if the bytes are truncated or malformed.
Utterance decode(const std::string& bytes, int sample_rate_hz);

/// Whole reads and writes on a blocking file descriptor, retried on EINTR; false on end of file
/// or error (errno tells which, 0 for end of file).
bool write_all(int fd, const void* data, std::size_t n);
bool read_all(int fd, void* data, std::size_t n);
/// Everything up to end of file, retried on EINTR; false on a read error (what was read so far
/// is in `out`).
bool read_to_end(int fd, std::string& out);

}  // namespace vl::espeak::wire
