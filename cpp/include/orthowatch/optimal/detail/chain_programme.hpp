// SPDX-License-Identifier: MIT
// orthowatch — the chain programme of Theorem 2 (docs/theory/): the fewest bends, then the
// least vertical travel, of a staircase through a run of slabs, in O(1) per column.
// window_staircase (Theorems 2 and 3) reads it at the last column; the "axis" wall solver
// (axis_start_on_end_wall.hpp, Theorem 4) reads it at every column.
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <utility>
#include <vector>

#include "../../core/exact_sum.hpp"
#include "../../core/route.hpp"
#include "../../decompose/slabs.hpp"

namespace orthowatch {
namespace detail {

// The chain programme (docs/theory/chain-programme-linear.md, Theorem 2). Columns of the chain: 0 =
// {I_first},
// 1..k = slabs first..first+k-1, k + 1 = {I_last}; a height change into a column costs 2 bends
// (1 into column 1 and into {I_last}: the route starts or ends with the vertical) and its
// vertical distance.
//
// Every chain route ends with its last height change, so the best way to a height z of column t
// is the best *entry* holding z: the flat entry (no change yet: the heights of
// I_first ∩ ... ∩ I_t, length 0), or the entry of the change into some column c <= t, which holds
// heights of I_c ∩ ... ∩ I_t and comes from the lowest bend count d of column c - 1, whose heights
// form an interval J = [p, q]. Theorem 2: such an entry matters only above q or below p, where
// its length is one line (the length to the best source at q, or at p, plus the distance); the
// lowest bend count of a column is alive on one side only; and among the live entries of one
// bend count and one side, the newest holds the others' heights at the same length. So a column
// is at most six entries and the flat one, and costs O(1).

// How an entry's route was made: at `column` it changed height from `from`, a height of the
// route of step record `source` (the flat entry's record has no source).
struct chain_step {
  std::size_t column;
  std::size_t source;
  double from;
};

inline constexpr std::size_t no_record = static_cast<std::size_t>(-1);

// An entry: the heights [bottom, top] of the current column reached by changing height at
// `column` from height `from` of the route of step record `source`; its length at z is that
// route's length at `from` plus |z - from|. `up`: it lies above its source's J, else below.
struct chain_entry {
  bool alive = false;
  bool up = true;
  int bends = 0;
  double from = 0.0, bottom = 0.0, top = -1.0;
  std::size_t column = 0, source = no_record;
  std::size_t record = no_record;  // its own step record, once it is a source

  // Restricts the entry to a column's interval; an empty interval kills it for good.
  void clamp(double lo, double hi) {
    if (lo > bottom) bottom = lo;
    if (hi < top) top = hi;
    alive = alive && bottom <= top;
  }
  // Its height of least length: the end nearest its source.
  double nearest() const { return up ? bottom : top; }
};

// Where the changes into the next column come from: the lowest bend count, its heights J, and
// the route (a step record) whose height `up_from` is the best start of a move up, `down_from`
// of a move down.
struct chain_source {
  int bends;
  double p, q;  // J = [p, q]
  std::size_t record;
  double up_from, down_from;
};

// The chain's virtual first column: the heights [lo, hi] at x. I_first at x = A without a start
// point; the start's height at its x with one (Theorem 3).
struct chain_start {
  double x, lo, hi;
};

// The state of the chain programme as it moves left to right: the flat entry, the six slots and
// the step records. window_staircase reads it at the last column; the "axis" wall solver
// (axis_start_on_end_wall.hpp) reads it at every column.
class chain_state {
 protected:
  // Column 0, the virtual first column, holds [lo, hi].
  void begin(double lo, double hi) {
    steps_.push_back(chain_step{0, no_record, 0.0});  // record 0: the flat entry
    flat_lo_ = lo;
    flat_hi_ = hi;
  }

