// Coroutine contract of engine/core/behavior.hpp: child outcomes and values, exceptions,
// cancellation with RAII order, deferred self-cancellation, constant stack for synchronous child
// calls.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "fixtures.hpp"

namespace osm {
namespace {

using test::define;
using test::EventWatch;
using test::run;

Behavior Leaf(double v) { co_return Outcome::success(v); }
Behavior Refuse(std::string why) { co_return Outcome::failure(std::move(why)); }

Behavior Middle(double v) {
  Outcome a = co_await Leaf(v);
  co_await next_tick();
  Outcome b = co_await Leaf(std::get<double>(a.value()) * 2);
  co_return Outcome::success(std::get<double>(b.value()) + 1);
}

Behavior NestedRoot(ProcessRef, std::vector<std::string>* log) {
  Outcome m = co_await Middle(5);
  log->push_back("middle=" + std::to_string(std::get<double>(m.value())));
  Outcome r = co_await Refuse("too heavy");
  log->push_back(std::string("refused ok=") + (r.ok() ? "1" : "0") + " " + r.reason());
  co_return Outcome::success(std::string("done"));
}

TEST(Behavior, NestedChildrenReturnTheirOutcomeValues) {
  Engine e;
  std::vector<std::string> log;
  define(e, "Nested", [&](ProcessRef self) { return NestedRoot(self, &log); });
  ProcessId pid = e.instantiate("Nested");
  e.tick();  // runs to the next_tick inside Middle
  EXPECT_TRUE(log.empty());
  EXPECT_TRUE(e.process(pid)->runs());
  e.tick();
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0], "middle=11.000000");
  EXPECT_EQ(log[1], "refused ok=0 too heavy");
  EXPECT_EQ(e.process(pid), nullptr) << "an unowned finished process is reclaimed";
  EXPECT_NE(e.trace().events(), 0u);
}

Behavior Thrower() {
  co_await next_tick();
  throw std::runtime_error("sensor unplugged");
}

Behavior Catcher(ProcessRef, std::vector<std::string>* log) {
  try {
    co_await Thrower();
  } catch (const std::runtime_error& err) {
    log->push_back(std::string("caught ") + err.what());
  }
  co_return Outcome::success();
}

TEST(Behavior, ExceptionInChildIsRethrownInParent) {
  Engine e;
  std::vector<std::string> log;
  define(e, "Catcher", [&](ProcessRef self) { return Catcher(self, &log); });
  e.instantiate("Catcher");
  run(e, 3);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0], "caught sensor unplugged");
}

struct Guard {
  std::vector<std::string>* log;
  std::string name;
  ~Guard() { log->push_back("~" + name); }
};

Behavior GuardedGrandchild(std::vector<std::string>* log) {
  Guard g{log, "grandchild"};
  for (;;) co_await next_tick();
}

Behavior GuardedChild(std::vector<std::string>* log) {
  Guard g{log, "child"};
  co_return co_await GuardedGrandchild(log);
}

Behavior GuardedRoot(ProcessRef, std::vector<std::string>* log) {
  Guard g{log, "root"};
  co_return co_await GuardedChild(log);
}

TEST(Behavior, CancellationMidSuspensionRunsDestructorsInnermostFirst) {
  Engine e;
  EventWatch events(e);
  std::vector<std::string> log;
  define(e, "Guarded", [&](ProcessRef self) { return GuardedRoot(self, &log); });
  ProcessId pid = e.instantiate("Guarded");
  run(e, 3);
  EXPECT_TRUE(log.empty());
  e.cancel(pid, "told to stop");
  EXPECT_EQ(log, (std::vector<std::string>{"~grandchild", "~child", "~root"}));
  EXPECT_EQ(events.failed[pid], "told to stop");
  e.tick();
  EXPECT_EQ(e.process(pid), nullptr);
}

Behavior SelfCanceller(ProcessRef self, std::vector<std::string>* log) {
  Guard g{log, "frame"};
  co_await next_tick();
  self.cancel("changed my mind");
  log->push_back("still running after cancel");
  co_await next_tick();
  log->push_back("never reached");
  co_return Outcome::success();
}

TEST(Behavior, SelfCancellationIsDeferredToTheNextSuspension) {
  Engine e;
  EventWatch events(e);
  std::vector<std::string> log;
  define(e, "SelfCancel", [&](ProcessRef self) { return SelfCanceller(self, &log); });
  const ProcessId pid = e.instantiate("SelfCancel");
  run(e, 4);
  EXPECT_EQ(log, (std::vector<std::string>{"still running after cancel", "~frame"}));
  EXPECT_EQ(events.failed[pid], "changed my mind");
}

Behavior Immediate(int* counter) {
  ++*counter;
  co_return Outcome::success();
}

Behavior MillionCalls(ProcessRef, int* counter) {
  for (int i = 0; i < 1'000'000; ++i) {
    Outcome o = co_await Immediate(counter);
    if (!o.ok()) co_return o;
  }
  co_return Outcome::success();
}

// Without symmetric transfer compiled as sibling calls, each synchronous child return nests a
// resume on the stack and this overflows it (in the debug and the ASan builds alike).
TEST(Behavior, MillionSynchronousChildCallsRunInConstantStack) {
  Engine e;
  int counter = 0;
  define(e, "Million", [&](ProcessRef self) { return MillionCalls(self, &counter); });
  e.instantiate("Million");
  e.tick();
  EXPECT_EQ(counter, 1'000'000);
}

}  // namespace
}  // namespace osm
