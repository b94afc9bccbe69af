// Resource arbitration (engine/core/resources.hpp, thesis §3.2.3, §3.4.2): highest priority wins,
// the holder's bonus stops dithering, all-or-nothing for several resources, loss policies.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fixtures.hpp"

namespace osm {
namespace {

using test::define;
using test::EventWatch;
using test::run;

Behavior Counter(ProcessRef, int* count) {
  for (;;) {
    ++*count;
    co_await next_tick();
  }
}

struct Arena : ::testing::Test {
  Engine e{EngineConfig{milliseconds(10), 0.05}};
  int a = 0, b = 0, c = 0;
  void SetUp() override {
    define(e, "ArmA", [this](ProcessRef s) { return Counter(s, &a); }, {"arm"});
    define(e, "ArmB", [this](ProcessRef s) { return Counter(s, &b); }, {"arm"});
    define(e, "ArmHand", [this](ProcessRef s) { return Counter(s, &c); }, {"arm", "hand"});
    define(
        e, "ArmFails", [this](ProcessRef s) { return Counter(s, &c); }, {"arm"},
        ProcessKind::Action, {}, OnResourceLoss::Fail);
  }
};

TEST_F(Arena, HighestPriorityWinsAndOnlyTheWinnerRuns) {
  ProcessId pa = e.instantiate("ArmA", {}, 0.3);
  ProcessId pb = e.instantiate("ArmB", {}, 0.6);
  run(e, 5);
  EXPECT_EQ(e.holder("arm"), pb);
  EXPECT_EQ(a, 0);
  EXPECT_EQ(b, 5);
  EXPECT_EQ(e.process(pa)->state(), ProcessState::Instantiated);
}

TEST_F(Arena, EqualPrioritiesDoNotDither) {
  ProcessId pa = e.instantiate("ArmA", {}, 0.5);
  ProcessId pb = e.instantiate("ArmB", {}, 0.5);
  for (int i = 0; i < 20; ++i) {
    e.tick();
    ASSERT_EQ(e.holder("arm"), pa) << "tick " << i;  // tie at the start: lower id
  }
  // A rival that draws level, or ahead by less than the bonus, does not take the arm.
  e.set_priority(pb, 0.54);
  run(e, 10);
  EXPECT_EQ(e.holder("arm"), pa);
  // Ahead by more than the bonus, it does — and then keeps it against the same margin.
  e.set_priority(pb, 0.56);
  e.tick();
  EXPECT_EQ(e.holder("arm"), pb);
  e.set_priority(pa, 0.6);
  run(e, 5);
  EXPECT_EQ(e.holder("arm"), pb);
  EXPECT_EQ(a, 30);
  EXPECT_EQ(b, 6);
}

TEST_F(Arena, SuspendedLoserResumesWhereItStopped) {
  ProcessId pa = e.instantiate("ArmA", {}, 0.5);
  run(e, 3);
  EXPECT_EQ(e.process(pa)->resumed_at, -1) << "activated, never resumed";
  ProcessId pb = e.instantiate("ArmB", {}, 0.9);
  e.tick();
  EXPECT_EQ(e.process(pa)->state(), ProcessState::Suspended);
  run(e, 4);
  EXPECT_EQ(a, 3);
  e.cancel(pb);
  run(e, 2);
  EXPECT_EQ(e.process(pa)->state(), ProcessState::Active);
  EXPECT_EQ(a, 5) << "it went on counting from 3, not from a fresh start";
  // It can tell it was suspended (a shared module may hold another's state since).
  EXPECT_GT(e.process(pa)->resumed_at, e.process(pa)->activated_at);
  EXPECT_LT(e.process(pa)->resumed_at, e.now());
}

TEST_F(Arena, LoserWithFailPolicyEndsWithAReason) {
  EventWatch events(e);
  ProcessId pf = e.instantiate("ArmFails", {}, 0.5);
  run(e, 2);
  e.instantiate("ArmB", {}, 0.9);
  e.tick();
  EXPECT_EQ(e.process(pf), nullptr);
  EXPECT_EQ(events.failed[pf], "lost resource arm");
}

TEST_F(Arena, AProcessRunsOnlyWhileItHoldsAllItsResources) {
  ProcessId both = e.instantiate("ArmHand", {}, 0.7);
  ProcessId arm = e.instantiate("ArmA", {}, 0.8);
  run(e, 3);
  EXPECT_EQ(e.holder("arm"), arm);
  EXPECT_EQ(e.holder("hand"), kNoProcess) << "the loser takes none of its resources";
  EXPECT_EQ(c, 0);
  EXPECT_EQ(e.process(both)->state(), ProcessState::Instantiated);
  e.set_priority(arm, 0.2);
  run(e, 2);
  EXPECT_EQ(e.holder("arm"), both);
  EXPECT_EQ(e.holder("hand"), both);
  EXPECT_EQ(c, 2);
}

TEST_F(Arena, ProcessWithoutSupportWinsNothing) {
  ProcessId pa = e.instantiate("ArmA", {}, 0.0);
  run(e, 3);
  EXPECT_EQ(e.holder("arm"), kNoProcess);
  EXPECT_EQ(a, 0);
  e.set_priority(pa, 0.1);
  e.tick();
  EXPECT_EQ(e.holder("arm"), pa);
}

TEST_F(Arena, FinishedHolderFreesItsResourceForTheNextTick) {
  ProcessId pa = e.instantiate("ArmA", {}, 0.9);
  ProcessId pb = e.instantiate("ArmB", {}, 0.1);
  run(e, 2);
  e.cancel(pa);
  EXPECT_EQ(e.holder("arm"), kNoProcess);
  e.tick();
  EXPECT_EQ(e.holder("arm"), pb);
}

}  // namespace
}  // namespace osm
