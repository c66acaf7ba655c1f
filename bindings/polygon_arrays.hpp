// SPDX-License-Identifier: MIT
// The polygon arrays the bindings take: the outer ring and the holes, each an (n, 2) float64
// C-contiguous numpy array, copied (one memcpy per ring, 16 bytes a vertex, with the GIL held)
// and viewed as an orthowatch::polygon_view. The copy is what makes the call safe: the core runs
// with the GIL released, and another thread may write to the caller's arrays meanwhile; the
// core must never see them change (issue 23). A numpy array cannot prove that nobody writes to
// its memory (a read-only view may share it with a writeable one), so every ring is copied.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include <orthowatch/core/polygon_with_holes.hpp>

#include "errors.hpp"

namespace orthowatch_bindings {

using vertex_array = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

// The rings, copied: view() is valid while this object lives.
class polygon_copy {
 public:
  polygon_copy(const vertex_array& outer, const std::vector<vertex_array>& holes) {
    rings_.reserve(1 + holes.size());
    add(outer, "vertices");
    for (std::size_t k = 0; k < holes.size(); ++k)
      add(holes[k], ("hole " + std::to_string(k + 1)).c_str());
    view_.outer = {rings_[0].data(), rings_[0].size() / 2};
    for (std::size_t k = 1; k < rings_.size(); ++k)
      view_.holes.push_back({rings_[k].data(), rings_[k].size() / 2});
  }
  polygon_copy(const polygon_copy&) = delete;
  polygon_copy& operator=(const polygon_copy&) = delete;

  const orthowatch::polygon_view& view() const { return view_; }

 private:
  void add(const vertex_array& ring, const char* what) {
    const double* xy = interleaved_xy(ring, what);
    rings_.emplace_back(xy, xy + 2 * static_cast<std::size_t>(ring.shape(0)));
  }

  std::vector<std::vector<double>> rings_;
  orthowatch::polygon_view view_;
};

// A copy of the points of an (k, 2) array (a route), made with the GIL held.
inline std::vector<orthowatch::point> points_of(const vertex_array& a, const char* what) {
  const double* xy = interleaved_xy(a, what);
  std::vector<orthowatch::point> pts(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = {xy[2 * i], xy[2 * i + 1]};
  return pts;
}

}  // namespace orthowatch_bindings
