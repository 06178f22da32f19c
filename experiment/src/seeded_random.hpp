// Reproducible randomness for plans and simulated observers.
//
// std::shuffle and the std:: distributions are implementation-defined, so the same seed could
// give different plans with another standard library. std::mt19937_64 itself is fully
// specified; on top of it we draw bounded integers by rejection (unbiased) and shuffle with our
// own Fisher-Yates, so a plan is the same bytes everywhere.
#pragma once
#include <cstdint>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

namespace vl::detail {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}
  /// Uniform integer in [0, n), n > 0; rejection sampling removes the modulo bias.
  std::uint64_t below(std::uint64_t n);
  /// Uniform double in [0, 1) from the top 53 bits.
  double unit();
  template <class T>
  void shuffle(std::vector<T>& v) {
    // Fisher-Yates (Knuth, TAOCP vol. 2, Algorithm P), from the back.
    for (std::size_t i = v.size(); i > 1; --i) {
      const std::size_t j = static_cast<std::size_t>(below(i));
      std::swap(v[i - 1], v[j]);
    }
  }

 private:
  std::mt19937_64 engine_;
};

/// A 64-bit seed derived from a base seed and a name (FNV-1a of the name, mixed by splitmix64),
/// so that each simulated participant has its own stream whatever others are simulated.
std::uint64_t derive_seed(std::uint64_t base, std::string_view name);

}  // namespace vl::detail
