// SPDX-License-Identifier: MIT
// orthowatch — branch-free selections for the x-monotone hot loops.
//
// The slab merge and the paper's scan decide per slab, on conditions close to random, which chain
// steps, whether a group opens, whether a cut moves. Compilers turn `c ? a : b` on doubles into a
// branch when several selections share the condition or the condition is not one comparison of
// doubles, and such a branch mispredicts about half the time. Here the selections are masks.
//
// bound_pair holds two doubles that belong together as an upper and a lower value: the two
// boundary chains' heights or x, a slab's (hi, lo), a corridor's (high, low). With SSE2 it is one
// register and every operation works on both lanes at once; without, it is two doubles.
#pragma once

#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace orthowatch {
namespace detail {

#if defined(__SSE2__)
struct bound_pair {
  __m128d v;  // lane 0: upper, lane 1: lower
  static bound_pair of(double up, double low) { return {_mm_set_pd(low, up)}; }
  static bound_pair load(const double* up, const double* low) {
    return {_mm_loadh_pd(_mm_load_sd(up), low)};
  }
  double up() const { return _mm_cvtsd_f64(v); }
  double low() const { return _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)); }
};
struct bound_mask {
  __m128d m;
  int bits() const { return _mm_movemask_pd(m); }  // bit 0: upper, bit 1: lower
};
inline bound_pair select(bound_mask c, bound_pair a, bound_pair b) {
  return {_mm_or_pd(_mm_and_pd(c.m, a.v), _mm_andnot_pd(c.m, b.v))};
}
// One double by the mask's upper lane.
inline double select(bound_mask c, double a, double b) {
  return _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(c.m, _mm_set_sd(a)), _mm_andnot_pd(c.m, _mm_set_sd(b))));
}
inline bound_mask operator&(bound_mask a, bound_mask b) { return {_mm_and_pd(a.m, b.m)}; }
// Both lanes set iff either lane is.
inline bound_mask either(bound_mask a) { return {_mm_or_pd(a.m, _mm_shuffle_pd(a.m, a.m, 1))}; }
inline bound_pair swapped(bound_pair a) { return {_mm_shuffle_pd(a.v, a.v, 1)}; }
// The upper lane of `up_from`, the lower lane of `low_from`.
inline bound_pair combined(bound_pair up_from, bound_pair low_from) {
  return {_mm_move_sd(low_from.v, up_from.v)};
}
// Per lane a < b ? a : b and a > b ? a : b (so also for -0 against +0).
inline bound_pair min(bound_pair a, bound_pair b) { return {_mm_min_pd(a.v, b.v)}; }
inline bound_pair max(bound_pair a, bound_pair b) { return {_mm_max_pd(a.v, b.v)}; }
inline bound_mask operator<(bound_pair a, bound_pair b) { return {_mm_cmplt_pd(a.v, b.v)}; }
inline bound_mask operator<=(bound_pair a, bound_pair b) { return {_mm_cmple_pd(a.v, b.v)}; }
inline bound_mask not_greater(bound_pair a, bound_pair b) { return {_mm_cmpngt_pd(a.v, b.v)}; }
#else
struct bound_pair {
  double u, l;
  static bound_pair of(double up, double low) { return {up, low}; }
  static bound_pair load(const double* up, const double* low) { return {*up, *low}; }
  double up() const { return u; }
  double low() const { return l; }
};
struct bound_mask {
  bool u, l;
  int bits() const { return int{u} | int{l} << 1; }
};
inline bound_pair select(bound_mask c, bound_pair a, bound_pair b) {
  return {c.u ? a.u : b.u, c.l ? a.l : b.l};
}
inline double select(bound_mask c, double a, double b) { return c.u ? a : b; }
inline bound_mask operator&(bound_mask a, bound_mask b) { return {a.u && b.u, a.l && b.l}; }
inline bound_mask either(bound_mask a) { return {a.u || a.l, a.u || a.l}; }
inline bound_pair swapped(bound_pair a) { return {a.l, a.u}; }
inline bound_pair combined(bound_pair up_from, bound_pair low_from) {
  return {up_from.u, low_from.l};
}
inline bound_pair min(bound_pair a, bound_pair b) {
  return {a.u < b.u ? a.u : b.u, a.l < b.l ? a.l : b.l};
}
inline bound_pair max(bound_pair a, bound_pair b) {
  return {a.u > b.u ? a.u : b.u, a.l > b.l ? a.l : b.l};
}
inline bound_mask operator<(bound_pair a, bound_pair b) { return {a.u < b.u, a.l < b.l}; }
inline bound_mask operator<=(bound_pair a, bound_pair b) { return {a.u <= b.u, a.l <= b.l}; }
inline bound_mask not_greater(bound_pair a, bound_pair b) { return {!(a.u > b.u), !(a.l > b.l)}; }
#endif

// A single branch-free selection on a bool (align_heights' peaks).
inline double select_if(bool c, double a, double b) {
#if defined(__SSE2__)
  const bound_mask mask{_mm_castsi128_pd(_mm_set1_epi64x(-static_cast<std::int64_t>(c)))};
  return select(mask, a, b);
#else
  return c ? a : b;
#endif
}

}  // namespace detail
}  // namespace orthowatch
