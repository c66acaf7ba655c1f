// SPDX-License-Identifier: GPL-3.0-or-later
// orthowatch._core — pybind11 bindings. Vertex arrays reach C++ as a pointer into the caller's
// numpy buffer (float64, C-contiguous: no copy at all), and the GIL is released while solving.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <orthowatch/covers.hpp>
#include <orthowatch/decomposition.hpp>
#include <orthowatch/orthowatch.hpp>

#include "errors.hpp"

namespace py = pybind11;

namespace {

using vertex_array = py::array_t<double, py::array::c_style | py::array::forcecast>;

struct solve_result {
  orthowatch::solution found;
  double seconds;  // wall time of the core call alone
};

solve_result solve_raw(const vertex_array& vertices, const std::string& visibility,
                       const std::string& algorithm,
                       const std::optional<std::tuple<double, double>>& start,
                       const std::string& orientation, std::optional<std::uint64_t> max_steps) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 2)
    throw orthowatch::invalid_argument_error("vertices must be an (n, 2) array");
  orthowatch::solve_options options;
  options.frame = orthowatch::parse_orientation(orientation);
  options.model = orthowatch::parse_visibility(visibility);
  options.method = orthowatch::parse_algorithm(algorithm);
  if (start) options.start = orthowatch::point{std::get<0>(*start), std::get<1>(*start)};
  if (max_steps) options.step_limit = static_cast<std::size_t>(*max_steps);
  const double* xy = vertices.data();
  const auto n = static_cast<std::size_t>(vertices.shape(0));
  solve_result out;
  {
    py::gil_scoped_release no_gil;
    const auto t0 = std::chrono::steady_clock::now();
    out.found = orthowatch::solve_detailed(xy, n, options);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return out;
}

// The route's points as an (n, 2) float64 array that owns the route's own buffer (no copy: on
// large routes a fresh array costs a pass and page faults). orthowatch::point is two doubles.
static_assert(sizeof(orthowatch::point) == 2 * sizeof(double), "point must be two packed doubles");
py::array_t<double> points_array(orthowatch::route&& r) {
  using points = std::vector<orthowatch::point>;
  auto owned = std::make_unique<points>(std::move(r.points));
  const auto n = static_cast<py::ssize_t>(owned->size());
  const auto* data = reinterpret_cast<const double*>(owned->data());
  py::capsule free_when_done(owned.get(), [](void* p) { delete static_cast<points*>(p); });
  owned.release();  // the capsule owns the points now
  return py::array_t<double>({n, py::ssize_t{2}},
                             {py::ssize_t{sizeof(orthowatch::point)}, py::ssize_t{sizeof(double)}},
                             data, free_when_done);
}

py::tuple solve(const vertex_array& vertices, const std::string& visibility,
                const std::string& algorithm,
                const std::optional<std::tuple<double, double>>& start,
                const std::string& orientation, std::optional<std::uint64_t> max_steps) {
  solve_result res = solve_raw(vertices, visibility, algorithm, start, orientation, max_steps);
  orthowatch::route& r = res.found.path;
  const std::size_t bends = r.bends();
  const double length = r.length();
  return py::make_tuple(points_array(std::move(r)), bends, length,
                        orthowatch::orientation_name(res.found.frame),
                        orthowatch::algorithm_name(res.found.method));
}

py::tuple solve_timed(const vertex_array& vertices, const std::string& visibility,
                      const std::string& algorithm,
                      const std::optional<std::tuple<double, double>>& start,
                      const std::string& orientation, std::optional<std::uint64_t> max_steps) {
  solve_result res = solve_raw(vertices, visibility, algorithm, start, orientation, max_steps);
  orthowatch::route& r = res.found.path;
  const std::size_t bends = r.bends();
  const double length = r.length();
  return py::make_tuple(points_array(std::move(r)), bends, length,
                        orthowatch::orientation_name(res.found.frame),
                        orthowatch::algorithm_name(res.found.method), res.seconds);
}

// Validates a polygon the way solve does (x_monotone) or as any simple orthogonal polygon.
void validate(const vertex_array& vertices, bool x_monotone) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 2)
    throw orthowatch::invalid_argument_error("vertices must be an (n, 2) array");
  const double* xy = vertices.data();
  const auto n = static_cast<std::size_t>(vertices.shape(0));
  py::gil_scoped_release no_gil;
  const orthowatch::ring r = orthowatch::ring::from_xy(xy, n);
  if (x_monotone) {
    orthowatch::for_each_slab(r, [](double, double, double, double) {});
  } else if (auto contact = orthowatch::detail::find_self_contact(r)) {
    throw orthowatch::detail::self_intersection_error(r, *contact);
  }
}

