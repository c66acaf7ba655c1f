// SPDX-License-Identifier: MIT
// orthowatch — what a caller asks of solve(): the visibility model, the algorithm, a start point,
// the frame and the step limit. The words are those of docs/definitions.md.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "core/errors.hpp"
#include "core/polygon.hpp"
#include "core/visibility.hpp"

namespace orthowatch {

// paper: the seed paper's method (docs/theory/paper-method.md). heuristic: best effort, not
// optimal: the paper's route simplified while an exact coverage test allows, or the joined route
// (docs/theory/joined-route.md). optimal: fewest bends, then least length, over all routes: the
// exact programmes for x- or y-monotone polygons, else the search over every route (Theorem 11),
// each with a step limit. automatic (the default, "auto"): optimal where it finishes (the search
// with fewer steps), else the heuristic's route (solvers/dispatch.hpp). Which solver runs for
// which case is the solver table (solvers/table.hpp).
enum class algorithm { automatic, paper, heuristic, optimal };

inline const char* algorithm_name(algorithm a) {
  switch (a) {
    case algorithm::automatic: return "auto";
    case algorithm::paper: return "paper";
    case algorithm::heuristic: return "heuristic";
    case algorithm::optimal: break;
  }
  return "optimal";
}

inline algorithm parse_algorithm(const std::string& name) {
  if (name == "auto") return algorithm::automatic;
  if (name == "paper") return algorithm::paper;
  if (name == "heuristic") return algorithm::heuristic;
  if (name == "optimal") return algorithm::optimal;
  throw invalid_argument_error("unknown algorithm '" + name +
                               "' (expected 'auto', 'paper', 'heuristic' or 'optimal')");
}

// Which frame a polygon is solved in. `x`: as given. `y`: with x and y swapped, the route swapped
// back. `automatic`: for optimal, one frame in which P is monotone (an optimum in one frame is
// one in every frame); for paper, every frame that applies, the better route winning (fewer
// bends, then exactly shorter; the x frame on a tie). See solvers/frame.hpp.
enum class orientation { automatic, x, y };

inline const char* orientation_name(orientation o) {
  return o == orientation::automatic ? "auto" : o == orientation::x ? "x" : "y";
}

inline orientation parse_orientation(const std::string& name) {
  if (name == "auto") return orientation::automatic;
  if (name == "x") return orientation::x;
  if (name == "y") return orientation::y;
  throw invalid_argument_error("unknown orientation '" + name + "' (expected 'auto', 'x' or 'y')");
}

struct solve_options {
  visibility model = visibility::rect;
  algorithm method = algorithm::automatic;
  std::optional<point> start;  // fixed variant: a point of P (paper: on its boundary)
  orientation frame = orientation::automatic;
  // The step limit of the exact programmes (the solver table's step-limited rows), after which
  // they stop with invalid_argument_error; empty for each row's default.
  std::optional<std::size_t> max_steps;
  // Seconds after which the exact programmes stop as at their step limit (step_limit_error;
  // auto returns its best covering route then); empty for none (core/interrupt.hpp).
  std::optional<double> time_limit;
  // Asked every few hundred microseconds during the call; true stops it with `interrupted`
  // (the Python bindings ask for Ctrl-C). Empty for none.
  std::function<bool()> interrupt;
};

}  // namespace orthowatch
