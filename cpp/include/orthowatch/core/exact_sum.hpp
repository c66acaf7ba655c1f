// SPDX-License-Identifier: MIT
// orthowatch — exact sums of coordinate differences.
//
// Route lengths are sums of coordinate differences; comparing two of them with rounded doubles
// could pick the longer route. Two representations:
// - fast: a plain double sum, kept as long as every difference and every partial sum is exact
//   (checked with Knuth's TwoSum; true for integer coordinates below 2^52, the common case);
// - exact: once any step would round, a 2304-bit two's-complement integer counting units of
//   2^-1074. Every finite double is an integer multiple of 2^-1074 below 2^1024, so this holds any
//   sum of up to 2^200 doubles exactly: no rounding and no overflow.
// The reported value is the exact sum rounded once, to nearest with ties to even.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace orthowatch {

class exact_sum {
 public:
  // Adds |b - a| exactly.
  void add_distance(double a, double b) {
    if (fast_ && fast_step(sum_, a, b)) return;
    go_exact();
    add_exact(a, b);
  }

  // Adds the length of the polyline p[0], ..., p[n - 1] (|dx| + |dy| per segment), as
  // add_distance would. While the sum is fast it is kept in a local: as a member, every step
  // would wait for the previous step's store to reload. A coordinate that does not change adds 0
  // exactly (the sum is never -0) and is skipped, so an orthogonal segment costs one step.
  template <class Point>
  void add_polyline(const Point* p, std::size_t n) {
#if defined(__SSE2__)
    if (fast_ && (add_polyline_small_integers(p, n) || add_polyline_exact_in_pairs(p, n))) return;
#endif
    std::size_t i = 1;
    bool x_added = false;  // when the fast sum stops: segment i's x part is already in
    if (fast_) {
      double sum = sum_;
      for (; i < n; ++i) {
        if (p[i - 1].x != p[i].x && !fast_step(sum, p[i - 1].x, p[i].x)) break;
        if (p[i - 1].y != p[i].y && !fast_step(sum, p[i - 1].y, p[i].y)) {
          x_added = true;
          break;
        }
      }
      sum_ = sum;
      if (i >= n) return;
      go_exact();
    }
    for (; i < n; ++i) {
      if (!x_added) add_exact(p[i - 1].x, p[i].x);
      add_exact(p[i - 1].y, p[i].y);
      x_added = false;
    }
  }

#if defined(__SSE2__)
  // The most common case, integer coordinates of magnitude at most 2^51, needs no rounding test
  // per step: each difference is an integer of at most 2^52, so exact, and the partial sums of
  // non-negative integers are exact while the lane's total stays below 2^53 (once a partial sum
  // reaches 2^53 the rounded sums never fall below it again, so the final test sees it). Per
  // point only "integer and small" is tested. For |v| <= 2^51, v + 1.5 * 2^52 lies in
  // [2^52, 2^53], where the doubles are exactly the integers, so v + 1.5 * 2^52 - 1.5 * 2^52 == v
  // holds for integer v and for no other; a NaN fails it, and larger values and infinities fail
  // the magnitude test. Gives up (adding nothing) at the first block that fails, so that other
  // inputs lose little before the general case.
  template <class Point>
  bool add_polyline_small_integers(const Point* p, std::size_t n) {
    if (n == 0) return false;
    const __m128d sign = _mm_set1_pd(-0.0), shift = _mm_set1_pd(0x1.8p52);
    const __m128d all = _mm_castsi128_pd(_mm_set1_epi64x(-1));
    // Two sums and two magnitudes (odd and even points), so that each add and max waits only
    // for the one two points back.
    __m128d sum = _mm_setzero_pd(), sum2 = sum, magnitude = sum, magnitude2 = sum;
    __m128d integral = all;
    auto track = [&](__m128d v, __m128d& mag) {
      integral = _mm_and_pd(integral, _mm_cmpeq_pd(_mm_sub_pd(_mm_add_pd(v, shift), shift), v));
      mag = _mm_max_pd(mag, _mm_andnot_pd(sign, v));
    };
    auto add = [&](__m128d a, __m128d b, __m128d& to) {
      to = _mm_add_pd(to, _mm_andnot_pd(sign, _mm_sub_pd(b, a)));
    };
    __m128d a = _mm_set_pd(p[0].y, p[0].x);
    track(a, magnitude);
    constexpr std::size_t block = 64;  // points between two looks at `integral`
    std::size_t i = 1;
    while (i + 1 < n) {
      const std::size_t end = n - i > block ? i + block : n - 1;
      for (; i < end; i += 2) {
        const __m128d b = _mm_set_pd(p[i].y, p[i].x), c = _mm_set_pd(p[i + 1].y, p[i + 1].x);
        track(b, magnitude);
        track(c, magnitude2);
        add(a, b, sum);
        add(b, c, sum2);
        a = c;
      }
      if (_mm_movemask_pd(integral) != 3) return false;
    }
    if (i < n) {  // the last point of an even count
      const __m128d b = _mm_set_pd(p[i].y, p[i].x);
      track(b, magnitude);
      add(a, b, sum);
    }
    // The joined sum is at least either half, so it also tells whether a half reached 2^53.
    magnitude = _mm_max_pd(magnitude, magnitude2);
    sum = _mm_add_pd(sum, sum2);
    const __m128d limit = _mm_set1_pd(0x1p51), total_limit = _mm_set1_pd(0x1p53);
    if (_mm_movemask_pd(_mm_and_pd(_mm_and_pd(integral, _mm_cmple_pd(magnitude, limit)),
                                   _mm_cmplt_pd(sum, total_limit))) != 3)
      return false;
    const double sx = _mm_cvtsd_f64(sum), sy = _mm_cvtsd_f64(_mm_unpackhi_pd(sum, sum));
    const double length = sx + sy, total = sum_ + length;
    const bool exact =
        rounding_error(sx, sy, length) == 0.0 && rounding_error(sum_, length, total) == 0.0;
    if (exact) sum_ = total;
    return exact;
  }

