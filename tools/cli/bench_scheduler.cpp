// `osm bench scheduler`: what the engine's hot paths cost, beside the floor they compare to
// (docs/architecture.md "Design rules", the floors). Wall-clock timing lives here, never inside the
// tick or in a test.
//
//  ns_per_process_tick_{1k,100k}  N processes each awaiting the next tick in a loop, per process
//  ns_per_virtual_call{_1k,}      the floor: one virtual call per object per tick over N objects
//  ns_per_child_call              co_await a child behavior that returns at once
//  ns_per_arbitration             10 000 processes bidding for 100 resources with priorities
//                                 changing every tick, per request per tick (whole tick timed)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/awaitables.hpp"
#include "engine/core/engine.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/timing.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm bench scheduler [--json]\n"
    "\n"
    "Measures the scheduler: per-process tick cost at 1k and 100k processes against the floor of\n"
    "one virtual call per object, a child behavior call, and resource arbitration.\n"
    "  --json   print one JSON object instead of a table\n";

Behavior Loop(ProcessRef) {
  for (;;) co_await next_tick();
}

// Each resume counts itself, as each virtual call of the floor does, so that the figure is known
// to cover n resumes per tick.
Behavior CountingLoop(ProcessRef, std::uint64_t* resumes) {
  for (;;) {
    ++*resumes;
    co_await next_tick();
  }
}

double process_tick(int n) {
  Engine e;
  std::uint64_t resumes = 0;
  e.define({.name = "Loop", .function = [&](ProcessRef s) { return CountingLoop(s, &resumes); }});
  for (int i = 0; i < n; ++i) e.instantiate("Loop");
  for (int i = 0; i < 5; ++i) e.tick();
  const int ticks = std::max(20, 10'000'000 / n);
  const std::uint64_t before = resumes;
  const double ns = best_of(5, [&] {
    const auto start = Clock::now();
    for (int i = 0; i < ticks; ++i) e.tick();
    return elapsed_ns(start) / (static_cast<double>(ticks) * n);
  });
  if (resumes - before != 5ULL * ticks * n) {
    std::fprintf(stderr, "osm bench scheduler: %llu resumes, expected %llu\n",
                 static_cast<unsigned long long>(resumes - before),
                 static_cast<unsigned long long>(5ULL * ticks * n));
    return -1;
  }
  return ns;
}

struct Stepper {
  virtual ~Stepper() = default;
  virtual void step() = 0;
};
struct Even final : Stepper {
  std::uint64_t count = 0;
  void step() override { ++count; }
};
struct Odd final : Stepper {
  std::uint64_t count = 0;
  void step() override { count += 2; }
};

double virtual_call(int n) {
  std::vector<std::unique_ptr<Stepper>> objects;
  for (int i = 0; i < n; ++i) {
    if (i % 2)
      objects.push_back(std::make_unique<Odd>());
    else
      objects.push_back(std::make_unique<Even>());
  }
  const int ticks = std::max(20, 10'000'000 / n);
  return best_of(5, [&] {
    const auto start = Clock::now();
    for (int t = 0; t < ticks; ++t) {
      for (auto& o : objects) o->step();
    }
    return elapsed_ns(start) / (static_cast<double>(ticks) * n);
  });
}

Behavior Immediate() { co_return Outcome::success(); }

Behavior Calls(ProcessRef, int count) {
  for (;;) {
    for (int i = 0; i < count; ++i) {
      Outcome o = co_await Immediate();
      if (!o.ok()) co_return o;
    }
    co_await next_tick();
  }
}

double child_call() {
  constexpr int kCalls = 1'000'000;
  Engine e;
  e.define({.name = "Calls", .function = [](ProcessRef s) { return Calls(s, kCalls); }});
  e.instantiate("Calls");
  e.tick();  // admission and warm-up
  return best_of(5, [&] {
    const auto start = Clock::now();
    e.tick();
    return elapsed_ns(start) / kCalls;
  });
}

double arbitration() {
  constexpr int kProcesses = 10'000;
  constexpr int kResources = 100;
  Engine e;
  for (int r = 0; r < kResources; ++r) {
    e.define({.name = "Bid" + std::to_string(r),
              .resources = {"res" + std::to_string(r)},
              .function = Loop});
  }
  std::vector<ProcessId> ids;
  for (int i = 0; i < kProcesses; ++i) {
    ids.push_back(e.instantiate("Bid" + std::to_string(i % kResources), {}, 0.5));
  }
  std::uint64_t lcg = 12345;  // seeded: the same priorities every run
  auto reprioritize = [&] {
    for (ProcessId id : ids) {
      lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
      e.set_priority(id, 0.01 + static_cast<double>(lcg >> 11) / 9007199254740992.0 * 0.98);
    }
  };
  for (int i = 0; i < 5; ++i) {
    reprioritize();
    e.tick();
  }
  constexpr int kTicks = 100;
  return best_of(3, [&] {
    double total = 0;
    for (int t = 0; t < kTicks; ++t) {
      reprioritize();
      const auto start = Clock::now();
      e.tick();
      total += elapsed_ns(start);
    }
    return total / (static_cast<double>(kTicks) * kProcesses);
  });
}

}  // namespace

int bench_scheduler(std::span<const std::string_view> args) {
  bool json = false;
  if (const int status = parse_bench_args(args, "scheduler", kUsage, json); status >= 0) {
    return status;
  }

  const double tick_1k = process_tick(1'000);
  const double tick_100k = process_tick(100'000);
  if (tick_1k < 0 || tick_100k < 0) return 1;
  const double virt_1k = virtual_call(1'000);
  const double virt_100k = virtual_call(100'000);
  const double child = child_call();
  const double arb = arbitration();
  const double ratio = tick_100k / virt_100k;

  if (json) {
    std::printf(
        "{\"ns_per_process_tick_1k\":%.3f,\"ns_per_process_tick_100k\":%.3f,"
        "\"ns_per_virtual_call_1k\":%.3f,\"ns_per_virtual_call\":%.3f,"
        "\"ns_per_child_call\":%.3f,\"ns_per_arbitration\":%.3f,"
        "\"process_tick_100k_over_virtual_call\":%.3f}\n",
        tick_1k, tick_100k, virt_1k, virt_100k, child, arb, ratio);
  } else {
    std::printf("process tick, 1k processes     %8.2f ns   (floor: virtual call %6.2f ns)\n",
                tick_1k, virt_1k);
    std::printf("process tick, 100k processes   %8.2f ns   (floor: virtual call %6.2f ns, %.2fx)\n",
                tick_100k, virt_100k, ratio);
    std::printf("child behavior call            %8.2f ns\n", child);
    std::printf("arbitration, per request/tick  %8.2f ns   (10k processes, 100 resources)\n", arb);
  }
  return 0;
}

}  // namespace osm::cli
