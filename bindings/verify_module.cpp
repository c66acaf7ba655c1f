// SPDX-License-Identifier: MIT
// orthowatch._verify — the exact coverage verifier (CGAL). Built without CGAL (CMake option
// ORTHOWATCH_WITH_CGAL=OFF) every function raises OrthowatchError saying so.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "errors.hpp"
#include "polygon_arrays.hpp"

#ifndef ORTHOWATCH_NO_CGAL
#include <CGAL/Polygon_2_algorithms.h>

#include <orthowatch/verify.hpp>
#endif

namespace py = pybind11;

namespace {

using coordinate_array = orthowatch_bindings::vertex_array;
using hole_arrays = std::vector<coordinate_array>;

using orthowatch_bindings::interleaved_xy;

#ifdef ORTHOWATCH_NO_CGAL

[[noreturn]] void unavailable() {
  throw orthowatch::error(
      "orthowatch was built without CGAL (ORTHOWATCH_WITH_CGAL=OFF): exact verification is "
      "unavailable; rebuild with Debian's libcgal-dev installed");
}
py::tuple verify(const coordinate_array&, const coordinate_array&, const std::string&,
                 std::size_t, const hole_arrays&) {
  unavailable();
}
py::object clearance_violation(const coordinate_array&, const coordinate_array&, double,
                               const hole_arrays&) {
  unavailable();
}
bool cgal_is_simple(const coordinate_array&) { unavailable(); }
int cgal_orientation(const coordinate_array&) { unavailable(); }
constexpr bool available = false;

#else

constexpr bool available = true;

py::array_t<double> ring_array(const orthowatch::cgal::polygon& poly) {
  py::array_t<double> out({static_cast<py::ssize_t>(poly.size()), py::ssize_t{2}});
  auto m = out.mutable_unchecked<2>();
  py::ssize_t i = 0;
  for (const auto& p : poly.vertices()) {
    // Vertices of the uncovered region are intersections of input coordinate lines: exact doubles.
    m(i, 0) = CGAL::to_double(p.x());
    m(i, 1) = CGAL::to_double(p.y());
    ++i;
  }
  return out;
}

// Returns (covers, [[outer, hole, ...], ...], area as "p/q", witness as ("p/q", "p/q") or None).
py::tuple verify(const coordinate_array& polygon, const coordinate_array& route,
                 const std::string& visibility, std::size_t cells_per_strip,
                 const hole_arrays& holes) {
  const orthowatch_bindings::polygon_copy copy(polygon, holes);
  const std::vector<orthowatch::point> pts = orthowatch_bindings::points_of(route, "route points");
  const orthowatch::visibility model = orthowatch::parse_visibility(visibility);
  orthowatch::coverage result;
  {
    const orthowatch::interrupt_scope ctrl_c(orthowatch_bindings::python_signals_hook(), {});
    py::gil_scoped_release no_gil;
    const orthowatch::polygon p = orthowatch::valid_polygon(copy.view());
    result = orthowatch::verify(p, pts, model, cells_per_strip);
  }
  py::list pieces;
  for (const auto& piece : result.uncovered) {
    py::list rings;
    rings.append(ring_array(piece.outer_boundary()));
    for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) rings.append(ring_array(*h));
    pieces.append(rings);
  }
  py::object witness = py::none();
  if (result.witness)
    witness = py::make_tuple(orthowatch::exact_text(result.witness->x()),
                             orthowatch::exact_text(result.witness->y()));
  return py::make_tuple(result.covers, pieces, orthowatch::exact_text(result.uncovered_area),
                        witness);
}

// The first route point whose footprint (the square of half-width r swept to the next point)
// leaves P, or None. The route must be a route in P (verify checks that first).
py::object clearance_violation(const coordinate_array& polygon, const coordinate_array& route,
                               double r, const hole_arrays& holes) {
  const orthowatch_bindings::polygon_copy copy(polygon, holes);
  const std::vector<orthowatch::point> pts = orthowatch_bindings::points_of(route, "route points");
  std::optional<std::size_t> found;
  {
    const orthowatch::interrupt_scope ctrl_c(orthowatch_bindings::python_signals_hook(), {});
    py::gil_scoped_release no_gil;
    const orthowatch::polygon p = orthowatch::valid_polygon(copy.view());
    found = orthowatch::first_clearance_violation(p, pts, r);
  }
  return found ? py::object(py::int_(*found)) : py::object(py::none());
}

std::vector<orthowatch::cgal::point> cgal_points(const coordinate_array& a) {
  const double* xy = interleaved_xy(a, "vertices");
  std::vector<orthowatch::cgal::point> pts;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) pts.emplace_back(xy[2 * i], xy[2 * i + 1]);
  return pts;
}

bool cgal_is_simple(const coordinate_array& a) {
  const auto pts = cgal_points(a);
  return CGAL::is_simple_2(pts.begin(), pts.end(), orthowatch::cgal::kernel());
}

int cgal_orientation(const coordinate_array& a) {
  const auto pts = cgal_points(a);
  return static_cast<int>(CGAL::orientation_2(pts.begin(), pts.end(), orthowatch::cgal::kernel()));
}

#endif

}  // namespace

PYBIND11_MODULE(_verify, m) {
  m.doc() = "orthowatch exact verifier (CGAL; GPL-3.0-or-later). Use orthowatch.verify.";
  py::register_exception_translator(&orthowatch_bindings::translate_errors);
  m.attr("available") = available;
  m.def("verify", &verify, py::arg("polygon"), py::arg("route"), py::arg("visibility"),
        py::arg("cells_per_strip") = 64, py::arg("holes") = hole_arrays{},
        "Exact coverage check: (covers, uncovered rings, area 'p/q', witness or None). "
        "cells_per_strip sizes the strips the work is split into (the answer does not depend "
        "on it).");
  m.def("clearance_violation", &clearance_violation, py::arg("polygon"), py::arg("route"),
        py::arg("clearance"), py::arg("holes") = hole_arrays{},
        "The first route point whose square footprint of half-width clearance, swept to the "
        "next point, leaves P; None when it never does.");
  m.def("cgal_is_simple", &cgal_is_simple, py::arg("vertices"),
        "CGAL::is_simple_2 on the vertices as given.");
  m.def("cgal_orientation", &cgal_orientation, py::arg("vertices"),
        "CGAL::orientation_2 (1 counter-clockwise, -1 clockwise, 0 collinear).");
}
