// SPDX-License-Identifier: GPL-3.0-or-later
// The polygon arrays the bindings take: the outer ring and the holes, each an (n, 2) float64
// C-contiguous numpy array, viewed in place (no copy) as an orthowatch::polygon_view.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include <orthowatch/core/polygon_with_holes.hpp>

#include "errors.hpp"

namespace orthowatch_bindings {

using vertex_array = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

// A view of the rings; the arrays must outlive it.
inline orthowatch::polygon_view polygon_of(const vertex_array& outer,
                                           const std::vector<vertex_array>& holes) {
  orthowatch::polygon_view v(interleaved_xy(outer, "vertices"),
                             static_cast<std::size_t>(outer.shape(0)));
  v.holes.reserve(holes.size());
  for (std::size_t k = 0; k < holes.size(); ++k) {
    const std::string what = "hole " + std::to_string(k + 1);
    v.holes.push_back({interleaved_xy(holes[k], what.c_str()),
                       static_cast<std::size_t>(holes[k].shape(0))});
  }
  return v;
}

}  // namespace orthowatch_bindings
