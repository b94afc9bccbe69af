// The tick of engine/core/engine.hpp: resume order, admission at the next tick, the delay and until
// awaitables, fault isolation, ownership, and the body's place in the tick.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fixtures.hpp"

namespace osm {
namespace {

using test::define;
using test::EventWatch;
using test::run;
using test::Ticker;

TEST(Scheduler, ResumesEveryRunnableProcessOnceInProcessIdOrder) {
  Engine e;
  std::vector<std::string> log;
  for (const char* name : {"c", "a", "b"}) {
    define(e, name,
           [&log, n = std::string(name)](ProcessRef self) { return Ticker(self, &log, n); });
  }
  // Instantiation order, not name order, decides the ids.
  e.instantiate("b");
  e.instantiate("c");
  e.instantiate("a");
  run(e, 2);
  EXPECT_EQ(log, (std::vector<std::string>{"b", "c", "a", "b", "c", "a"}));
}

Behavior Spawner(ProcessRef self, std::vector<std::string>* log) {
  log->push_back("spawner@" + std::to_string(self.now()));
  self.spawn("Child");
  for (;;) co_await next_tick();
}

Behavior ChildLogger(ProcessRef self, std::vector<std::string>* log) {
  log->push_back("child@" + std::to_string(self.now()));
  co_return Outcome::success();
}

TEST(Scheduler, ProcessCreatedDuringTickFirstRunsAtTheNext) {
  Engine e;
  std::vector<std::string> log;
  define(e, "Spawner", [&](ProcessRef self) { return Spawner(self, &log); });
  define(e, "Child", [&](ProcessRef self) { return ChildLogger(self, &log); });
  e.instantiate("Spawner");
  run(e, 3);
  EXPECT_EQ(log, (std::vector<std::string>{"spawner@0", "child@1"}));
}

Behavior Sleeper(ProcessRef self, std::vector<Tick>* woke) {
  co_await delay(milliseconds(35));  // 10 ms ticks: 3.5 ticks round up to 4
  woke->push_back(self.now());
  co_await delay(0);  // at least one tick
  woke->push_back(self.now());
  co_return Outcome::success();
}

TEST(Scheduler, DelayWaitsSimulatedTimeRoundedUpToWholeTicks) {
  Engine e;
  std::vector<Tick> woke;
  define(e, "Sleeper", [&](ProcessRef self) { return Sleeper(self, &woke); });
  e.instantiate("Sleeper");
  run(e, 10);
  EXPECT_EQ(woke, (std::vector<Tick>{4, 5}));
}

Behavior Waiter(ProcessRef self, const bool* flag, Tick* woke) {
  co_await until([flag] { return *flag; });
  *woke = self.now();
  co_return Outcome::success();
}

TEST(Scheduler, UntilResumesOnTheFirstTickThePredicateHolds) {
  Engine e;
  bool flag = false;
  Tick woke = -1;
  define(e, "Waiter", [&](ProcessRef self) { return Waiter(self, &flag, &woke); });
  e.instantiate("Waiter");
  run(e, 5);
  EXPECT_EQ(woke, -1);
  flag = true;
  e.tick();
  EXPECT_EQ(woke, 5);
}

Behavior Faulty(ProcessRef) {
  co_await next_tick();
  co_await next_tick();
  throw std::out_of_range("index 7 of 3");
}

TEST(Scheduler, ExceptionFailsOnlyItsOwnProcessAndIsTraced) {
  Engine e;
  EventWatch events(e);
  std::vector<std::string> log;
  define(e, "Faulty", Faulty);
  define(e, "Steady", [&](ProcessRef self) { return Ticker(self, &log, "steady"); });
  const ProcessId faulty = e.instantiate("Faulty");
  ProcessId steady = e.instantiate("Steady");
  EXPECT_NO_THROW(run(e, 6));
  EXPECT_EQ(log.size(), 6u) << "the other process ran every tick";
  EXPECT_TRUE(e.process(steady)->runs());
  EXPECT_EQ(events.failed[faulty], "exception: index 7 of 3");
  EXPECT_FALSE(events.failed.contains(steady));
}

Behavior ThrowingPredicate(ProcessRef) {
  co_await until([]() -> bool { throw std::runtime_error("bad read"); });
  co_return Outcome::success();
}

TEST(Scheduler, ExceptionInAWaitPredicateFailsThatProcess) {
  Engine e;
  EventWatch events(e);
  define(e, "Pred", ThrowingPredicate);
  const ProcessId pid = e.instantiate("Pred");
  EXPECT_NO_THROW(run(e, 2));
  EXPECT_EQ(events.failed[pid], "exception: bad read");
}

Behavior Parent(ProcessRef self, ProcessId* child) {
  *child = self.spawn("Forever");
  co_await delay(milliseconds(30));
  co_return Outcome::success();
}

Behavior Forever(ProcessRef) {
  for (;;) co_await next_tick();
}

TEST(Scheduler, OwnedProcessesEndWithTheirOwner) {
  Engine e;
  ProcessId child = 0;
  define(e, "Parent", [&](ProcessRef self) { return Parent(self, &child); });
  define(e, "Forever", Forever);
  ProcessId parent = e.instantiate("Parent");
  run(e, 2);
  ASSERT_NE(e.process(child), nullptr);
  EXPECT_TRUE(e.process(child)->runs());
  run(e, 3);
  EXPECT_EQ(e.process(parent), nullptr);
  EXPECT_EQ(e.process(child), nullptr);
  EXPECT_EQ(e.live_processes(), 0u);
}

// A process that starts a child and ends in the same tick: the child, created and cancelled
// before it was ever admitted, is reclaimed without being run or left in the scheduler's lists.
Behavior Hasty(ProcessRef self, ProcessId* child) {
  co_await next_tick();
  *child = self.spawn("Counted");
  co_return Outcome::success();
}

Behavior Counted(ProcessRef, int* ran) {
  for (;;) {
    ++*ran;
    co_await next_tick();
  }
}

TEST(Scheduler, ProcessCreatedAndEndedInOneTickIsNeverAdmitted) {
  Engine e;
  ProcessId child = 0;
  int ran = 0;
  define(e, "Hasty", [&](ProcessRef self) { return Hasty(self, &child); });
  define(e, "Counted", [&](ProcessRef self) { return Counted(self, &ran); });
  define(e, "Forever", Forever);
  e.instantiate("Hasty");
  e.instantiate("Forever");
  run(e, 5);
  ASSERT_NE(child, kNoProcess);
  EXPECT_EQ(e.process(child), nullptr);
  EXPECT_EQ(ran, 0);
  EXPECT_EQ(e.live_processes(), 1u) << "only Forever";
}

TEST(Scheduler, UnknownClassOrWrongBindingsIsRejectedClearly) {
  Engine e;
  define(e, "Forever", Forever);
  try {
    e.instantiate("Foreve");
    FAIL() << "expected an error";
  } catch (const LogicError& err) {
    EXPECT_STREQ(err.what(), "unknown behavior class 'Foreve'");
  }
  EXPECT_THROW(e.instantiate("Forever", {1}), LogicError);
}

class RecordingBody : public Body {
 public:
  explicit RecordingBody(std::vector<std::string>* log) : log_(log) {}
  void sense(Tick t) override { log_->push_back("sense@" + std::to_string(t)); }
  void actuate(Tick t) override { log_->push_back("actuate@" + std::to_string(t)); }