// The vertical decomposition of a simple orthogonal polygon: cells as an (m, 4) array of
// x_left, x_right, y_bottom, y_top; for each cell the indices of its right neighbours; the cells
// in dual-path order (None if the polygon is not a path polygon); and why not (message, vertex).
py::tuple decompose(const vertex_array& vertices) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 2)
    throw orthowatch::invalid_argument_error("vertices must be an (n, 2) array");
  const double* xy = vertices.data();
  const auto n = static_cast<std::size_t>(vertices.shape(0));
  std::optional<orthowatch::vertical_decomposition> d;
  {
    py::gil_scoped_release no_gil;
    const orthowatch::ring r = orthowatch::ring::from_xy(xy, n);
    if (auto contact = orthowatch::detail::find_self_contact(r))
      throw orthowatch::detail::self_intersection_error(r, *contact);
    d.emplace(r);
  }
  const auto& cells = d->cells();
  py::object path = py::none();
  py::object why = py::none();
  {
    const orthowatch::ring r = orthowatch::ring::from_xy(xy, n);
    try {
      path = py::cast(orthowatch::dual_path(r, *d));
    } catch (const orthowatch::not_path_polygon_error& e) {
      why = py::make_tuple(e.what(), e.vertex());
    }
  }
  py::array_t<double> out({static_cast<py::ssize_t>(cells.size()), py::ssize_t{4}});
  auto m = out.mutable_unchecked<2>();
  py::list right;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    m(i, 0) = cells[i].x_left;
    m(i, 1) = cells[i].x_right;
    m(i, 2) = cells[i].y_bottom;
    m(i, 3) = cells[i].y_top;
    right.append(py::cast(d->right_of(i)));
  }
  return py::make_tuple(out, right, path, why);
}

// The CGAL-free exact coverage test that algorithm="heuristic" relies on (covers.hpp).
bool covers(const vertex_array& vertices, const vertex_array& route,
            const std::string& visibility) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 2 || route.ndim() != 2 || route.shape(1) != 2)
    throw orthowatch::invalid_argument_error("vertices and route must be (n, 2) arrays");
  const auto model = orthowatch::parse_visibility(visibility);
  const double* xy = vertices.data();
  const auto n = static_cast<std::size_t>(vertices.shape(0));
  std::vector<orthowatch::point> pts(static_cast<std::size_t>(route.shape(0)));
  for (std::size_t i = 0; i < pts.size(); ++i)
    pts[i] = orthowatch::point{route.data()[2 * i], route.data()[2 * i + 1]};
  py::gil_scoped_release no_gil;
  const orthowatch::ring r = orthowatch::ring::from_xy(xy, n);
  if (auto contact = orthowatch::detail::find_self_contact(r))
    throw orthowatch::detail::self_intersection_error(r, *contact);
  return orthowatch::covers(r, pts, model);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "orthowatch compiled core (use the orthowatch package, not this module)";
  py::register_exception_translator(&orthowatch_bindings::translate_errors);
  m.attr("version") = orthowatch::version;
  m.def("solve", &solve, py::arg("vertices"), py::arg("visibility"), py::arg("algorithm"),
        py::arg("start") = py::none(), py::arg("orientation") = "auto",
        py::arg("max_steps") = py::none(),
        "Solve for an (n, 2) float64 vertex array; returns (points, bends, length, frame).");
  m.def("solve_timed", &solve_timed, py::arg("vertices"), py::arg("visibility"),
        py::arg("algorithm"), py::arg("start") = py::none(), py::arg("orientation") = "auto",
        py::arg("max_steps") = py::none(),
        "Like solve, and also the seconds spent in the C++ core alone.");
  m.def("validate", &validate, py::arg("vertices"), py::arg("x_monotone"),
        "Raise the error solve would raise for these vertices (x_monotone) or that any simple "
        "orthogonal polygon check raises.");
  m.def("covers", &covers, py::arg("vertices"), py::arg("route"), py::arg("visibility"),
        "Exact coverage test without CGAL (the one algorithm='heuristic' uses).");
  m.def("vertical_decomposition", &decompose, py::arg("vertices"),
        "Cells (m, 4) = x_left, x_right, y_bottom, y_top, right neighbours, dual-path order or "
        "None, and (message, vertex) when not a path polygon.");
}
