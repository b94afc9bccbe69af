// What a behavior function can wait for (thesis §3.2.3: "behavior functions are designed to
// loop as necessary, with each loop cycle running quickly"): the next tick, a span of simulated
// time, or a predicate over the belief context or the body. Each records where its process is
// suspended; the scheduler resumes it there. None allocates.
#pragma once
#include <coroutine>
#include <utility>

#include "engine/base/time.hpp"
#include "engine/core/behavior.hpp"
#include "engine/core/process.hpp"

namespace osm {

namespace detail {
// The first tick at or after `delay` of simulated time from now (at least the next tick).
Tick wake_tick_after(const Process& process, SimTime delay);

inline void suspend_in(Behavior::Handle h) { h.promise().run->resume_at = h; }
}  // namespace detail

// co_await next_tick(): yield until the scheduler's next cycle.
struct NextTick {
  bool await_ready() const noexcept { return false; }
  void await_suspend(Behavior::Handle h) const noexcept { detail::suspend_in(h); }
  void await_resume() const noexcept {}
};
inline NextTick next_tick() { return {}; }

// co_await delay(milliseconds(250)): yield until that much simulated time has passed.
struct Delay {
  SimTime span;
  bool await_ready() const noexcept { return false; }
  void await_suspend(Behavior::Handle h) const {
    RunState& r = *h.promise().run;
    r.wake_at = detail::wake_tick_after(*r.process, span);
    r.resume_at = h;
  }
  void await_resume() const noexcept {}
};
inline Delay delay(SimTime span) { return {span}; }

// co_await until([&] { return hand.closed(); }): yield until the predicate holds. It is tested
// at once, then once per tick at the process's turn in the resume order.
template <class Predicate>
struct Until {
  Predicate predicate;
  bool await_ready() { return predicate(); }
  void await_suspend(Behavior::Handle h) {
    RunState& r = *h.promise().run;
    r.wait = WaitPredicate{[](void* self) { return static_cast<Until*>(self)->predicate(); }, this};
    r.resume_at = h;
  }
  void await_resume() const noexcept {}
};
template <class Predicate>
Until<Predicate> until(Predicate predicate) {
  return {std::move(predicate)};
}

}  // namespace osm
