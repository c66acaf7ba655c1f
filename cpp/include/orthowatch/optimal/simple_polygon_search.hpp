// SPDX-License-Identifier: MIT
// orthowatch — algorithm="optimal" for every simple orthogonal polygon (dispatch gives it those
// monotone in neither direction), from no start or any start in P: an exhaustive search over
// the routes on the candidate grid, pruned by lower bounds (Theorem 11,
// docs/theory/simple-polygon-search.md).
//
// - Lemma 11b: some optimal route (fewest bends, then least length) has its vertices on the
//   grid of the polygon's and the start's coordinates. So the search enumerates grid routes:
//   sequences of segments along chords of P, each turning (90 degrees, or a U-turn back along
//   its chord) at a grid point; k segments are k - 1 bends.
// - Iterative deepening on k, from the chord-packing bound (Theorem 10) up to the incumbent's
//   segments (the joined route, or any covering route the caller has). Within one k a depth-
//   first search keeps the shortest covering route found; a branch stops when
//   (i) its length already reaches the best one's (lengths only grow),
//   (ii) the chords within its remaining segments of the chord graph cannot see all of P, or
//   (iii) a packing of unseen atoms, no two seen by one chord, needs more segments than remain.
//   A state (point, heading, segments left, atoms seen) that (ii) or (iii) kills in every
//   branch is remembered as dead.
// - If no grid route with fewer segments covers, and none with the incumbent's segments is
//   exactly shorter, the incumbent is optimal too (Lemma 11b: the grid holds an optimum).
//
// Cost: exponential in the route's bends. Every state reached is a step, and so are every 64
// atoms its packing looks at, every 64 words of the atom sets its moves write, and every cell
// and 64 cell tests of the grid's precomputation: the steps bound the time on large grids too.
// At `max_steps` it stops with step_limit_error.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "../bounds/chord_packing.hpp"
#include "../core/errors.hpp"
#include "../core/exact_sum.hpp"
#include "../core/polygon.hpp"
#include "../core/route.hpp"
#include "../core/visibility.hpp"
#include "detail/candidate_grid.hpp"
#include "detail/step_limit.hpp"

namespace orthowatch {

namespace optimal {
// The most steps (states reached; 64 atoms packed or words of atom sets written; cells and 64
// cell tests of the grid's precomputation) of one search.
inline constexpr std::size_t simple_polygon_search_max_steps = std::size_t{1} << 21;
// The steps algorithm "auto" gives it before it returns the heuristic's route instead: a few
// tens of milliseconds.
inline constexpr std::size_t simple_polygon_search_auto_max_steps = std::size_t{1} << 17;
}  // namespace optimal

namespace detail {

inline constexpr step_limited_programme simple_polygon_search_limit{
    "for a polygon monotone in neither direction runs an exhaustive search over the routes on "
    "its grid",
    "docs/theory/simple-polygon-search.md", "Theorem 11",
    "states reached, 64 atoms or words of atom sets, cells or 64 cell tests of the grid",
    "or a smaller polygon"};

// Headings: +x, -x, +y, -y; `none` before the first segment.
enum heading : int { east = 0, west = 1, north = 2, south = 3, none = 4 };
inline bool heading_vertical(int h) { return h >= north; }
inline int reverse_heading(int h) { return h ^ 1; }

// The chord graph: chords joined where they cross. reach(c, t): the atoms seen by every chord
// within t steps of c. Witness packing: the atoms, fewest seeing chords first.
class chord_reach {
 public:
  chord_reach(const candidate_grid& g, std::size_t max_steps_out, step_budget& budget)
      : g_(g), depth_(max_steps_out + 1) {
    const std::size_t c = g.chords().size(), w = g.words();
    std::vector<std::vector<std::size_t>> next(c);
    for (std::size_t i = 0; i < g.xs().size(); ++i)
      for (std::size_t j = 0; j < g.ys().size(); ++j) {
        if (!g.point_in_p(i, j)) continue;
        const std::size_t h = g.chord_through(i, j, false), v = g.chord_through(i, j, true);
        next[h].push_back(v);
        next[v].push_back(h);
      }
    budget.spend(1 + c * (c + depth_ * w) / 64);
    reach_.assign(c * depth_ * w, 0);
    std::vector<std::size_t> distance(c);
    for (std::size_t from = 0; from < c; ++from) {
      std::fill(distance.begin(), distance.end(), no_chord);
      std::vector<std::size_t> queue{from};
      distance[from] = 0;
      for (std::size_t q = 0; q < queue.size(); ++q)
        for (std::size_t to : next[queue[q]])
          if (distance[to] == no_chord) {
            distance[to] = distance[queue[q]] + 1;
            queue.push_back(to);
          }
      // Each chord into the row of its distance (the last row holds every chord reached at
      // all, so that reach() may clamp t to it), then every row into the next.
      std::uint64_t* rows = &reach_[from * depth_ * w];
      for (std::size_t to = 0; to < c; ++to) {
        if (distance[to] == no_chord) continue;
        const std::uint64_t* seen = g.seen_by_chord(to);
        std::uint64_t* row = rows + std::min(distance[to], depth_ - 1) * w;
        for (std::size_t k = 0; k < w; ++k) row[k] |= seen[k];
      }
      for (std::size_t t = 1; t < depth_; ++t)
        for (std::size_t k = 0; k < w; ++k) rows[t * w + k] |= rows[(t - 1) * w + k];
    }
    sort_witnesses();
  }

