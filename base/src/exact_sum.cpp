#include "ballast/base/exact_sum.hpp"

#include <cmath>
#include <limits>

namespace ballast {

__extension__ using U128 = unsigned __int128;  // GCC's and Clang's; only for the final rounding

void ExactSum::addSpecial(double x) {
  if (std::isnan(x)) ++nan_;
  else if (x > 0.0) ++posInf_;
  else ++negInf_;
}

void ExactSum::normalize() {
  pending_ = 0;
  if (hi_ < 0) return;
  constexpr std::int64_t kWindow = std::int64_t{1} << 32;
  int i = lo_;
  for (; i < hi_; ++i) {
    const std::int64_t carry = limb_[i] >> 32;  // floor division: the limb keeps [0, 2^32)
    limb_[i] -= carry * kWindow;
    limb_[i + 1] += carry;
  }
  // The top limb: carried up until it fits a window (a negative sum ends on a small negative limb).
  for (; i + 1 < kLimbs && (limb_[i] >= kWindow || limb_[i] <= -kWindow); ++i) {
    const std::int64_t carry = limb_[i] >> 32;
    limb_[i] -= carry * kWindow;
    limb_[i + 1] += carry;
  }
  hi_ = i;
}

void ExactSum::clear() {
  for (int i = lo_; i <= hi_; ++i) limb_[i] = 0;
  posInf_ = negInf_ = nan_ = 0;
  pending_ = 0;
  lo_ = kLimbs, hi_ = -1;
}

ExactSum& ExactSum::operator+=(const ExactSum& o) {
  if (pending_ + o.pending_ + 1 >= kMaxPending) normalize();
  for (int i = o.lo_; i <= o.hi_; ++i) limb_[i] += o.limb_[i];
  lo_ = o.lo_ < lo_ ? o.lo_ : lo_;
  hi_ = o.hi_ > hi_ ? o.hi_ : hi_;
  posInf_ += o.posInf_, negInf_ += o.negInf_, nan_ += o.nan_;
  pending_ += o.pending_ + 1;
  if (pending_ >= kMaxPending) normalize();
  return *this;
}

double ExactSum::value() const {
  if (nan_ > 0 || (posInf_ > 0 && negInf_ > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (posInf_ > 0) return std::numeric_limits<double>::infinity();
  if (negInf_ > 0) return -std::numeric_limits<double>::infinity();
  ExactSum s = *this;
  s.normalize();
  int h = s.hi_;
  while (h >= s.lo_ && s.limb_[h] == 0) --h;
  if (h < s.lo_) return 0.0;
  // Normalized, the number is negative exactly when its highest nonzero limb is; then round its magnitude.
  const bool negative = s.limb_[h] < 0;
  if (negative) {
    for (int i = s.lo_; i <= s.hi_; ++i) s.limb_[i] = -s.limb_[i];
    s.normalize();
    while (s.limb_[h] == 0) --h;
  }
  if (h == kLimbs - 1)  // 2^1038 and beyond
    return negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  // The top three windows (at least 65 significant bits once h >= 2) and whether anything lies below.
  const int low = h >= 2 ? h - 2 : 0;
  U128 v = 0;
  for (int i = h; i >= low; --i) v = (v << 32) | static_cast<std::uint64_t>(s.limb_[i]);
  bool sticky = false;
  for (int i = s.lo_; i < low; ++i) sticky = sticky || s.limb_[i] != 0;
  const int base = 32 * low - 1074;  // v's unit is 2^base
  int length = 0;
  for (U128 t = v; t != 0; t >>= 1) ++length;
  double r;
  if (length <= 53) {
    // Below 2^53 units of 2^-1074 or 2^base >= 2^-1074: exactly representable (subnormals included).
    r = std::ldexp(static_cast<double>(static_cast<std::uint64_t>(v)), base);
  } else {
    const int shift = length - 53;
    std::uint64_t mant = static_cast<std::uint64_t>(v >> shift);
    const U128 rem = v & ((static_cast<U128>(1) << shift) - 1);
    const U128 half = static_cast<U128>(1) << (shift - 1);
    if (rem > half || (rem == half && (sticky || (mant & 1u)))) ++mant;
    r = std::ldexp(static_cast<double>(mant), base + shift);  // mant <= 2^53: exact, or overflow to inf
  }
  return negative ? -r : r;
}

std::array<std::int64_t, ExactSum::kWords> ExactSum::words() const {
  ExactSum s = *this;
  s.normalize();
  std::array<std::int64_t, kWords> w{};
  for (int i = 0; i < kLimbs; ++i) w[i] = s.limb_[i];
  w[kLimbs] = posInf_, w[kLimbs + 1] = negInf_, w[kLimbs + 2] = nan_;
  return w;
}

ExactSum ExactSum::fromWords(std::span<const std::int64_t, kWords> w) {
  ExactSum s;
  for (int i = 0; i < kLimbs; ++i) s.limb_[i] = w[i];
  s.posInf_ = w[kLimbs], s.negInf_ = w[kLimbs + 1], s.nan_ = w[kLimbs + 2];
  s.lo_ = 0, s.hi_ = kLimbs - 1;
  s.normalize();
  return s;
}

}  // namespace ballast
