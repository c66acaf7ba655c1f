// SPDX-License-Identifier: MIT
// orthowatch — a branch-free selection between two doubles.
//
// Compilers turn `c ? a : b` on doubles into a branch when several selections share the
// condition or the condition is not a single comparison of doubles. On a condition that is
// close to random (the hot loops' "does this slab open a new group") a branch mispredicts about
// half the time; a mask costs a few instructions instead.
#pragma once

#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace orthowatch {
namespace detail {

inline double select_if(bool c, double a, double b) {
#if defined(__SSE2__) && defined(__x86_64__)
  const __m128d mask = _mm_castsi128_pd(_mm_cvtsi64_si128(-static_cast<std::int64_t>(c)));
  return _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(mask, _mm_set_sd(a)), _mm_andnot_pd(mask, _mm_set_sd(b))));
#else
  return c ? a : b;
#endif
}

}  // namespace detail
}  // namespace orthowatch
