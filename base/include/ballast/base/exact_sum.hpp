// The exact sum of doubles, rounded once to the nearest double at the end. Addition is exact, so the
// result does not depend on the order in which terms are added nor on how partial sums are split and
// merged: per-thread and per-process partial sums give the bits of a single serial sum. That is what a
// run's global sums (energies, wall forces, the unbalanced force) need to stay the same on any number
// of processes (parallel/comm.hpp sums them across an MPI run), and the reason for exact rather than
// compensated summation: a compensated sum is more accurate but still depends on the order.
//
// The representation is a fixed-point integer in units of 2^-1074 (the smallest subnormal), held in
// 32-bit windows of 64-bit signed limbs: a term touches three limbs, with no branch on its exponent, and
// a limb absorbs 2^31 terms before its carries must be propagated.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <span>

namespace ballast {

class ExactSum {
 public:
  // 2^-1074 .. 2^1024 is 2098 bits: 66 windows, and one more for the carries of sums beyond the largest
  // double (which round to infinity).
  static constexpr int kLimbs = 67;

  void add(double x) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    if ((bits << 1) == 0) return;  // +0 or -0: many of a step's terms are
    const int biased = static_cast<int>(bits >> 52) & 0x7ff;
    if (biased == 0x7ff) {
      addSpecial(x);
      return;
    }
    // x = m * 2^(p - 1074) with m < 2^53 and p = max(biased, 1) - 1 in [0, 2046].
    const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (biased ? std::uint64_t{1} << 52 : 0);
    const int p = (biased ? biased : 1) - 1;
    // m << (p mod 32), up to 84 bits, in three 32-bit pieces.
    const int shift = p & 31;
    const std::int64_t neg = -static_cast<std::int64_t>(bits >> 63);  // 0 or -1
    auto piece = [neg](std::uint64_t v) { return (static_cast<std::int64_t>(v) ^ neg) - neg; };
    const int at = p >> 5;
    lo_ = at < lo_ ? at : lo_;
    hi_ = at + 2 > hi_ ? at + 2 : hi_;
    std::int64_t* l = limb_.data() + at;
    l[0] += piece((m << shift) & 0xffffffffu);
    l[1] += piece((m >> (32 - shift)) & 0xffffffffu);
    l[2] += piece((m >> 32) >> (32 - shift));
    if (++pending_ == kMaxPending) normalize();
  }

  // Exact: afterwards this holds the sum of both sets of terms.
  ExactSum& operator+=(const ExactSum& o);

  // The sum rounded to nearest, ties to even; +0 for an empty or exactly cancelling sum. An infinite term
  // makes it that infinity, infinities of both signs or a NaN make it NaN, whatever the other terms;
  // finite terms whose sum lies beyond the largest double give the infinity of its sign.
  double value() const;

  void clear();

  // The state as integers, for summing partial sums elsewhere (e.g. across processes): limb-wise integer
  // sums of `kWords` words of several normalized ExactSums are again an ExactSum's words, exact and in
  // any order, as long as fewer than 2^30 are summed.
  static constexpr int kWords = kLimbs + 3;
  std::array<std::int64_t, kWords> words() const;
  static ExactSum fromWords(std::span<const std::int64_t, kWords> w);

 private:
  static constexpr int kMaxPending = 1 << 30;
  void addSpecial(double x);
  // Carries up: every limb below the highest nonzero one into [0, 2^32), that one into (-2^32, 2^32),
  // whose sign is then the sum's.
  void normalize();

  std::array<std::int64_t, kLimbs> limb_{};
  std::int64_t posInf_ = 0, negInf_ = 0, nan_ = 0;
  int pending_ = 0;  // terms (or merged sums) since the last normalize: a bound on |limb| / 2^32
  int lo_ = kLimbs, hi_ = -1;  // the limbs that may be nonzero: [lo_, hi_]
};

}  // namespace ballast