  // The atoms seen by the chords within t steps of chord c; for t at or past the last row,
  // by every chord c reaches.
  const std::uint64_t* reach(std::size_t c, std::size_t t) const {
    return &reach_[(c * depth_ + std::min(t, depth_ - 1)) * g_.words()];
  }

  // A lower bound on the segments still needed when `seen` is seen: greedily packed unseen
  // atoms, no two seen by one chord (each segment lies in one chord, and sees only what it
  // sees). Stops once the count exceeds `enough`.
  std::size_t packing(const std::uint64_t* seen, std::size_t enough,
                      std::vector<std::uint64_t>& used) const {
    used.assign(chord_words_, 0);
    std::size_t count = 0;
    for (std::size_t a : witness_order_) {
      if (seen[a / 64] >> (a % 64) & 1) continue;
      const std::uint64_t* by = &seeing_[a * chord_words_];
      bool free = true;
      for (std::size_t k = 0; k < chord_words_ && free; ++k) free = (by[k] & used[k]) == 0;
      if (!free) continue;
      for (std::size_t k = 0; k < chord_words_; ++k) used[k] |= by[k];
      if (++count > enough) break;
    }
    return count;
  }

 private:
  void sort_witnesses() {
    const std::size_t c = g_.chords().size();
    chord_words_ = (c + 63) / 64;
    seeing_.assign(g_.atoms() * chord_words_, 0);
    std::vector<std::size_t> count(g_.atoms(), 0);
    for (std::size_t k = 0; k < c; ++k) {
      const std::uint64_t* seen = g_.seen_by_chord(k);
      for (std::size_t a = 0; a < g_.atoms(); ++a)
        if (seen[a / 64] >> (a % 64) & 1) {
          seeing_[a * chord_words_ + k / 64] |= std::uint64_t{1} << (k % 64);
          ++count[a];
        }
    }
    witness_order_.resize(g_.atoms());
    for (std::size_t a = 0; a < g_.atoms(); ++a) witness_order_[a] = a;
    std::stable_sort(witness_order_.begin(), witness_order_.end(),
                     [&](std::size_t x, std::size_t y) { return count[x] < count[y]; });
  }

  const candidate_grid& g_;
  std::size_t depth_;
  std::vector<std::uint64_t> reach_;
  std::size_t chord_words_ = 0;
  std::vector<std::uint64_t> seeing_;  // per atom, the chords that see it
  std::vector<std::size_t> witness_order_;
};

inline std::size_t count_bits(std::uint64_t w) {
#if defined(__GNUC__) || defined(__clang__)
  return static_cast<std::size_t>(__builtin_popcountll(w));
#else
  std::size_t n = 0;
  for (; w; w &= w - 1) ++n;
  return n;
#endif
}

inline bool sees_all(const std::uint64_t* seen, const atom_bits& all) {
  for (std::size_t k = 0; k < all.size(); ++k)
    if (seen[k] != all[k]) return false;
  return true;
}

// The depth-first search of one segment count, sharing its dead states with the next.
class grid_route_search {
 public:
  grid_route_search(const candidate_grid& g, const chord_reach& reach, step_budget& budget)
      : g_(g), reach_(reach), budget_(budget) {}

