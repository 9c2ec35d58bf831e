#pragma once
// ExactSum: a sum of doubles that is exact, so that it does not depend on the order of its
// terms: the same bits for any thread count, any split of the terms among threads (and,
// later, ranks) and any SIMD path. A long fixed-point accumulator (Kulisch's idea): the
// value is sum_i digit[i] 2^(digitBits i + lowest), each digit an int64 holding
// digitBits = 32 bits and room for carries. A double's 53-bit mantissa, shifted to its
// place, touches three digits; adding is three integer additions. Terms below 2^lowest
// (1e-39) lose their bits below it by truncation toward zero, the same wherever they come,
// so that the sum is still order-free. A term that is not finite, or of 2^highest (3e38) and
// above, makes the sum invalid (its value NaN) for good: a sum is added inside OpenMP
// regions, where an exception would end the process, and a run that blows up is reported
// by its own guard (sim/motion_check.hpp).
// Written here because no Debian package offers exact summation.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace demcrete {

__extension__ using ExactSumWide = unsigned __int128;

class ExactSum {
 public:
  static constexpr int digitBits = 32;
  static constexpr int lowest = -128;  // the weight of the lowest bit: 2^-128
  static constexpr int digits = 10;    // up to 2^(lowest + 32 digits - 1) = 2^191 in all
  // a term must stay under 2^highest, so that its three digits are inside the sum
  static constexpr int highest = lowest + digitBits * (digits - 2);
  // additions between carries: each leaves under 2^32 in a digit, an int64 holds 2^62
  static constexpr std::uint32_t addsBeforeCarry = 1u << 30;

  void add(double x) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    const int exponent = int((bits >> 52) & 0x7FF);
    if (exponent == 0x7FF) {
      invalid_ = true;
      return;
    }
    std::uint64_t mantissa = bits & ((std::uint64_t(1) << 52) - 1);
    if (exponent != 0) mantissa |= std::uint64_t(1) << 52;
    if (mantissa == 0) return;
    // x = +-mantissa 2^(max(exponent, 1) - 1075); its lowest bit's place in the sum:
    int place = (exponent == 0 ? 1 : exponent) - 1075 - lowest;
    if (place < 0) {
      if (place <= -53) return;
      mantissa >>= -place;
      place = 0;
      if (mantissa == 0) return;
    }
    if (place + 53 > highest - lowest) {
      invalid_ = true;
      return;
    }
    const int digit = place / digitBits, shift = place % digitBits;
    const ExactSumWide v = ExactSumWide(mantissa) << shift;
    const auto d0 = std::int64_t(std::uint64_t(v) & 0xFFFFFFFFu);
    const auto d1 = std::int64_t(std::uint64_t(v >> 32) & 0xFFFFFFFFu);
    const auto d2 = std::int64_t(std::uint64_t(v >> 64));
    if (bits >> 63) {
      digit_[digit] -= d0;
      digit_[digit + 1] -= d1;
      digit_[digit + 2] -= d2;
    } else {
      digit_[digit] += d0;
      digit_[digit + 1] += d1;
      digit_[digit + 2] += d2;
    }
    if (++adds_ == addsBeforeCarry) carry();
  }

  void add(const ExactSum& other) {
    ExactSum o = other;
    o.carry();
    carry();
    for (int i = 0; i < digits; ++i) digit_[i] += o.digit_[i];
    invalid_ = invalid_ || o.invalid_;
    carry();
  }

  // a term was not finite or too large: the value is NaN
  bool invalid() const { return invalid_; }

  ExactSum& operator+=(double x) {
    add(x);
    return *this;
  }
  ExactSum& operator+=(const ExactSum& o) {
    add(o);
    return *this;
  }

  // the sum, rounded: from the canonical digits (carry()), so equal sums give equal bits
  double value() const {
    if (invalid_) return std::numeric_limits<double>::quiet_NaN();
    ExactSum c = *this;
    c.carry();
    double v = 0;
    for (int i = digits - 1; i >= 0; --i)
      v += std::ldexp(double(c.digit_[i]), lowest + digitBits * i);
    return v;
  }

  // the canonical digits: every one but the last in [0, 2^32), the last signed; equal sums
  // have equal digits (what a checkpoint stores, with invalid())
  std::array<std::int64_t, digits> canonical() const {
    ExactSum c = *this;
    c.carry();
    return c.digit_;
  }
  // digits that canonical() could have returned (what a checkpoint's reader checks first)
  static bool isCanonical(const std::array<std::int64_t, digits>& d) {
    for (int i = 0; i + 1 < digits; ++i)
      if (d[i] < 0 || d[i] >= (std::int64_t(1) << digitBits)) return false;
    return d[digits - 1] > -(std::int64_t(1) << 62) && d[digits - 1] < (std::int64_t(1) << 62);
  }
  static ExactSum fromCanonical(const std::array<std::int64_t, digits>& d, bool invalid = false) {
    ExactSum s;
    s.digit_ = d;
    s.invalid_ = invalid;
    return s;
  }

  friend bool operator==(const ExactSum& a, const ExactSum& b) {
    return a.invalid_ == b.invalid_ && a.canonical() == b.canonical();
  }

 private:
  void carry() {
    for (int i = 0; i + 1 < digits; ++i) {
      const std::int64_t high = digit_[i] >> digitBits;  // floor division by 2^32
      digit_[i] -= high * (std::int64_t(1) << digitBits);
      digit_[i + 1] += high;
    }
    adds_ = 0;
  }

  std::array<std::int64_t, digits> digit_{};
  std::uint32_t adds_ = 0;
  bool invalid_ = false;
};

}  // namespace demcrete