  // Moves to column t with interval [l, u]; a change of height into it costs `step` bends.
  // Returns the source of the changes into t (the lowest bend count of column t - 1) and their
  // bend count. With `add_changes` false (the last column of window_staircase) only the
  // entries are restricted.
  std::pair<chain_source, int> advance(std::size_t t, double l, double u, int step,
                                       bool add_changes = true) {
    const chain_source src = lowest_source();
    const int bends = src.bends + step;
    clamp_all(l, u);
    if (add_changes) {
      push(src, bends, t, true, l, u);
      push(src, bends, t, false, l, u);
    }
    return {src, bends};
  }

  bool flat_alive() const { return flat_lo_ <= flat_hi_; }

  // Entries live in six slots, (bends mod 3, side): the bend counts alive are always within
  // d..d+2 for the lowest d, so a slot is reused only after its previous bend count died.
  chain_entry& slot(int bends, bool up) {
    return entries_[static_cast<std::size_t>(bends % 3) * 2 + (up ? 1 : 0)];
  }

  chain_entry& lowest_entry() {
    chain_entry* best = nullptr;
    for (chain_entry& e : entries_)
      if (e.alive && (!best || e.bends < best->bends)) best = &e;
    // Feasible chains (neighbouring intervals overlap) always have a live entry.
    assert(best);
    // Theorem 2 (ii): the lowest bend count is alive on one side only.
    assert(!slot(best->bends, !best->up).alive || slot(best->bends, !best->up).bends != best->bends);
    return *best;
  }

  std::size_t record_of(chain_entry& e) {
    if (e.record == no_record) {
      e.record = steps_.size();
      steps_.push_back(chain_step{e.column, e.source, e.from});
    }
    return e.record;
  }

  // The lowest bend count of the column just finished, its heights J and its best source: the
  // entry holding J (its length is one line falling towards its own source, so its least
  // length minus z is at its top, its least length plus z at its bottom).
  chain_source lowest_source() {
    if (flat_alive()) return chain_source{0, flat_lo_, flat_hi_, 0, flat_hi_, flat_lo_};
    chain_entry& e = lowest_entry();
    return chain_source{e.bends, e.bottom, e.top, record_of(e), e.top, e.bottom};
  }

  void clamp_all(double l, double u) {
    if (l > flat_lo_) flat_lo_ = l;
    if (u < flat_hi_) flat_hi_ = u;
    for (chain_entry& e : entries_) e.clamp(l, u);
  }

  // The entry of the change into column t on one side of J: up holds [max(q, l), u], down
  // [l, min(p, u)]. It replaces a live entry of its slot (Theorem 2 (iii): that one has the
  // same bend count, the same end facing J and the same length line, and fewer heights).
  void push(const chain_source& src, int bends, std::size_t t, bool up, double l, double u) {
    chain_entry e;
    e.alive = true;
    e.up = up;
    e.bends = bends;
    e.from = up ? src.up_from : src.down_from;
    e.bottom = up ? (src.q > l ? src.q : l) : l;
    e.top = up ? u : (src.p < u ? src.p : u);
    e.column = t;
    e.source = src.record;
    if (e.bottom > e.top) return;
    chain_entry& old = slot(bends, up);
    assert(!old.alive || (old.bends == bends && (up ? old.bottom == e.bottom : old.top == e.top) &&
                          e.bottom <= old.bottom && old.top <= e.top));
    old = e;
  }

  // The exact length of the route that reaches height h on step record r.
  exact_sum length_to(std::size_t r, double h) const {
    exact_sum out;
    for (; r != 0; r = steps_[r].source) {
      out.add_distance(steps_[r].from, h);
      h = steps_[r].from;
    }
    return out;
  }

  // The height per chain column 0..t - 1 of the route that crosses columns `column`..t - 1 at
  // height h, having changed into `column` from height `from` of step record `record` (the flat
  // route: record 0, column 0, from = h). With column = t, the walk starts at `from` on
  // `record` itself.
  std::vector<double> heights(std::size_t t, std::size_t record, std::size_t column, double from,
                              double h) const {
    std::vector<double> z(t);
    std::size_t upto = t;  // heights of columns [column, upto) are still to be set
    for (std::size_t c = column; c < upto; ++c) z[c] = h;
    upto = column;
    h = from;
    for (std::size_t r = record; r != no_record; r = steps_[r].source) {
      const chain_step& st = steps_[r];
      for (std::size_t c = st.column; c < upto; ++c) z[c] = h;
      upto = st.column;
      h = st.from;
    }
    return z;
  }