  // The common case of add_polyline without a branch per step: lane 0 sums |dx|, lane 1 |dy|,
  // and the rounding error of every addition is OR-ed into one register (an exact addition's
  // error is +0, no bits set; an overflow's is NaN). If anything rounded, nothing is added and
  // the caller takes the step-by-step loop. Either way the sum is the exact length: the order of
  // exact additions does not matter.
  template <class Point>
  bool add_polyline_exact_in_pairs(const Point* p, std::size_t n) {
    const __m128d sign = _mm_set1_pd(-0.0);
    __m128d sum = _mm_setzero_pd(), errors = _mm_setzero_pd();
    __m128d a = _mm_set_pd(p[0].y, p[0].x);
    for (std::size_t i = 1; i < n; ++i) {
      const __m128d b = _mm_set_pd(p[i].y, p[i].x);
      const __m128d diff = _mm_sub_pd(b, a), d = _mm_andnot_pd(sign, diff);  // |b - a|
      const __m128d s = _mm_add_pd(sum, d);
      errors = _mm_or_pd(errors, _mm_or_pd(rounding_errors(b, _mm_xor_pd(a, sign), diff),
                                           rounding_errors(sum, d, s)));
      sum = s;
      a = b;
    }
    const double sx = _mm_cvtsd_f64(sum), sy = _mm_cvtsd_f64(_mm_unpackhi_pd(sum, sum));
    const double length = sx + sy, total = sum_ + length;
    const bool exact = _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_castpd_si128(errors),
                                                        _mm_setzero_si128())) == 0xFFFF &&
                       rounding_error(sx, sy, length) == 0.0 &&
                       rounding_error(sum_, length, total) == 0.0;
    if (exact) sum_ = total;
    return exact;
  }
  // rounding_error per lane.
  static __m128d rounding_errors(__m128d a, __m128d b, __m128d s) {
    const __m128d bv = _mm_sub_pd(s, a), av = _mm_sub_pd(s, bv);
    return _mm_add_pd(_mm_sub_pd(a, av), _mm_sub_pd(b, bv));
  }
