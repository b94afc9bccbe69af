// "Time-critical paths allocate nothing per tick in steady state": counts every operator new
// while an engine with looping, delaying, waiting and resource-contending processes ticks.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "tests/counting_new.hpp"

namespace osm {
namespace {

using test::define;
using test::run;

Behavior Child() { co_return Outcome::success(1.0); }

Behavior Looping(ProcessRef self, int* flips) {
  for (int i = 0;; ++i) {
    Outcome o = co_await Child();  // a pooled frame per call
    if (!o.ok()) co_return o;
    if (i % 4 == 0) co_await delay(milliseconds(30));
    co_await until([&] { return (self.now() + *flips) % 2 == 0; });
    co_await next_tick();
  }
}

TEST(NoAlloc, SteadyStateTicksAllocateNothing) {
  if (!frame_pool::kPooling)
    GTEST_SKIP() << "under ASan every coroutine frame is a fresh allocation";
  Engine e;
  int flips = 0;
  define(e, "Loop", [&](ProcessRef s) { return Looping(s, &flips); });
  define(e, "Arm", [&](ProcessRef s) { return Looping(s, &flips); }, {"arm"});
  for (int i = 0; i < 50; ++i) e.instantiate("Loop");
  std::vector<ProcessId> arms;
  for (int i = 0; i < 20; ++i) arms.push_back(e.instantiate("Arm", {}, 0.1 + 0.01 * i));
  run(e, 200);  // warm up: frames pooled, buffers at capacity
  std::size_t before = g_allocations;
  for (int t = 0; t < 500; ++t) {
    e.set_priority(arms[static_cast<std::size_t>(t % 20)], 0.2 + 0.03 * (t % 17));
    flips += t % 3 == 0;
    e.tick();
  }
  EXPECT_EQ(g_allocations - before, 0u);
  // And the counter does count: one more process is an allocation.
  e.instantiate("Loop");
  EXPECT_GT(g_allocations - before, 0u);
}

}  // namespace
}  // namespace osm
