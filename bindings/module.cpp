// SPDX-License-Identifier: MIT
// orthowatch._core — pybind11 bindings over the public C++ API (orthowatch.hpp); they only
// convert. Vertex arrays (the outer ring, and a list of holes) are copied with the GIL held, in
// one memcpy per ring (polygon_arrays.hpp says why), and the GIL is released while the core
// runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <orthowatch/orthowatch.hpp>

#include "errors.hpp"
#include "occupancy_grid.hpp"
#include "polygon_arrays.hpp"

namespace py = pybind11;
using orthowatch_bindings::points_of;
using orthowatch_bindings::polygon_copy;
using orthowatch_bindings::vertex_array;
using hole_arrays = std::vector<vertex_array>;

namespace {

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

using optional_point = std::optional<std::tuple<double, double>>;

// solve's options from the Python arguments; the interrupt hook asks Python for Ctrl-C.
orthowatch::solve_options options_of(const std::string& visibility, const std::string& algorithm,
                                     const optional_point& start, const std::string& orientation,
                                     std::optional<std::uint64_t> max_steps,
                                     std::optional<double> time_limit) {
  orthowatch::solve_options options;
  options.time_limit = time_limit;
  options.interrupt = orthowatch_bindings::python_signals_hook();
  options.frame = orthowatch::parse_orientation(orientation);
  options.model = orthowatch::parse_visibility(visibility);
  options.method = orthowatch::parse_algorithm(algorithm);
  if (start) options.start = orthowatch::point{std::get<0>(*start), std::get<1>(*start)};
  if (max_steps) options.max_steps = static_cast<std::size_t>(*max_steps);
  return options;
}

// (points, bends, length, frame, algorithm, seconds in the C++ core alone, solver, proven
// optimal).
py::tuple solve(const vertex_array& vertices, const std::string& visibility,
                const std::string& algorithm,
                const std::optional<std::tuple<double, double>>& start,
                const std::string& orientation, std::optional<std::uint64_t> max_steps,
                const hole_arrays& holes, std::optional<double> time_limit) {
  const polygon_copy polygon(vertices, holes);
  const orthowatch::solve_options options =
      options_of(visibility, algorithm, start, orientation, max_steps, time_limit);
  orthowatch::solution found;
  double seconds;
  {
    py::gil_scoped_release no_gil;
    const auto t0 = std::chrono::steady_clock::now();
    found = orthowatch::solve_detailed(polygon.view(), options);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  orthowatch::route& r = found.found;
  const std::size_t bends = r.bends();
  const double length = r.length();
  return py::make_tuple(points_array(std::move(r)), bends, length,
                        orthowatch::orientation_name(found.frame),
                        orthowatch::algorithm_name(found.method), seconds,
                        found.solver->function, found.proven_optimal());
}

// A (n, 2) float64 array of a ring's interleaved x, y doubles.
py::array_t<double> ring_array(const std::vector<double>& xy) {
  py::array_t<double> out({static_cast<py::ssize_t>(xy.size() / 2), py::ssize_t{2}});
  std::copy(xy.begin(), xy.end(), out.mutable_data());
  return out;
}

// [outer, hole, ...] of a piece, as arrays.
py::list piece_rings(const orthowatch::region_piece& piece) {
  py::list rings;
  rings.append(ring_array(piece.outer));
  for (const std::vector<double>& h : piece.holes) rings.append(ring_array(h));
  return rings;
}

// The pieces of the erosion by [-r, r]^2, largest first: a list of [outer, hole, ...].
py::list eroded(const vertex_array& vertices, const hole_arrays& holes, double r) {
  const polygon_copy polygon(vertices, holes);
  std::vector<orthowatch::region_piece> pieces;
  {
    const orthowatch::interrupt_scope ctrl_c(orthowatch_bindings::python_signals_hook(), {});
    py::gil_scoped_release no_gil;
    pieces = orthowatch::eroded(polygon.view(), r);
  }
  py::list out;
  for (const orthowatch::region_piece& piece : pieces) out.append(piece_rings(piece));
  return out;
}

// solve's tuple, then the robot's piece [outer, hole, ...], the number of pieces, the detours
// and the unseen rectangles as an (m, 4) array of x_min, x_max, y_min, y_max.
py::tuple solve_with_clearance(const vertex_array& vertices, const hole_arrays& holes, double r,
                               bool report_unseen, const std::string& visibility,
                               const std::string& algorithm,
                               const std::optional<std::tuple<double, double>>& start,
                               const std::string& orientation,
                               std::optional<std::uint64_t> max_steps,
                               std::optional<double> time_limit) {
  const polygon_copy polygon(vertices, holes);
  const orthowatch::solve_options options =
      options_of(visibility, algorithm, start, orientation, max_steps, time_limit);
  orthowatch::clearance_solution found;
  double seconds;
  {
    py::gil_scoped_release no_gil;
    const auto t0 = std::chrono::steady_clock::now();
    found = orthowatch::solve_with_clearance(polygon.view(), r, report_unseen, options);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  orthowatch::route& route = found.planned.found;
  const std::size_t bends = route.bends();
  const double length = route.length();
  py::array_t<double> unseen({static_cast<py::ssize_t>(found.unseen.size()), py::ssize_t{4}});
  auto u = unseen.mutable_unchecked<2>();
  for (std::size_t i = 0; i < found.unseen.size(); ++i) {
    const orthowatch::rectangle& b = found.unseen[i];
    u(i, 0) = b.x_min;
    u(i, 1) = b.x_max;
    u(i, 2) = b.y_min;
    u(i, 3) = b.y_max;
  }
  return py::make_tuple(points_array(std::move(route)), bends, length,
                        orthowatch::orientation_name(found.planned.frame),
                        orthowatch::algorithm_name(found.planned.method), seconds,
                        found.planned.solver->function, piece_rings(found.reachable),
                        found.pieces, found.detours, unseen);
}

std::size_t bends_lower_bound(const vertex_array& vertices,
                              const std::optional<std::tuple<double, double>>& start,
                              const hole_arrays& holes) {
  const polygon_copy polygon(vertices, holes);
  std::optional<orthowatch::point> s;
  if (start) s = orthowatch::point{std::get<0>(*start), std::get<1>(*start)};
  const orthowatch::interrupt_scope ctrl_c(orthowatch_bindings::python_signals_hook(), {});
  py::gil_scoped_release no_gil;
  return orthowatch::bends_lower_bound(polygon.view(), s);
}

void validate(const vertex_array& vertices, bool x_monotone, const hole_arrays& holes) {
  const polygon_copy polygon(vertices, holes);
  py::gil_scoped_release no_gil;
  orthowatch::validate(polygon.view(), x_monotone ? orthowatch::polygon_class::x_monotone
                                           : orthowatch::polygon_class::any);
}

// The vertical decomposition of a simple orthogonal polygon: cells as an (m, 4) array of
// x_left, x_right, y_bottom, y_top; for each cell the indices of its right neighbours; the cells
// in dual-path order (None if the polygon is not a path polygon); and why not (message, vertex).
py::tuple decompose(const vertex_array& vertices, const hole_arrays& holes) {
  const polygon_copy polygon(vertices, holes);
  std::optional<orthowatch::decomposition> d;
  {
    py::gil_scoped_release no_gil;
    d.emplace(orthowatch::decompose(polygon.view()));
  }
  const auto& cells = d->vertical.cells();
  py::object why = py::none();
  if (d->not_path) {
    const std::size_t v = d->not_path->vertex();
    why = py::make_tuple(d->not_path->what(), v == orthowatch::invalid_polygon_error::no_vertex
                                                  ? py::object(py::none())
                                                  : py::object(py::int_(v)));
  }
  py::array_t<double> out({static_cast<py::ssize_t>(cells.size()), py::ssize_t{4}});
  auto m = out.mutable_unchecked<2>();
  py::list right;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    m(i, 0) = cells[i].x_left;
    m(i, 1) = cells[i].x_right;
    m(i, 2) = cells[i].y_bottom;
    m(i, 3) = cells[i].y_top;
    right.append(py::cast(d->vertical.right_of(i)));
  }
  return py::make_tuple(out, right, py::cast(d->path_order), why);
}

// The CGAL-free exact coverage test that algorithm="heuristic" relies on.
bool covers(const vertex_array& vertices, const vertex_array& route,
            const std::string& visibility, const hole_arrays& holes) {
  const polygon_copy polygon(vertices, holes);
  const std::vector<orthowatch::point> pts = points_of(route, "route");
  const auto model = orthowatch::parse_visibility(visibility);
  const orthowatch::interrupt_scope ctrl_c(orthowatch_bindings::python_signals_hook(), {});
  py::gil_scoped_release no_gil;
  return orthowatch::covers(polygon.view(), pts.data(), pts.size(), model);
}

// The solver table, a dict per row (orthowatch.solver_table()).
py::list solver_table() {
  py::list rows;
  for (const orthowatch::solver_case& row : orthowatch::solver_table()) {
    py::dict d;
    d["algorithm"] = orthowatch::algorithm_name(row.method);
    d["visibility"] = orthowatch::models_name(row.model);
    d["start"] = orthowatch::start_kind_name(row.start);
    d["polygon"] = orthowatch::polygon_class_name(row.shape);
    d["function"] = row.function;
    d["guarantee"] = orthowatch::guarantee_name(row.promise);
    d["cost"] = row.cost;
    d["max_steps"] = row.default_max_steps == 0 ? py::object(py::none())
                                                : py::object(py::int_(row.default_max_steps));
    d["auto_max_steps"] = row.auto_max_steps == 0 ? d["max_steps"]
                                                   : py::object(py::int_(row.auto_max_steps));
    d["max_vertices"] = row.max_vertices == 0 ? py::object(py::none())
                                              : py::object(py::int_(row.max_vertices));
    d["basis"] = row.basis;
    d["doc"] = row.doc;
    rows.append(d);
  }
  return rows;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "orthowatch compiled core (use the orthowatch package, not this module)";
  py::register_exception_translator(&orthowatch_bindings::translate_errors);
  m.attr("version") = orthowatch::version;
  m.def("solve", &solve, py::arg("vertices"), py::arg("visibility"), py::arg("algorithm"),
        py::arg("start") = py::none(), py::arg("orientation") = "auto",
        py::arg("max_steps") = py::none(), py::arg("holes") = hole_arrays{},
        py::arg("time_limit") = py::none(),
        "Solve for an (n, 2) float64 vertex array and (m, 2) hole arrays; returns (points, "
        "bends, length, frame, algorithm, seconds in the core, solver, proven optimal).");
  m.def("solve_with_clearance", &solve_with_clearance, py::arg("vertices"), py::arg("holes"),
        py::arg("clearance"), py::arg("report_unseen"), py::arg("visibility"),
        py::arg("algorithm"), py::arg("start") = py::none(), py::arg("orientation") = "auto",
        py::arg("max_steps") = py::none(), py::arg("time_limit") = py::none(),
        "solve's tuple for a robot of half-width clearance, then its piece of the erosion, the "
        "number of pieces, the detours and the unseen rectangles (m, 4).");
  m.def("eroded", &eroded, py::arg("vertices"), py::arg("holes"), py::arg("clearance"),
        "The pieces of the erosion by [-clearance, clearance]^2, largest first, each "
        "[outer, hole, ...].");
  m.def("bends_lower_bound", &bends_lower_bound, py::arg("vertices"),
        py::arg("start") = py::none(), py::arg("holes") = hole_arrays{},
        "A lower bound on the bends of every covering route (from start), in both models.");
  m.def("validate", &validate, py::arg("vertices"), py::arg("x_monotone"),
        py::arg("holes") = hole_arrays{},
        "Raise the error solve would raise for these vertices (x_monotone) or that the check "
        "of any orthogonal polygon (holes allowed) raises.");
  m.def("covers", &covers, py::arg("vertices"), py::arg("route"), py::arg("visibility"),
        py::arg("holes") = hole_arrays{},
        "Exact coverage test without CGAL (the one algorithm='heuristic' uses).");
  m.def("vertical_decomposition", &decompose, py::arg("vertices"),
        py::arg("holes") = hole_arrays{},
        "Cells (m, 4) = x_left, x_right, y_bottom, y_top, right neighbours, dual-path order or "
        "None, and (message, vertex) when not a path polygon.");
  m.def("solver_table", &solver_table, "The solver table, a dict per row, in dispatch order.");
  bind_occupancy_grid(m);
}
