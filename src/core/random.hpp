#pragma once
// Random: xoshiro256** (Blackman & Vigna 2018) seeded through splitmix64. Our own so that a
// seed gives the same bits with any compiler and standard library (std::uniform_real_
// distribution is implementation-defined); uniform doubles take the top 53 bits.
#include <cstdint>

namespace demcrete {

// splitmix64 (Steele, Lea & Flood 2014): one step of the seed expander
constexpr std::uint64_t splitMix64(std::uint64_t& state) {
  state += 0x9e3779b97f4a7c15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Random {
 public:
  constexpr explicit Random(std::uint64_t seed) {
    for (std::uint64_t& word : s_) word = splitMix64(seed);
  }

  // the next 64 random bits
  constexpr std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // uniform in [0, 1), a multiple of 2^-53
  constexpr double uniform() {
    constexpr double unit = 1.0 / 9007199254740992.0;  // 2^-53
    return static_cast<double>(next() >> 11) * unit;
  }

  // uniform in [lo, hi)
  constexpr double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4] = {};
};

}  // namespace demcrete
