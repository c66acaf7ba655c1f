// Solves the U polygon and checks the route exactly with the installed verifier; exits 0 only if
// the route covers under "rect" and a single point at the bottom of the notch does not; and the
// same for the square [0, 3]^2 with the pillar [1, 2]^2, where the corner (0, 0) sees nothing
// behind the pillar.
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
  const double square[] = {0, 0, 3, 0, 3, 3, 0, 3}, pillar[] = {1, 1, 2, 1, 2, 2, 1, 2};
  const orthowatch::polygon_view pillared({square, 4}, {{pillar, 4}});
  const orthowatch::polygon holed = orthowatch::valid_polygon(pillared);
  const orthowatch::route round = orthowatch::solve(pillared);
  const bool round_covers =
      orthowatch::verify(holed, round.points, orthowatch::visibility::rect).covers;
  const bool corner_covers =
      orthowatch::verify(holed, {{0, 0}}, orthowatch::visibility::rect).covers;
  std::printf("route covers: %d, point covers: %d; with the pillar: %d, corner: %d\n", covers,
              point_covers, round_covers, corner_covers);
  return covers && !point_covers && round_covers && !corner_covers ? 0 : 1;
}