  double flat_lo_ = 0.0, flat_hi_ = 0.0;
  std::array<chain_entry, 6> entries_;
  std::vector<chain_step> steps_;  // step records of the entries used as sources
};

class window_staircase : chain_state {
 public:
  // The chain from `start` through slabs first..first+count-1 into {I_last} at x[first + count].
  window_staircase(const slabs& s, std::size_t first, std::size_t count, chain_start start)
      : s_(s), first_(first), count_(count), start_(start) {}

  route solve() {
    const std::size_t last = count_ + 1;  // the virtual column {I_last}
    begin(lo(0), hi(0));
    for (std::size_t t = 1; t <= last; ++t) {
      const auto [src, bends] = advance(t, lo(t), hi(t), (t == 1 || t == last) ? 1 : 2, t < last);
      if (t == last) return finish(src, bends);
    }
    return route{};  // not reached: the loop returns at the last column
  }

 private:
  double lo(std::size_t c) const {
    if (c == 0) return start_.lo;
    if (c == count_ + 1) return s_.lo.back();
    return s_.lo[first_ + c - 1];
  }
  double hi(std::size_t c) const {
    if (c == 0) return start_.hi;
    if (c == count_ + 1) return s_.hi.back();
    return s_.hi[first_ + c - 1];
  }

  // The best route into {I_last}: a live entry at its height nearest its source, the flat
  // entry, or a change into I_last from the last source. Lengths are compared only here,
  // exactly, by walking each candidate's step records.
  route finish(const chain_source& src, int change_bends) {
    struct choice {
      int bends;
      std::size_t record;    // of the route that reaches I_last
      double height;         // in I_last
      bool change;           // the route changes height into I_last, from `from`
      double from;
      exact_sum length;
    };
    std::vector<choice> choices;
    if (flat_alive()) choices.push_back({0, 0, flat_lo_, false, 0.0, exact_sum{}});
    for (chain_entry& e : entries_)
      if (e.alive) choices.push_back({e.bends, record_of(e), e.nearest(), false, 0.0, exact_sum{}});
    const double l = lo(count_ + 1), u = hi(count_ + 1);
    const double up_h = src.q > l ? src.q : l, down_h = src.p < u ? src.p : u;
    if (up_h <= u) choices.push_back({change_bends, src.record, up_h, true, src.up_from, exact_sum{}});
    if (l <= down_h)
      choices.push_back({change_bends, src.record, down_h, true, src.down_from, exact_sum{}});
    for (choice& c : choices) {
      c.length = length_to(c.record, c.change ? c.from : c.height);
      if (c.change) c.length.add_distance(c.from, c.height);
    }
    const choice* best = &choices.front();
    for (const choice& c : choices)
      if (c.bends < best->bends ||
          (c.bends == best->bends && compare(c.length, best->length) < 0))
        best = &c;
    return trace(*best);
  }

  template <class Choice>
  route trace(const Choice& end) const {
    const std::size_t columns = count_ + 2;
    // A change into I_last sets the last column and goes on from `from`; otherwise the end's
    // own record holds the last columns.
    const std::vector<double> z =
        end.change ? heights(columns, end.record, columns - 1, end.from, end.height)
                   : heights(columns, end.record, columns, end.height, end.height);
    std::vector<point> pts{{start_.x, z[0]}};
    for (std::size_t c = 1; c + 1 < columns; ++c) {
      const double left = c == 1 ? start_.x : s_.x[first_ + c - 1], right = s_.x[first_ + c];
      if (z[c] != z[c - 1]) pts.push_back({left, z[c]});
      pts.push_back({right, z[c]});
    }
    if (z[columns - 1] != z[columns - 2]) pts.push_back({s_.x[first_ + count_], z[columns - 1]});
    return normalised_route(std::move(pts));
  }

  const slabs& s_;
  std::size_t first_, count_;
  chain_start start_;
};

}  // namespace detail
}  // namespace orthowatch
