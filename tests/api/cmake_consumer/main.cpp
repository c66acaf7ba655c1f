// Solves the U polygon under "rect" with the installed header-only orthowatch and checks the
// route. Exit status 0 only when the route is exactly (1,1)-(2,1).
//
// Worked out from docs/theory/paper-method.md: the slabs are [0,1]x[0,3], [1,2]x[0,1], [2,3]x[0,3];
// they form one balanced group with corridor [0,1], so y_1 = M_1 = 1 and Pi = (0,1), (3,1).
// Left cut: slab 0 has hi_0 = 3 >= hi_1 = 1, so a = x_1 = 1. Right cut: slab 2 has
// hi_2 = 3 >= hi_1 = 1, so b = x_2 = 2. One group and a <= b: the route is (1,1), (2,1).
#include <orthowatch/orthowatch.hpp>

#include <array>
#include <cstdio>
#include <vector>

int main() {
  const std::vector<std::array<double, 2>> floor = {{0, 0}, {3, 0}, {3, 3}, {2, 3},
                                                    {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  orthowatch::solve_options options;
  options.model = orthowatch::visibility::rect;
  options.method = orthowatch::algorithm::paper;  // the default, auto, would pick optimal
  const orthowatch::route r = orthowatch::solve(floor, options);

  std::printf("orthowatch %s: %zu points, %zu bends, length %.17g:", orthowatch::version,
              r.points.size(), r.bends(), r.length());
  for (const orthowatch::point& p : r.points) std::printf(" (%.17g, %.17g)", p.x, p.y);
  std::printf("\n");

  const bool ok = r.points.size() == 2 && r.points[0].x == 1 && r.points[0].y == 1 &&
                  r.points[1].x == 2 && r.points[1].y == 1 && r.bends() == 0 &&
                  r.length() == 1;
  return ok ? 0 : 1;
}