  // The shortest covering grid route of exactly `segments` segments from the grid point
  // `start` (any grid point of P when empty) that is exactly shorter than `shorter_than`.
  std::optional<std::vector<std::pair<std::size_t, std::size_t>>> shortest(
      std::size_t segments, std::optional<std::pair<std::size_t, std::size_t>> start,
      std::optional<exact_sum> shorter_than) {
    best_length_ = std::move(shorter_than);
    best_.clear();
    found_ = false;
    const atom_bits nothing(g_.words(), 0);
    path_.clear();
    for (std::size_t i = 0; i < g_.xs().size(); ++i)
      for (std::size_t j = 0; j < g_.ys().size(); ++j) {
        if (start && *start != std::make_pair(i, j)) continue;
        if (!g_.point_in_p(i, j)) continue;
        path_.assign(1, {i, j});
        descend(i, j, none, no_chord, segments, nothing.data(), exact_sum());
      }
    if (!found_) return std::nullopt;
    return best_;
  }

 private:
  struct move {
    std::size_t i, j, chord;
    int heading;
    atom_bits seen;
    std::size_t gain;
  };

  // false: dead (no covering completion at all below); true: found, or cut by length.
  bool descend(std::size_t i, std::size_t j, int heading, std::size_t chord, std::size_t left,
               const std::uint64_t* seen, const exact_sum& length) {
    budget_.spend(1);
    if (left == 0) {
      if (!sees_all(seen, g_.all_atoms())) return false;
      if (!best_length_ || compare(length, *best_length_) < 0) {
        best_length_ = length;
        best_ = path_;
        found_ = true;
      }
      return true;
    }
    if (best_length_ && compare(length, *best_length_) >= 0) return true;
    if (chord != no_chord && !could_see_all(seen, chord, left)) return false;
    budget_.spend(g_.atoms() / 64);  // the packing looks at every atom
    if (reach_.packing(seen, left, used_) > left) return false;
    std::string key;
    if (heading != none) {
      key = state_key(i, j, heading, left, seen);
      if (dead_.count(key)) return false;
    }
    std::vector<move> moves = moves_from(i, j, heading, seen);
    budget_.spend(moves.size() * g_.words() / 64);  // the bitsets written: time on large grids
    bool alive = false;
    for (const move& m : moves) {
      exact_sum longer = length;
      longer.add_distance(heading_vertical(m.heading) ? g_.ys()[j] : g_.xs()[i],
                          heading_vertical(m.heading) ? g_.ys()[m.j] : g_.xs()[m.i]);
      path_.push_back({m.i, m.j});
      alive |= descend(m.i, m.j, m.heading, m.chord, left - 1, m.seen.data(), longer);
      path_.pop_back();
    }
    if (!alive && heading != none) {
      budget_.spend(1);
      dead_.insert(std::move(key));
    }
    return alive;
  }

  // Everything the chords within `left` steps of `chord` see, with what is seen, is all of P:
  // the next segment lies on `chord` (a U-turn) or on a chord crossing it, and so on.
  bool could_see_all(const std::uint64_t* seen, std::size_t chord, std::size_t left) const {
    const std::uint64_t* r = reach_.reach(chord, left);
    const atom_bits& all = g_.all_atoms();
    for (std::size_t k = 0; k < all.size(); ++k)
      if ((seen[k] | r[k]) != all[k]) return false;
    return true;
  }

  // Every segment from (i, j) that does not continue the last heading, most new atoms first.
  std::vector<move> moves_from(std::size_t i, std::size_t j, int heading,
                               const std::uint64_t* seen) const {
    std::vector<move> moves;
    for (int h = east; h <= south; ++h) {
      if (h == heading) continue;
      const bool vertical = heading_vertical(h);
      const std::size_t c = g_.chord_through(i, j, vertical);
      const grid_chord& k = g_.chords()[c];
      const std::size_t at = candidate_grid::position(i, j, vertical);
      const bool forwards = h == east || h == north;
      for (std::size_t to = at; forwards ? to < k.hi : to > k.lo;) {
        to = forwards ? to + 1 : to - 1;
        move m{vertical ? i : to, vertical ? to : j, c, h, atom_bits(g_.words()), 0};
        const std::uint64_t* view = g_.seen(c, std::min(at, to), std::max(at, to));
        for (std::size_t w = 0; w < g_.words(); ++w) {
          m.seen[w] = seen[w] | view[w];
          m.gain += count_bits(m.seen[w] & ~seen[w]);
        }
        moves.push_back(std::move(m));
      }
    }
    std::stable_sort(moves.begin(), moves.end(),
                     [](const move& a, const move& b) { return a.gain > b.gain; });
    return moves;
  }

