// SPDX-License-Identifier: MIT
// orthowatch — the step limit of the exact programmes (Theorems 7, 8 and 9): one error, worded
// per programme. `max_steps` is its one name, in C++ (solve_options::max_steps), in Python
// (solve(..., max_steps=)) and on the command line (--max-steps).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "../../core/errors.hpp"
#include "../../core/interrupt.hpp"

namespace orthowatch {
namespace detail {

// What a programme is, for its step-limit error.
struct step_limited_programme {
  const char* what;     // "under visibility 'axis' without a start point runs ..."
  const char* doc;      // its proof, in docs/theory/
  const char* theorem;  // "Theorem 7"
  const char* counted;  // what a step is
  const char* instead;  // the cheaper cases to suggest
};

inline constexpr step_limited_programme axis_without_start_limit{
    "under visibility 'axis' without a start point runs an exact polynomial programme",
    "docs/theory/axis-float-programme.md", "Theorem 7", "states settled, boundaries scanned",
    "or a start point on an end wall"};
inline constexpr step_limited_programme axis_start_anywhere_limit{
    "under visibility 'axis' from a start point off the end walls runs an exact polynomial "
    "programme",
    "docs/theory/axis-start-anywhere.md", "Theorem 8", "states reached",
    "or a start point on an end wall"};
inline constexpr step_limited_programme rect_start_anywhere_limit{
    "under visibility 'rect' from a start point that sees neither side of P runs an exact search "
    "over every route",
    "docs/theory/rect-start-anywhere.md", "Theorem 9", "states reached",
    "or a start point in U_L or U_R (Theorem 3)"};

[[noreturn]] inline void throw_step_limit(const step_limited_programme& p, std::size_t limit) {
  throw step_limit_error(std::string("algorithm 'optimal' ") + p.what + " (" + p.doc + ", " +
                         p.theorem + "); this polygon needs more than its limit of " +
                         std::to_string(limit) + " steps (" + p.counted +
                         "): raise it (max_steps), or use algorithm 'heuristic' or 'paper', " +
                         p.instead);
}

// The step budget of one solve: `left` steps remain of `limit`; then the programme's error.
struct step_budget {
  std::size_t left, limit;
  const step_limited_programme* programme;
  void spend(std::size_t steps) {
    if (steps > left) throw_step_limit(*programme, limit);
    left -= steps;
    poll_deadline(steps);  // the caller's interrupt hook and time limit
  }
};

}  // namespace detail
}  // namespace orthowatch
