// SPDX-License-Identifier: MIT
// orthowatch — exact sums of doubles (Shewchuk's expansion arithmetic).
//
// Route lengths are sums of coordinate differences; comparing two of them with rounded doubles could
// pick the longer route. An expansion keeps the sum exactly as a short list of non-overlapping
// doubles, so comparisons are exact and the reported value is the rounded exact sum.
#pragma once

#include <cstddef>
#include <vector>

namespace orthowatch::detail {

class exact_sum {
 public:
  // Adds |b - a| exactly.
  void add_distance(double a, double b) {
    if (a <= b)
      add_exact_difference(b, a);
    else
      add_exact_difference(a, b);
  }
  // Adds b - a exactly (the difference and its rounding error).
  void add_exact_difference(double b, double a) {
    const double d = b - a;
    add(d);
    add(two_sum_error(b, -a, d));
  }
  void add_sum(const exact_sum& other, bool negate) {
    for (double c : other.parts_) add(negate ? -c : c);
  }
  // Sign of the exact value: the largest-magnitude component decides in a non-overlapping expansion.
  int sign() const {
    for (std::size_t i = parts_.size(); i-- > 0;)
      if (parts_[i] != 0.0) return parts_[i] > 0 ? 1 : -1;
    return 0;
  }
  double value() const {
    double v = 0.0;
    for (double c : parts_) v += c;  // smallest first
    return v;
  }

 private:
  // Knuth's TwoSum: the rounding error of s = fl(a + b).
  static double two_sum_error(double a, double b, double s) {
    const double bv = s - a;
    const double av = s - bv;
    return (a - av) + (b - bv);
  }
  // Grow-expansion with zero elimination: parts_ stays non-overlapping, increasing magnitude.
  void add(double b) {
    if (b == 0.0) return;
    std::size_t out = 0;
    double q = b;
    for (double e : parts_) {
      const double s = q + e;
      const double err = two_sum_error(q, e, s);
      q = s;
      if (err != 0.0) parts_[out++] = err;
    }
    parts_.resize(out);
    if (q != 0.0) parts_.push_back(q);
  }

  std::vector<double> parts_;
};

// Exact comparison of two sums: -1, 0 or +1 for a < b, a == b, a > b.
inline int compare(const exact_sum& a, const exact_sum& b) {
  exact_sum d = a;
  d.add_sum(b, true);
  return d.sign();
}

}  // namespace orthowatch::detail
