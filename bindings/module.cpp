// SPDX-License-Identifier: GPL-3.0-or-later
// orthowatch._core — pybind11 bindings. Vertex arrays reach C++ as a pointer into the caller's
// numpy buffer (float64, C-contiguous: no copy at all), and the GIL is released while solving.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <optional>
#include <string>
#include <tuple>

#include <orthowatch/orthowatch.hpp>

namespace py = pybind11;

namespace {

using vertex_array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Raises the Python class `name` of orthowatch._errors with message and optional attributes.
void raise_python(const char* name, const char* message, py::dict attributes = {}) {
  py::object cls = py::module_::import("orthowatch._errors").attr(name);
  py::object exc = cls(message);
  for (auto item : attributes) py::setattr(exc, item.first, item.second);
  PyErr_SetObject(cls.ptr(), exc.ptr());
}

void translate_errors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const orthowatch::invalid_polygon_error& e) {
    py::dict attrs;
    attrs["defect"] = orthowatch::defect_name(e.which());
    attrs["vertex"] = e.vertex() == orthowatch::invalid_polygon_error::no_vertex
                          ? py::object(py::none())
                          : py::object(py::int_(e.vertex()));
    const bool monotone = dynamic_cast<const orthowatch::not_monotone_error*>(&e) != nullptr;
    raise_python(monotone ? "NotMonotoneError" : "InvalidPolygonError", e.what(), attrs);
  } catch (const orthowatch::invalid_start_error& e) {
    raise_python("InvalidStartError", e.what());
  } catch (const orthowatch::invalid_argument_error& e) {
    raise_python("InvalidArgumentError", e.what());
  } catch (const orthowatch::error& e) {
    raise_python("OrthowatchError", e.what());
  }
}

struct solve_result {
  orthowatch::route route;
  double seconds;  // wall time of the core call alone
};

solve_result solve_raw(const vertex_array& vertices, const std::string& visibility,
                       const std::string& algorithm,
                       const std::optional<std::tuple<double, double>>& start) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 2)
    throw orthowatch::invalid_argument_error("vertices must be an (n, 2) array");
  orthowatch::solve_options options;
  options.model = orthowatch::parse_visibility(visibility);
  options.method = orthowatch::parse_algorithm(algorithm);
  if (start) options.start = orthowatch::point{std::get<0>(*start), std::get<1>(*start)};
  const double* xy = vertices.data();
  const auto n = static_cast<std::size_t>(vertices.shape(0));
  solve_result out;
  {
    py::gil_scoped_release no_gil;
    const auto t0 = std::chrono::steady_clock::now();
    out.route = orthowatch::solve(xy, n, options);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return out;
}

py::array_t<double> points_array(const orthowatch::route& r) {
  py::array_t<double> pts({static_cast<py::ssize_t>(r.points.size()), py::ssize_t{2}});
  auto m = pts.mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    m(i, 0) = r.points[i].x;
    m(i, 1) = r.points[i].y;
  }
  return pts;
}

py::tuple solve(const vertex_array& vertices, const std::string& visibility,
                const std::string& algorithm,
                const std::optional<std::tuple<double, double>>& start) {
  const solve_result res = solve_raw(vertices, visibility, algorithm, start);
  return py::make_tuple(points_array(res.route), res.route.bends(), res.route.length());
}

py::tuple solve_timed(const vertex_array& vertices, const std::string& visibility,
                      const std::string& algorithm,
                      const std::optional<std::tuple<double, double>>& start) {
  const solve_result res = solve_raw(vertices, visibility, algorithm, start);
  return py::make_tuple(points_array(res.route), res.route.bends(), res.route.length(),
                        res.seconds);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "orthowatch compiled core (use the orthowatch package, not this module)";
  py::register_exception_translator(&translate_errors);
  m.attr("version") = orthowatch::version;
  m.def("solve", &solve, py::arg("vertices"), py::arg("visibility"), py::arg("algorithm"),
        py::arg("start") = py::none(),
        "Solve for an (n, 2) float64 vertex array; returns (points, bends, length).");
  m.def("solve_timed", &solve_timed, py::arg("vertices"), py::arg("visibility"),
        py::arg("algorithm"), py::arg("start") = py::none(),
        "Like solve, and also the seconds spent in the C++ core alone.");
}