#endif

  // Adds (negate: subtracts) another sum.
  void add_sum(const exact_sum& other, bool negate) {
    if (fast_ && other.fast_) {
      const double o = negate ? -other.sum_ : other.sum_, s = sum_ + o;
      if (rounding_error(sum_, o, s) == 0.0) {
        sum_ = s;
        return;
      }
    }
    go_exact();
    if (other.fast_) {
      add(other.sum_, negate);
      return;
    }
    unsigned carry = negate ? 1u : 0u;  // two's complement: -x = ~x + 1
    for (std::size_t i = 0; i < limbs; ++i) {
      const std::uint64_t o = negate ? ~other.limb_[i] : other.limb_[i];
      const std::uint64_t s = limb_[i] + o;
      const unsigned c1 = s < o;
      limb_[i] = s + carry;
      carry = c1 | (limb_[i] < s);
    }
  }

  // The sum as a double, if it is held exactly in one (the fast form): then `out` is set.
  bool exact_double(double& out) const {
    if (fast_) out = sum_;
    return fast_;
  }

  // Adds |b - a| to the double `sum` if that is exact; else leaves it and says false. A caller
  // that keeps many short sums can stay in doubles this way and build an exact_sum only when
  // this fails.
  static bool add_distance_exactly(double& sum, double a, double b) { return fast_step(sum, a, b); }

  int sign() const {
    if (fast_) return sum_ > 0 ? 1 : (sum_ < 0 ? -1 : 0);
    if (limb_[limbs - 1] >> 63) return -1;
    for (std::uint64_t l : limb_)
      if (l != 0) return 1;
    return 0;
  }

  // The exact value rounded to the nearest double, ties to even (+-infinity beyond the range).
  double value() const {
    if (fast_) return sum_;
    if (sign() < 0) {
      exact_sum negated;
      negated.go_exact();
      negated.add_sum(*this, true);
      return -negated.magnitude();
    }
    return magnitude();
  }

 private:
  static constexpr std::size_t limbs = 36;
  static constexpr int unit_exponent = -1074;  // the exact form counts units of 2^-1074

  // Adds |b - a| to the fast sum `sum` if both steps are exact; else leaves it and says false.
  static bool fast_step(double& sum, double a, double b) {
    // Rounding is symmetric, so |b - a| is exact iff b - a is, and then it is max - min: no
    // comparison of a and b (along a route their order is close to random).
    const double diff = b - a, d = std::fabs(diff), s = sum + d;
    // Both steps exact (a NaN error from an overflow also fails the test).
    if (rounding_error(b, -a, diff) != 0.0 || rounding_error(sum, d, s) != 0.0) return false;
    sum = s;
    return true;
  }
  void add_exact(double a, double b) {  // exact form only
    add(a <= b ? b : a, false);
    add(a <= b ? a : b, true);
  }

  // Knuth's TwoSum: the rounding error of s = fl(a + b); 0 iff the addition was exact.
  static double rounding_error(double a, double b, double s) {
    const double bv = s - a, av = s - bv;
    return (a - av) + (b - bv);
  }

  void go_exact() {
    if (!fast_) return;
    fast_ = false;
    limb_.fill(0);
    add(sum_, false);  // the fast sum so far is exact
  }

  // Adds (or subtracts) the finite double v = mantissa * 2^(shift + unit_exponent) exactly.
  void add(double v, bool negate) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    if (bits >> 63) negate = !negate;
    const unsigned biased = static_cast<unsigned>(bits >> 52) & 0x7ffu;
    std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
    unsigned shift = 0;  // subnormal: v = mantissa * 2^-1074
    if (biased != 0) {
      mantissa |= std::uint64_t{1} << 52;
      shift = biased - 1;  // v = mantissa * 2^(biased - 1075)
    }
    if (mantissa == 0) return;
    const std::size_t at = shift / 64;
    const unsigned bit = shift % 64;
    const std::uint64_t low = mantissa << bit, high = bit ? mantissa >> (64 - bit) : 0;
    if (negate)
      subtract_at(at, low, high);
    else
      add_at(at, low, high);
  }

  void add_at(std::size_t at, std::uint64_t low, std::uint64_t high) {
    std::uint64_t s = limb_[at] + low;
    unsigned carry = s < low;
    limb_[at] = s;
    s = limb_[at + 1] + high;
    unsigned next = s < high;
    s += carry;
    next |= s < carry;
    limb_[at + 1] = s;
    for (std::size_t i = at + 2; next && i < limbs; ++i) next = ++limb_[i] == 0;
  }

  void subtract_at(std::size_t at, std::uint64_t low, std::uint64_t high) {
    const unsigned borrow = limb_[at] < low;
    limb_[at] -= low;
    std::uint64_t d = limb_[at + 1];
    unsigned next = d < high;
    d -= high;
    next |= d < borrow;
    limb_[at + 1] = d - borrow;
    for (std::size_t i = at + 2; next && i < limbs; ++i) next = limb_[i]-- == 0;
  }

  bool bit_at(int pos) const { return (limb_[pos / 64] >> (pos % 64)) & 1u; }

  // Rounds a non-negative exact accumulator to the nearest double, ties to even.
  double magnitude() const {
    int top = -1;  // position of the highest set bit
    for (std::size_t i = limbs; i-- > 0;)
      if (limb_[i] != 0) {
        int p = 63;
        while (!((limb_[i] >> p) & 1u)) --p;
        top = static_cast<int>(i) * 64 + p;
        break;
      }
    if (top < 0) return 0.0;
    const int low = top - 52 > 0 ? top - 52 : 0;  // at most 53 significant bits
    std::uint64_t mantissa = 0;
    for (int p = top; p >= low; --p) mantissa = (mantissa << 1) | bit_at(p);
    if (low > 0 && bit_at(low - 1)) {  // at least half a unit below the kept bits
      bool sticky = false;
      for (int p = low - 2; p >= 0 && !sticky; --p) sticky = bit_at(p);
      if (sticky || (mantissa & 1u)) ++mantissa;  // 2^53 is still exact
    }
    return std::ldexp(static_cast<double>(mantissa), low + unit_exponent);
  }

  bool fast_ = true;
  double sum_ = 0.0;
  std::array<std::uint64_t, limbs> limb_{};
};

// Exact comparison of two sums: -1, 0 or +1 for a < b, a == b, a > b.
inline int compare(const exact_sum& a, const exact_sum& b) {
  exact_sum d = a;
  d.add_sum(b, true);
  return d.sign();
}

}  // namespace orthowatch
