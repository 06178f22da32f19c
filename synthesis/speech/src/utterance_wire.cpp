#include "utterance_wire.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace vl::espeak::wire {
namespace {

void put(std::string& out, const void* data, std::size_t n) { out.append(static_cast<const char*>(data), n); }

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  void get(void* data, std::size_t n) {
    if (bytes_.size() - pos_ < n) throw std::runtime_error("espeak-ng: truncated answer from the synthesis process");
    std::memcpy(data, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::uint64_t count() {
    std::uint64_t n = 0;
    get(&n, sizeof n);
    if (n > bytes_.size()) throw std::runtime_error("espeak-ng: malformed answer from the synthesis process");
    return n;
  }

 private:
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string encode(const Utterance& u) {
  std::string out;
  const std::uint64_t n_samples = u.samples.size(), n_events = u.events.size();
  put(out, &n_samples, sizeof n_samples);
  put(out, u.samples.data(), u.samples.size() * sizeof(std::int16_t));
  put(out, &n_events, sizeof n_events);
  for (const PhonemeEvent& e : u.events) {
    const std::uint64_t len = e.mnemonic.size();
    put(out, &len, sizeof len);
    put(out, e.mnemonic.data(), e.mnemonic.size());
    put(out, &e.start_s, sizeof e.start_s);
  }
  return out;
}

Utterance decode(const std::string& bytes, int sample_rate_hz) {
  Reader r(bytes);
  Utterance u;
  u.sample_rate_hz = sample_rate_hz;
  u.samples.resize(r.count());
  r.get(u.samples.data(), u.samples.size() * sizeof(std::int16_t));
  u.events.resize(r.count());
  for (PhonemeEvent& e : u.events) {
    e.mnemonic.resize(r.count());
    r.get(e.mnemonic.data(), e.mnemonic.size());
    r.get(&e.start_s, sizeof e.start_s);
  }
  return u;
}

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    // send() on a socket with MSG_NOSIGNAL: a peer that died gives EPIPE, not a SIGPIPE that
    // would kill this process; plain write() for pipes.
    ssize_t k = ::send(fd, p, n, MSG_NOSIGNAL);
    if (k < 0 && errno == ENOTSOCK) k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = ::read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k == 0) errno = 0;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

bool read_to_end(int fd, std::string& out) {
  char chunk[65536];
  for (;;) {
    const ssize_t k = ::read(fd, chunk, sizeof chunk);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) return false;
    if (k == 0) return true;
    out.append(chunk, static_cast<std::size_t>(k));
  }
}

}  // namespace vl::espeak::wire
