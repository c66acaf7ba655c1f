// SPDX-License-Identifier: MIT
// orthowatch — the table of the states an exact search has reached (Theorems 7, 8 and 9).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace orthowatch {
namespace detail {

// The states a search has reached, in an open-addressing table keyed by the state's index: most
// states of a search are never reached, so the cost is in the states reached. Node has a
// `key` (the index + 1; 0 marks an empty slot) and is default-constructible.
template <class Node>
class state_table {
 public:
  state_table() : slots_(16), shift_(60) {}

  // The node of the state `index`, inserted (default-constructed) if it is new.
  Node& at(std::uint64_t index) {
    if (2 * (occupied_.size() + 1) > slots_.size()) grow();
    const std::size_t i = find(index);
    Node& n = slots_[i];
    if (n.key == 0) {
      n.key = index + 1;
      occupied_.push_back(i);
    }
    return n;
  }
  // The nodes, in the order they were inserted.
  template <class F>
  void for_each(F&& f) const {
    for (const std::size_t i : occupied_) f(slots_[i]);
  }
  // Empties the table, keeping its memory.
  void clear() {
    for (const std::size_t i : occupied_) slots_[i] = Node{};
    occupied_.clear();
  }

 private:
  std::size_t find(std::uint64_t index) const {  // Fibonacci hashing, then linear probing
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = static_cast<std::size_t>((index * 0x9E3779B97F4A7C15ull) >> shift_);
    while (slots_[i].key != 0 && slots_[i].key != index + 1) i = (i + 1) & mask;
    return i;
  }
  void grow() {
    std::vector<Node> old(slots_.size() * 2);
    old.swap(slots_);
    --shift_;
    for (std::size_t& i : occupied_) {
      Node& n = old[i];
      i = find(n.key - 1);
      slots_[i] = std::move(n);
    }
  }

  std::vector<Node> slots_;
  unsigned shift_;                     // 64 - log2(slots_.size())
  std::vector<std::size_t> occupied_;  // the slots in use, in insertion order
};

}  // namespace detail
}  // namespace orthowatch