 private:
  std::vector<std::string>* log_;
};

TEST(Scheduler, BodyIsSensedBeforeAndActuatedAfterTheProcessesRun) {
  Engine e;
  std::vector<std::string> log;
  RecordingBody body(&log);
  e.attach(&body);
  define(e, "T", [&](ProcessRef self) { return Ticker(self, &log, "run"); });
  e.instantiate("T");
  run(e, 2);
  EXPECT_EQ(log, (std::vector<std::string>{"sense@0", "run", "actuate@0", "sense@1", "run",
                                           "actuate@1"}));
}

// Shared state a behavior library hands the engine (Engine::keep): its last owner lets go first,
// and the frames' RAII cleanup at the engine's end still finds it alive.
struct Shared {
  std::vector<std::string>* log;
};
struct Cleanup {
  const Shared* shared;
  ~Cleanup() { shared->log->push_back("cleanup"); }
};
Behavior UsesShared(ProcessRef, const Shared* shared) {
  Cleanup on_exit{shared};
  for (;;) co_await next_tick();
}

TEST(Scheduler, WhatTheEngineKeepsOutlivesEveryFrame) {
  std::vector<std::string> log;
  auto shared = std::make_shared<Shared>(Shared{&log});
  std::weak_ptr<Shared> watch = shared;
  {
    Engine e;
    define(e, "U", [s = shared.get()](ProcessRef self) { return UsesShared(self, s); });
    e.keep(shared);
    e.instantiate("U");
    run(e, 2);
    shared.reset();  // the library's handle goes before the engine does
    EXPECT_FALSE(watch.expired());
  }
  EXPECT_EQ(log, std::vector<std::string>{"cleanup"});
  EXPECT_TRUE(watch.expired());  // and the engine let go at its end
}

}  // namespace
}  // namespace osm
