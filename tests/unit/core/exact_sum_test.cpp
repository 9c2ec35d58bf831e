// ExactSum: exact, so the order and split of the terms change no bit; checked against sums
// known exactly (integers, powers of two) and against a shuffled and split summation.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/exact_sum.hpp"

namespace demcrete {
namespace {

TEST(ExactSum, KeepsWhatDoublesLose) {
  ExactSum s;
  s.add(1e20);
  s.add(1.0);
  s.add(-1e20);
  EXPECT_EQ(s.value(), 1.0);  // a double sum gives 0
  ExactSum t;
  for (int i = 0; i < 10; ++i) t.add(0.1);
  t.add(-1.0);
  // ten times the double nearest 0.1, less 1: 5.55e-17 exactly (0.1 is 1/10 + 5.55e-18)
  EXPECT_NEAR(t.value(), 5.551115123125783e-17, 1e-30);
}

TEST(ExactSum, TheSameBitsInAnyOrderAndAnySplit) {
  std::mt19937_64 random(7);
  std::vector<double> terms;
  for (int i = 0; i < 20000; ++i) {
    const double size = std::ldexp(1.0, int(random() % 120) - 80);
    terms.push_back((random() % 2 ? 1.0 : -1.0) * size * (1.0 + double(random() % 1000) / 7.0));
  }
  ExactSum whole;
  for (double t : terms) whole.add(t);
  for (int round = 0; round < 5; ++round) {
    std::shuffle(terms.begin(), terms.end(), random);
    const std::size_t split = random() % terms.size();
    ExactSum a, b;
    for (std::size_t i = 0; i < terms.size(); ++i) (i < split ? a : b).add(terms[i]);
    a.add(b);
    EXPECT_EQ(a, whole);
    EXPECT_EQ(a.value(), whole.value());
  }
  // a double sum does depend on the order (so the check above can fail)
  double forward = 0, backward = 0;
  for (double t : terms) forward += t;
  for (auto it = terms.rbegin(); it != terms.rend(); ++it) backward += *it;
  EXPECT_NE(forward, backward);
}

TEST(ExactSum, SumsOfIntegersAreExact) {
  ExactSum s;
  long long expected = 0;
  for (long long i = -5000; i < 7000; ++i) {
    s.add(double(i * 977));
    expected += i * 977;
  }
  EXPECT_EQ(s.value(), double(expected));
}

TEST(ExactSum, CanonicalDigitsRoundTrip) {
  ExactSum s;
  s.add(-3.25e-30);
  s.add(12345.678);
  const ExactSum back = ExactSum::fromCanonical(s.canonical());
  EXPECT_EQ(back, s);
  EXPECT_EQ(back.value(), s.value());
}

TEST(ExactSum, TinyTermsTruncateAlikeAndHugeOnesMakeItInvalid) {
  ExactSum a, b, c;
  a.add(1e-45);  // below 2^-128: dropped, the same wherever it comes
  EXPECT_EQ(a.value(), 0.0);
  b.add(std::ldexp(1.0, -100));
  EXPECT_EQ(b.value(), std::ldexp(1.0, -100));
  b.add(1e39);
  EXPECT_TRUE(b.invalid());
  EXPECT_TRUE(std::isnan(b.value()));
  c.add(std::nan(""));
  a.add(c);  // and so is what it is added to
  EXPECT_TRUE(a.invalid());
  EXPECT_FALSE(ExactSum::isCanonical({-1}));
  EXPECT_FALSE(ExactSum::isCanonical({std::int64_t(1) << 32}));
  EXPECT_TRUE(ExactSum::isCanonical(b.canonical()));
}

TEST(ExactSum, LargeTermsOfBothSignsCancelExactly) {
  ExactSum s;
  const double big = std::ldexp(1.0, 40) - 1.0;  // fills every bit of two digits
  for (int i = 0; i < 300000; ++i) s.add(big);
  s.add(1.0);
  for (int i = 0; i < 300000; ++i) s.add(-big);
  EXPECT_EQ(s.value(), 1.0);
}

}  // namespace
}  // namespace demcrete
