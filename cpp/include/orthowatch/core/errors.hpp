// SPDX-License-Identifier: MIT
// orthowatch — error types. Every defect in the input gets a typed exception that names it and,
// where one exists, the vertex index in the caller's input.
#pragma once

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace orthowatch {

// Root of every error orthowatch throws.
class error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What is wrong with a polygon.
enum class defect {
  too_few_vertices,
  non_finite,
  not_axis_parallel,
  spike,
  self_intersection,
  not_monotone,
  not_path_polygon,
  rings_touch,   // a hole meets the outer ring or another hole
  hole_outside,  // a hole that is not inside the outer ring, or lies inside another hole
};

inline const char* defect_name(defect d) {
  switch (d) {
    case defect::too_few_vertices: return "too_few_vertices";
    case defect::non_finite: return "non_finite";
    case defect::not_axis_parallel: return "not_axis_parallel";
    case defect::spike: return "spike";
    case defect::self_intersection: return "self_intersection";
    case defect::not_monotone: return "not_monotone";
    case defect::not_path_polygon: return "not_path_polygon";
    case defect::rings_touch: return "rings_touch";
    case defect::hole_outside: return "hole_outside";
  }
  return "unknown";
}

// The input is not a simple orthogonal polygon (or not one the chosen algorithm accepts).
class invalid_polygon_error : public error {
 public:
  static constexpr std::size_t no_vertex = std::numeric_limits<std::size_t>::max();

  invalid_polygon_error(defect d, std::size_t vertex, const std::string& what,
                        std::size_t ring = 0)
      : error(what), defect_(d), vertex_(vertex), ring_(ring) {}

  defect which() const noexcept { return defect_; }
  // Index into the caller's ring, or no_vertex when the defect has no single vertex.
  std::size_t vertex() const noexcept { return vertex_; }
  // The ring of that vertex: 0 the outer ring, k the k-th hole (as in a GeoJSON Polygon).
  std::size_t ring() const noexcept { return ring_; }

 private:
  defect defect_;
  std::size_t vertex_;
  std::size_t ring_;
};

// A simple orthogonal polygon that is not x-monotone.
class not_monotone_error : public invalid_polygon_error {
 public:
  not_monotone_error(std::size_t vertex, const std::string& what)
      : invalid_polygon_error(defect::not_monotone, vertex, what) {}

 protected:
  not_monotone_error(defect d, std::size_t vertex, const std::string& what)
      : invalid_polygon_error(d, vertex, what) {}
};

// A simple orthogonal polygon that is neither x-monotone nor a path polygon (its vertical
// decomposition's dual graph is not a path: some rectangle has three or more neighbours). It is a
// not_monotone_error too, so handlers written for x-monotone-only solving still catch it.
class not_path_polygon_error : public not_monotone_error {
 public:
  // The rectangle with three or more neighbours, and the named vertex's coordinates.
  struct offending_rectangle {
    double x_left = 0, x_right = 0, y_bottom = 0, y_top = 0;
    std::size_t neighbours = 0;
    double vertex_x = 0, vertex_y = 0;
  };

  not_path_polygon_error(std::size_t vertex, const std::string& what)
      : not_monotone_error(defect::not_path_polygon, vertex, what) {}
  not_path_polygon_error(std::size_t vertex, const std::string& what, offending_rectangle r)
      : not_monotone_error(defect::not_path_polygon, vertex, what), rectangle_(r) {}

  const offending_rectangle& rectangle() const noexcept { return rectangle_; }

 private:
  offending_rectangle rectangle_;
};

// The fixed variant's start point is not on the boundary of P (or is not finite).
class invalid_start_error : public error {
 public:
  using error::error;
};

// A route that is not a valid route in P: empty, non-finite, diagonal, or leaving P.
class invalid_route_error : public error {
 public:
  static constexpr std::size_t no_point = static_cast<std::size_t>(-1);
  invalid_route_error(std::size_t point_index, const std::string& what)
      : error(what), index_(point_index) {}
  std::size_t index() const noexcept { return index_; }  // route point, or no_point

 private:
  std::size_t index_;
};

// A robot of the requested clearance cannot do the job: it fits nowhere in P, part of P is
// seen from nowhere it can go, or part of P stays unseen from the route planned for it
// (clearance/clearance_route.hpp). `witness` is a point
// of P left unseen (none when the robot fits nowhere); `pieces` the number of pieces its free
// space falls into.
class clearance_error : public error {
 public:
  enum class reason { does_not_fit, unseeable, part_unseen };
  clearance_error(reason why, const std::string& what, std::size_t pieces = 0,
                  bool has_witness = false, double witness_x = 0, double witness_y = 0)
      : error(what), why_(why), pieces_(pieces), has_witness_(has_witness),
        witness_x_(witness_x), witness_y_(witness_y) {}
  reason why() const noexcept { return why_; }
  std::size_t pieces() const noexcept { return pieces_; }
  bool has_witness() const noexcept { return has_witness_; }
  double witness_x() const noexcept { return witness_x_; }
  double witness_y() const noexcept { return witness_y_; }

 private:
  reason why_;
  std::size_t pieces_;
  bool has_witness_;
  double witness_x_, witness_y_;
};

// An option that does not name a known visibility model or algorithm.
class invalid_argument_error : public error {
 public:
  using error::error;
};

// An exact programme stopped at its step limit (solve_options::max_steps) before it finished.
class step_limit_error : public invalid_argument_error {
 public:
  using invalid_argument_error::invalid_argument_error;
};

}  // namespace orthowatch
