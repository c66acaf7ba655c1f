// Solves the U polygon and checks the route exactly with the installed verifier; exits 0 only if
// the route covers under "rect" and a single point at the bottom of the notch does not.
#include <orthowatch/orthowatch.hpp>
#include <orthowatch/verify.hpp>

#include <cstdio>
#include <vector>

int main() {
  const std::vector<double> u = {0, 0, 3, 0, 3, 3, 2, 3, 2, 1, 1, 1, 1, 3, 0, 3};
  const orthowatch::route route = orthowatch::solve(u.data(), 8);
  const orthowatch::ring ring = orthowatch::simple_orthogonal_ring(u.data(), 8);
  const bool covers = orthowatch::verify(ring, route.points, orthowatch::visibility::rect).covers;
  const bool point_covers =
      orthowatch::verify(ring, {{1.5, 1}}, orthowatch::visibility::rect).covers;
  std::printf("route covers: %d, point covers: %d\n", covers, point_covers);
  return covers && !point_covers ? 0 : 1;
}
