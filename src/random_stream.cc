#include "lynxstack/core/random_stream.h"

#include <cmath>
#include <limits>

namespace lynxstack {

std::uint64_t RandomStream::UniformIndex(std::uint64_t n) {
  // Accept draws below the largest multiple of n, then reduce.
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t limit = max - (max % n + 1) % n;
  std::uint64_t draw = engine_();
  while (draw > limit) draw = engine_();
  return draw % n;
}

double RandomStream::Gaussian() {
  // 1 - U is in (0, 1], so the log is finite.
  const double u1 = 1.0 - Uniform01();
  const double u2 = Uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace lynxstack
