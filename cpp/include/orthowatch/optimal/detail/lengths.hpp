// SPDX-License-Identifier: MIT
// orthowatch — lengths in the exact searches (Theorems 7, 8 and 9): a double while every
// addition is exact, else an exact_sum, behind one set of overloads.
#pragma once

#include "../../core/exact_sum.hpp"

namespace orthowatch {
namespace detail {

// Lengths in the programme: a double while every addition is exact (the common case), else an
// exact_sum; the caller reruns a pair exactly when a double addition would round.
inline bool add_length(double& length, double a, double b) {
  return exact_sum::add_distance_exactly(length, a, b);
}
inline bool add_length(exact_sum& length, double a, double b) {
  length.add_distance(a, b);
  return true;
}
inline bool length_less(double a, double b) { return a < b; }
inline bool length_less(const exact_sum& a, const exact_sum& b) { return compare(a, b) < 0; }
inline bool exact_double(double length, double& out) {
  out = length;
  return true;
}
inline bool exact_double(const exact_sum& length, double& out) { return length.exact_double(out); }

}  // namespace detail
}  // namespace orthowatch
