// Small helpers shared by the C++ unit tests.
#pragma once

#include <orthowatch/orthowatch.hpp>

#include <initializer_list>
#include <vector>

namespace test {

inline std::vector<double> flat(std::initializer_list<orthowatch::point> pts) {
  std::vector<double> xy;
  for (const auto& p : pts) {
    xy.push_back(p.x);
    xy.push_back(p.y);
  }
  return xy;
}

// The frame defaults to x: most tests pin the x-frame contract (test_orientation.cpp tests the
// others).
inline orthowatch::route solve(const std::vector<double>& xy, orthowatch::visibility v,
                               std::optional<orthowatch::point> start = {},
                               orthowatch::orientation frame = orthowatch::orientation::x) {
  orthowatch::solve_options o;
  o.method = orthowatch::algorithm::paper;
  o.model = v;
  o.start = start;
  o.frame = frame;
  return orthowatch::solve(xy.data(), xy.size() / 2, o);
}

inline std::vector<orthowatch::point> pts(std::initializer_list<orthowatch::point> p) { return p; }

}  // namespace test
