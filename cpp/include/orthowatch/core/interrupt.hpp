// SPDX-License-Identifier: MIT
// orthowatch — stopping long calls: the caller's interrupt hook (Python's Ctrl-C, through the
// bindings) and a time limit on the exact programmes.
//
// A call installs an interrupt_scope for its thread; long loops call poll_interrupt(work) with
// about the work done since the last poll, and the step budgets of the exact programmes call
// poll_deadline(). Every few thousand units of work (and at most every millisecond or so of
// clock reads) the hook is asked; when it says stop, `interrupted` is thrown, and the call
// unwinds. The deadline is only the exact programmes' business: past it a programme throws
// step_limit_error (the step limit's error), and auto returns its best covering route as it does
// at the step limit. Without a scope both polls cost one thread-local load.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include "errors.hpp"

namespace orthowatch {

// The caller's hook said stop (the bindings turn it into KeyboardInterrupt). Not an
// orthowatch::error: nothing is wrong with the input, and no handler of errors should catch it.
class interrupted : public std::exception {
 public:
  const char* what() const noexcept override { return "orthowatch: interrupted"; }
};

namespace detail {

using clock = std::chrono::steady_clock;

struct interrupt_context {
  std::function<bool()> stop;  // true: stop now (may be empty)
  std::optional<clock::time_point> deadline;
  double time_limit_seconds = 0;
  std::size_t work = 0;  // since the hook was last asked
};

inline interrupt_context*& current_interrupt() {
  static thread_local interrupt_context* current = nullptr;
  return current;
}

// About this much work between two looks at the hook: a few hundred microseconds.
inline constexpr std::size_t interrupt_poll_work = 1 << 14;

inline void ask_hook(interrupt_context& c) {
  c.work = 0;
  if (c.stop && c.stop()) throw interrupted();
}

// In long loops: `work` is about the elementary steps done since the last call.
inline void poll_interrupt(std::size_t work = 1) {
  interrupt_context* c = current_interrupt();
  if (c == nullptr) return;
  c->work += work;
  if (c->work >= interrupt_poll_work) ask_hook(*c);
}

// In the exact programmes' step budgets: the hook, and the time limit.
inline void poll_deadline(std::size_t work = 1) {
  interrupt_context* c = current_interrupt();
  if (c == nullptr) return;
  c->work += work;
  if (c->work < interrupt_poll_work) return;
  ask_hook(*c);
  if (c->deadline && clock::now() > *c->deadline) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", c->time_limit_seconds);
    throw step_limit_error(std::string("algorithm 'optimal' stopped at its time limit of ") +
                           seconds + " s (time_limit) before it finished: raise it, or use "
                           "algorithm 'heuristic' or 'paper'");
  }
}

}  // namespace detail

// Installs the hook and the time limit for the calls made on this thread while it lives.
class interrupt_scope {
 public:
  interrupt_scope(std::function<bool()> stop, std::optional<double> time_limit_seconds)
      : previous_(detail::current_interrupt()) {
    context_.stop = std::move(stop);
    if (time_limit_seconds && *time_limit_seconds < 1e9) {  // beyond: no limit (no overflow)
      context_.time_limit_seconds = *time_limit_seconds;
      context_.deadline = detail::clock::now() +
                          std::chrono::duration_cast<detail::clock::duration>(
                              std::chrono::duration<double>(*time_limit_seconds));
    }
    detail::current_interrupt() = &context_;
  }
  ~interrupt_scope() { detail::current_interrupt() = previous_; }
  interrupt_scope(const interrupt_scope&) = delete;
  interrupt_scope& operator=(const interrupt_scope&) = delete;

 private:
  detail::interrupt_context context_;
  detail::interrupt_context* previous_;
};

}  // namespace orthowatch
