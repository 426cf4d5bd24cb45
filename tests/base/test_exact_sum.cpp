// The exact sum against MPFR's (a 2400-bit sum of doubles is exact), in every order and split, and at
// the edges: cancellation, ties, subnormals, overflow, infinities and NaN.
#include "ballast/base/exact_sum.hpp"
#include "ballast/base/random.hpp"

#include <gtest/gtest.h>
#include <mpfr.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace ballast {
namespace {

double sumOf(const std::vector<double>& x) {
  ExactSum s;
  for (double v : x) s.add(v);
  return s.value();
}

double mpfrSum(const std::vector<double>& x) {
  mpfr_t acc, term;
  mpfr_init2(acc, 2400);
  mpfr_init2(term, 64);
  mpfr_set_zero(acc, 1);
  for (double v : x) {
    mpfr_set_d(term, v, MPFR_RNDN);  // exact: 53 bits
    mpfr_add(acc, acc, term, MPFR_RNDN);  // exact: every partial sum fits 2400 bits
  }
  const double r = mpfr_get_d(acc, MPFR_RNDN);
  mpfr_clear(acc);
  mpfr_clear(term);
  return r;
}

std::uint64_t bitsOf(double x) { return std::bit_cast<std::uint64_t>(x); }

// Terms spread over `decades` decades around 1, both signs, with some exact cancellations.
std::vector<double> terms(Rng& rng, int n, double decades) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) {
    const double v = std::pow(10.0, decades * (uniform01(rng) - 0.5)) * (uniform01(rng) < 0.5 ? -1.0 : 1.0);
    x.push_back(v);
    if (i % 17 == 0) x.push_back(-v);
  }
  return x;
}

TEST(ExactSum, EqualsTheCorrectlyRoundedSumInEveryOrderAndSplit) {
  Rng rng(7);
  int differsFromNaive = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> x = terms(rng, 50 + trial * 5, trial % 2 ? 30.0 : 600.0);
    const double expected = mpfrSum(x);
    ASSERT_EQ(bitsOf(sumOf(x)), bitsOf(expected)) << "trial " << trial;
    std::reverse(x.begin(), x.end());
    ASSERT_EQ(bitsOf(sumOf(x)), bitsOf(expected));
    for (size_t i = x.size() - 1; i > 0; --i) std::swap(x[i], x[static_cast<size_t>(uniform01(rng) * static_cast<double>(i + 1))]);
    ASSERT_EQ(bitsOf(sumOf(x)), bitsOf(expected));
    // Split in three partial sums, merged in two orders, as threads or ranks would.
    ExactSum a, b, c;
    for (size_t i = 0; i < x.size(); ++i) (i % 3 == 0 ? a : i % 3 == 1 ? b : c).add(x[i]);
    ExactSum abc = a, cba = c;
    abc += b, abc += c;
    cba += b, cba += a;
    ASSERT_EQ(bitsOf(abc.value()), bitsOf(expected));
    ASSERT_EQ(bitsOf(cba.value()), bitsOf(expected));
    differsFromNaive += std::accumulate(x.begin(), x.end(), 0.0) != expected;
  }
  EXPECT_GT(differsFromNaive, 50);  // the test would notice a plain sum
}

TEST(ExactSum, CancelsExactlyAndRoundsTiesToEven) {
  EXPECT_EQ(sumOf({1e300, 1.0, -1e300}), 1.0);
  EXPECT_EQ(sumOf({1.0, 1e-30, -1.0}), 1e-30);
  const double tie = std::ldexp(1.0, -53);
  EXPECT_EQ(sumOf({1.0, tie}), 1.0);                                   // tie: to the even 1
  EXPECT_EQ(sumOf({1.0 + 2 * tie, tie}), 1.0 + 4 * tie);               // tie: to the even neighbour above
  EXPECT_EQ(sumOf({1.0, tie, std::ldexp(1.0, -300)}), 1.0 + 2 * tie);  // above the tie by 2^-300
  EXPECT_EQ(sumOf({1.0, tie, -std::ldexp(1.0, -300)}), 1.0);
  EXPECT_EQ(sumOf({-1.0, -tie, -std::ldexp(1.0, -300)}), -1.0 - 2 * tie);
  EXPECT_EQ(bitsOf(sumOf({})), bitsOf(0.0));
  EXPECT_EQ(bitsOf(sumOf({-0.0, -0.0})), bitsOf(0.0));  // an exact zero is +0
  EXPECT_EQ(bitsOf(sumOf({2.5, -2.5})), bitsOf(0.0));
}

TEST(ExactSum, SubnormalsAndTheLargestDoublesAreExact) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(sumOf({tiny, tiny, tiny}), 3 * tiny);
  EXPECT_EQ(sumOf({std::numeric_limits<double>::min(), -tiny}), std::numeric_limits<double>::min() - tiny);
  EXPECT_EQ(sumOf({big, big, -big}), big);  // the intermediate 2 * max is held exactly
  EXPECT_EQ(sumOf({big, big}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(sumOf({-big, -big}), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(sumOf({big, tiny}), big);
  EXPECT_EQ(sumOf({big, -tiny}), big);
}

TEST(ExactSum, InfinitiesAndNaNWinWhateverTheOrder) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sumOf({1.0, inf, -5.0}), inf);
  EXPECT_EQ(sumOf({-inf, 1e308, 1e308}), -inf);
  EXPECT_TRUE(std::isnan(sumOf({inf, 1.0, -inf})));
  EXPECT_TRUE(std::isnan(sumOf({1.0, std::numeric_limits<double>::quiet_NaN()})));
}

TEST(ExactSum, WordsSummedAsIntegersGiveTheSumOfAllTerms) {
  Rng rng(11);
  std::vector<double> all;
  std::array<std::int64_t, ExactSum::kWords> total{};
  for (int part = 0; part < 5; ++part) {
    ExactSum s;
    for (double v : terms(rng, 300, 100.0)) s.add(v), all.push_back(v);
    const auto w = s.words();
    for (int i = 0; i < ExactSum::kWords; ++i) total[i] += w[i];
  }
  EXPECT_EQ(bitsOf(ExactSum::fromWords(total).value()), bitsOf(mpfrSum(all)));
}

TEST(ExactSum, MergedSumsPropagateTheirCarries) {
  // Doubling a sum 80 times: without carries its limbs would pass 2^63 after 31 doublings.
  ExactSum s;
  const double v = 0.75 + std::ldexp(1.0, -40);
  s.add(v);
  s.add(-std::ldexp(1.0, -900));
  for (int i = 0; i < 80; ++i) s += s;
  EXPECT_EQ(s.value(), std::ldexp(v, 80));
  ExactSum t;
  t.add(-v);
  for (int i = 0; i < 80; ++i) t += t;
  t += s;
  EXPECT_EQ(t.value(), -std::ldexp(1.0, -820));
}

}  // namespace
}  // namespace ballast