  std::string state_key(std::size_t i, std::size_t j, int heading, std::size_t left,
                        const std::uint64_t* seen) const {
    const std::uint64_t head[3] = {g_.point_index(i, j), static_cast<std::uint64_t>(heading),
                                   left};
    std::string key(sizeof head + sizeof(std::uint64_t) * g_.words(), '\0');
    std::memcpy(&key[0], head, sizeof head);
    std::memcpy(&key[sizeof head], seen, sizeof(std::uint64_t) * g_.words());
    return key;
  }

  const candidate_grid& g_;
  const chord_reach& reach_;
  step_budget& budget_;
  std::unordered_set<std::string> dead_;
  std::vector<std::pair<std::size_t, std::size_t>> path_, best_;
  std::optional<exact_sum> best_length_;
  bool found_ = false;
  std::vector<std::uint64_t> used_;
};

inline route grid_route(const candidate_grid& g,
                        const std::vector<std::pair<std::size_t, std::size_t>>& path) {
  std::vector<point> points;
  points.reserve(path.size());
  for (const auto& [i, j] : path) points.push_back({g.xs()[i], g.ys()[j]});
  return normalised_route(std::move(points));
}

}  // namespace detail

namespace optimal {

// A covering route to start the search from, or nothing; asked for after the grid is built,
// so that a polygon too large for the search stops before it is spent.
using incumbent_route = std::function<std::optional<route>()>;

// The optimal route of the valid polygon `p` (check_polygon; holes allowed; a ring converts)
// under `model`, starting at `start` (a point of P, checked here) when given. Throws
// step_limit_error at `max_steps`.
inline route simple_polygon_search(const polygon& p, visibility model, std::optional<point> start,
                                   std::size_t max_steps, const incumbent_route& incumbent) {
  if (start) check_in_polygon(p, *start);
  detail::step_budget budget{max_steps, max_steps, &detail::simple_polygon_search_limit};
  const detail::candidate_grid g(p, start, model, budget);
  std::optional<route> best = incumbent ? incumbent() : std::nullopt;
  const std::size_t most = best ? best->points.size() > 1 ? best->points.size() - 1 : 0
                                : g.chords().size() + 1;
  const detail::chord_reach reach(g, most, budget);
  std::optional<std::pair<std::size_t, std::size_t>> at;
  if (start)
    at = std::make_pair(
        static_cast<std::size_t>(std::lower_bound(g.xs().begin(), g.xs().end(), start->x) -
                                 g.xs().begin()),
        static_cast<std::size_t>(std::lower_bound(g.ys().begin(), g.ys().end(), start->y) -
                                 g.ys().begin()));
  // Zero segments: one point ("rect" only; under "axis" a point sees no area).
  if (model == visibility::rect)
    for (std::size_t i = 0; i < g.xs().size(); ++i)
      for (std::size_t j = 0; j < g.ys().size(); ++j)
        if ((!at || *at == std::make_pair(i, j)) && g.point_in_p(i, j) &&
            detail::sees_all(g.seen_by_point(i, j), g.all_atoms()))
          return route{{{g.xs()[i], g.ys()[j]}}};
  const std::size_t bound = bounds::chord_packing_bound(p, start);
  detail::grid_route_search search(g, reach, budget);
  for (std::size_t segments = std::max<std::size_t>(bound + 1, 1);; ++segments) {
    const bool at_incumbent = best && segments == most;
    std::optional<exact_sum> shorter_than;
    if (at_incumbent) shorter_than = best->exact_length();
    auto path = search.shortest(segments, at, shorter_than);
    if (path) return detail::grid_route(g, *path);
    if (at_incumbent || (best && segments > most)) return std::move(*best);
  }
}

}  // namespace optimal
}  // namespace orthowatch
