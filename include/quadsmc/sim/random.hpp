// quadsmc: seeded random numbers that are the same on every platform: splitmix64 to derive
// seeds, xoshiro256** for the stream, Box-Muller on 53-bit uniforms for normal draws
// (std::normal_distribution differs between standard libraries).
#pragma once

#include <cmath>
#include <cstdint>

namespace quadsmc {

/// Output `index` (0, 1, 2, ...) of the splitmix64 sequence that starts at `seed`: a seed for
/// stream `index` of a campaign, a function of (seed, index) only.
inline std::uint64_t splitmix64(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) {
    for (std::uint64_t i = 0; i < 4; ++i) state_[i] = splitmix64(seed, i);
  }

  /// Uniform in [0, 1).
  double uniform() { return double(next_u64() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// A whole number in [0, n), n > 0.
  int index(int n) {
    const int i = int(uniform() * double(n));
    return i < n ? i : n - 1;
  }
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }

  /// Standard normal sample.
  double normal() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // in (0, 1]
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 6.283185307179586476925 * u2;
    spare_ = radius * std::sin(angle);
    have_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t next_u64() {  // xoshiro256**
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  std::uint64_t state_[4];
  double spare_ = 0;
  bool have_spare_ = false;
};

}  // namespace quadsmc
