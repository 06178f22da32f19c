// What every fuzz target shares: the rule for exceptions, a scratch folder for parsers that read
// files by path, and splitting one input into several files.
//
// The rule (docs/testing in README.md, "Sanitizers and fuzzing"): bad input must end in
// vl::InputError and nothing else. parse_or_input_error() swallows InputError; any other
// exception escapes LLVMFuzzerTestOneInput, std::terminate aborts, and libFuzzer saves the input
// as a crash. Crashes, leaks (LeakSanitizer), UB (UBSan, not recoverable) and hangs (-timeout)
// are findings too.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "visemelab/common/error.hpp"

namespace vl::fuzz {

/// VISEMELAB_FUZZ_VERBOSE=1 prints each InputError (to see why a seed does not parse:
/// `VISEMELAB_FUZZ_VERBOSE=1 build-fuzz/fuzz/fuzz_plan fuzz/corpus/plan/*`).
template <class F>
void parse_or_input_error(F&& parse) {
  try {
    parse();
  } catch (const vl::InputError& e) {
    // the expected answer to bad input
    static const bool verbose = std::getenv("VISEMELAB_FUZZ_VERBOSE") != nullptr;
    if (verbose) std::cerr << "InputError: " << e.what() << "\n";
  }
}

inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A folder of this process's own (under /dev/shm when it exists: the targets write a file per
/// input), removed at exit. write() replaces a file and returns its path.
class Scratch {
 public:
  static Scratch& get();
  std::filesystem::path write(const std::string& name, std::string_view content) const;
  const std::filesystem::path& dir() const { return dir_; }
  /// Removes everything written so far (inputs must not see the previous input's files).
  void clear() const;

 private:
  Scratch();
  ~Scratch();
  std::filesystem::path dir_;
};

/// Splits a multi-file input at lines "=====" (the separator line itself is dropped). Returns
/// exactly `parts` pieces: missing ones are empty, surplus separators stay in the last piece.
std::vector<std::string_view> split_parts(std::string_view input, std::size_t parts);

}  // namespace vl::fuzz
