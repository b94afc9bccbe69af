// thesis §3.2.1: a behavior function, written as a C++20 coroutine the way the thesis wrote
// them as Python generators. `Behavior` is a lazy task that returns an Outcome:
//
//   Behavior Tap(ProcessRef self) {
//     Outcome reached = co_await MoveTo(self, self.binding(0));  // child behavior: its outcome
//     if (!reached.ok()) co_return reached;
//     co_await next_tick();
//     co_return Outcome::success();
//   }
//
// Contract:
//  - Lazy: nothing runs until the scheduler first resumes the process (or a parent awaits it).
//  - Awaiting a child transfers control to it symmetrically and resumes the parent when the
//    child returns, in constant stack space (built with -foptimize-sibling-calls).
//  - Frames come from frame_pool. Destroying a root frame (cancellation) destroys the chain of
//    children it is suspended in, innermost first, running every RAII destructor.
//  - An exception escaping a child is rethrown in its parent at the co_await; one escaping the
//    root is caught and fails that process only.
// Parameters are copied into the frame: pass handles and values, never references to
// temporaries. g++ 12 destroys an aggregate temporary with a non-trivial destructor inside a
// co_await expression twice: name such arguments in a variable first.
#pragma once
#include <coroutine>
#include <exception>
#include <utility>

#include "engine/core/frame_pool.hpp"
#include "engine/core/outcome.hpp"
#include "engine/core/process.hpp"

namespace osm {

class [[nodiscard]] Behavior {
 public:
  struct promise_type;
  using Handle = std::coroutine_handle<promise_type>;

  // Kept to three pointers so that a simple behavior's whole frame fits one cache line: the
  // completion is written straight into the awaiting Behavior (or, for a root, the Process).
  struct promise_type {
    RunState* run = nullptr;               // the process this coroutine runs in
    std::coroutine_handle<> continuation;  // the awaiting parent; null for a process's root
    Completion* completion = nullptr;      // where co_return or an escaping exception goes

    static void* operator new(std::size_t bytes) { return frame_pool::allocate(bytes); }
    static void operator delete(void* frame, std::size_t bytes) noexcept {
      frame_pool::release(frame, bytes);
    }

    Behavior get_return_object() noexcept { return Behavior(Handle::from_promise(*this)); }
    std::suspend_always initial_suspend() noexcept { return {}; }

    struct FinalAwaiter {
      bool await_ready() const noexcept { return false; }
      std::coroutine_handle<> await_suspend(Handle self) noexcept {
        promise_type& p = self.promise();
        if (p.continuation) return p.continuation;
        p.run->root_done = true;
        return std::noop_coroutine();
      }
      void await_resume() const noexcept {}
    };
    FinalAwaiter final_suspend() noexcept { return {}; }

    void return_value(Outcome outcome) noexcept { completion->outcome = std::move(outcome); }
    void unhandled_exception() noexcept { completion->error = std::current_exception(); }
  };

  Behavior(Behavior&& other) noexcept : handle_(std::exchange(other.handle_, {})) {}
  // (Moving is only for before the behavior starts: a started one writes to `completion_`.)
  Behavior& operator=(Behavior&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, {});
    }
    return *this;
  }
  Behavior(const Behavior&) = delete;
  Behavior& operator=(const Behavior&) = delete;
  ~Behavior() { reset(); }

  // Awaiting a child behavior: run it in the parent's process and get its outcome.
  bool await_ready() const noexcept { return false; }
  Handle await_suspend(Handle parent) noexcept {
    promise_type& child = handle_.promise();
    child.continuation = parent;
    child.run = parent.promise().run;
    child.completion = &completion_;
    return handle_;
  }
  Outcome await_resume() {
    if (completion_.error) std::rethrow_exception(completion_.error);
    return std::move(completion_.outcome);
  }

  // For the scheduler: give up ownership of the root frame to the process that runs it; the
  // root's completion goes to `completion`.
  Handle release(Process& process, Completion& completion) noexcept {
    handle_.promise().run = process.run;
    handle_.promise().completion = &completion;
    return std::exchange(handle_, {});
  }

 private:
  explicit Behavior(Handle h) noexcept : handle_(h) {}
  void reset() noexcept {
    if (handle_) handle_.destroy();
    handle_ = {};
  }

  Handle handle_;
  Completion completion_;
};

}  // namespace osm
