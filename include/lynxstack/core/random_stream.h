#pragma once

// A seeded random stream whose every draw is specified bit for bit: the
// engine is std::mt19937_64 (fully specified by the standard) and the
// distributions are written here, because std::uniform_real_distribution and
// friends are implementation-defined. The same seed gives the same numbers
// with any standard library.

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace lynxstack {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : engine_(seed) {}

  // Uniform on [0, 1), 53 random bits.
  double Uniform01() { return double(engine_() >> 11) * 0x1.0p-53; }
  // Uniform on [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  // Uniform integer on [0, n), n > 0, without modulo bias (rejection).
  std::uint64_t UniformIndex(std::uint64_t n);
  // Standard normal, by the Box-Muller transform.
  double Gaussian();

  // Fisher-Yates shuffle.
  template <typename T>
  void Shuffle(std::vector<T>& items) {
    for (std::size_t i = items.size(); i > 1; --i) {
      std::swap(items[i - 1], items[UniformIndex(i)]);
    }
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace lynxstack
