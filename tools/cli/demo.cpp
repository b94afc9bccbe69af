// `osm demo`: the engine at work before there is a body — one object schema with its
// coordination process and a visual tracker; the curiosity motivation exploring it through a
// one-action plan fragment (deliberative pathway); an unbound collision detector whose report
// makes the collision motivation's withdrawal preempt the arm (direct pathway); and a faulty
// sensor whose exception fails only itself (thesis §3.2–3.4). Every trace event is narrated as
// it happens.
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/base/errors.hpp"
#include "engine/base/output_file.hpp"
#include "engine/core/awaitables.hpp"
#include "engine/core/engine.hpp"
#include "engine/planning/outcome_store.hpp"
#include "engine/planning/planning.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm demo [--ticks N] [--trace FILE] [--store FILE] [--quiet]\n"
    "\n"
    "Runs the engine demo and narrates every trace event.\n"
    "  --ticks N      ticks to run (default 150, 10 ms of sim time each)\n"
    "  --trace FILE   also write the JSON Lines trace to FILE\n"
    "  --store FILE   keep what the robot learns (outcome statistics) in the SQLite file FILE,\n"
    "                 created if absent, and start from what it holds\n"
    "  --quiet        print only the summary\n";

// The demo's history fields.
constexpr Field<Vector> kVisualLocation{"visual_location"};
constexpr Field<Vector> kLocation{"location"};
constexpr Field<Vector> kCollision{"collision"};

// thesis §3.3.2: reconciles the tracker's reports into the schema's location attribute.
Behavior ObjectCoordination(ProcessRef self) {
  Tick seen = -1;
  for (;;) {
    const SchemaId me = self.binding(0);
    const HistoryEntry* v = self.belief().schema(me)->history.latest(kVisualLocation);
    if (const Vector* at = value_in(v, kVisualLocation); at && v->tick != seen) {
      seen = v->tick;
      self.write(me, kLocation, *at);
    }
    co_await next_tick();
  }
}

// thesis §4.7.2: reports where it sees its object every 50 ms; the object drifts slowly.
Behavior VisTracker(ProcessRef self) {
  for (int i = 0;; ++i) {
    self.write(self.binding("obj"), kVisualLocation, Vector{0.30 + 0.002 * i, -0.10}, 0.9);
    co_await delay(milliseconds(50));
  }
}

// thesis §4.7.1: an unbound process; a scripted collision at 0.4 s.
Behavior CollisionDetector(ProcessRef self) {
  co_await delay(milliseconds(400));
  self.write_own(kCollision, Vector{0.32, -0.08, 0.05});
  for (;;) co_await next_tick();
}

Behavior Reach(ProcessRef) {
  co_await delay(milliseconds(300));
  co_return Outcome::success();
}

Behavior Lift(ProcessRef) {
  co_await delay(milliseconds(200));
  co_return Outcome::success(std::string("liftable"));
}

// thesis §1.1.2: curiosity explores an object by reaching for it and lifting it.
Behavior Explore(ProcessRef self) {
  Outcome reached = co_await Reach(self);
  if (!reached.ok()) co_return reached;
  co_return co_await Lift(self);
}

// thesis §3.4.1: move the hand away from a collision.
Behavior Withdraw(ProcessRef) {
  co_await delay(milliseconds(100));
  co_return Outcome::success();
}

Behavior BrokenSensor(ProcessRef) {
  co_await delay(milliseconds(200));
  throw RuntimeError("encoder read out of range");
}

void define_demo_classes(Engine& e) {
  using K = ProcessKind;
  e.define({.name = "ObjectCoordination",
            .kind = K::Coordination,
            .slots = {{"schema", SchemaType::Object}},
            .function = ObjectCoordination});
  e.define({.name = "VisTracker",
            .kind = K::Sensory,
            .slots = {{"obj", SchemaType::Object}},
            .function = VisTracker});
  e.define({.name = "CollisionDetector", .kind = K::Sensory, .function = CollisionDetector});
  e.define({.name = "Explore",
            .kind = K::Action,
            .slots = {{"obj", SchemaType::Object}},
            .resources = {"arm"},
            .function = Explore});
  e.define({.name = "Withdraw",
            .kind = K::Action,
            .resources = {"arm"},
            .on_resource_loss = OnResourceLoss::Fail,
            .function = Withdraw});
  e.define({.name = "BrokenSensor", .kind = K::Sensory, .function = BrokenSensor});
}

// One event as a line for people: `t=0040  resource.granted      "res":"arm","pid":6`.
std::string narrate(Tick t, const TraceEvent& e) {
  const std::string_view kind = name(kind_of(e));
  char head[64];
  std::snprintf(head, sizeof head, "t=%04lld  %-20.*s ", static_cast<long long>(t),
                static_cast<int>(kind.size()), kind.data());
  return head + fields_text(e);
}

// The demo's run and its summary; an exit status when it cannot run.
std::optional<int> run_demo(long ticks, bool quiet, const std::string& store_path,
                            std::optional<OutputFile>& trace_file) {
  Engine engine;
  engine.trace().write_to(trace_file ? trace_file->get() : nullptr);
  if (!quiet) {
    engine.trace().listen(
        [](const Traced& e) { std::printf("%s\n", narrate(e.tick, e.event).c_str()); });
  }
  define_demo_classes(engine);
  std::unique_ptr<OutcomeStore> store;
  try {
    if (!store_path.empty()) store = std::make_unique<OutcomeStore>(store_path);
  } catch (const StoreError& e) {
    std::fprintf(stderr, "osm demo: %s\n", e.what());
    return 2;
  }
  Planning planning(engine);
  planning.attach(store.get());
  planning.wrap_action("ExploreObject", "Explore", {{"obj", SchemaType::Object}}, {}, {});
  planning.add(std::make_unique<CuriosityMotivation>("ExploreObject"));
  planning.add(std::make_unique<CollisionMotivation>("collision", "Withdraw"));

  const SchemaId obj = engine.create_schema(SchemaType::Object, "obj", "ObjectCoordination");
  engine.instantiate("VisTracker", {obj});
  engine.instantiate("CollisionDetector");
  engine.instantiate("BrokenSensor");

  for (long t = 0; t < ticks; ++t) engine.tick();

  const Schema& s = *engine.belief().schema(obj);
  std::printf("\n%ld ticks (%.2f s of sim time), %llu trace events, trace hash %016llx\n", ticks,
              static_cast<double>(engine.sim_time()) / 1e6,
              static_cast<unsigned long long>(engine.trace().events()),
              static_cast<unsigned long long>(engine.trace().hash()));
  std::printf("object schema %u: %zu history entries", s.id, s.history.size());
  for (const HistoryEntry* o : s.history.outcomes()) {
    std::printf("; %s %s after %lld ticks", engine.classes().at(o->outcome()->cls).name.c_str(),
                o->outcome()->success ? "succeeded" : "failed",
                static_cast<long long>(o->outcome()->elapsed));
  }
  std::printf("\n");
  return std::nullopt;
}

}  // namespace

int demo(std::span<const std::string_view> args) {
  long ticks = 150;
  std::string trace_path, store_path;
  bool quiet = false;
  Args command("demo", kUsage);
  command.app().add_flag("--quiet", quiet);
  command.app().add_option("--ticks", ticks)->check(at_least(0));
  command.app().add_option("--trace", trace_path);
  command.app().add_option("--store", store_path);
  if (const std::optional<int> done = command.parse(args)) return *done;

  // Declared before the engine, so committed after it is gone: shutting down still traces. A
  // trace that cannot be written whole (a full disk) is exit 2, the old file left as it was.
  std::optional<OutputFile> trace_file;
  if (!trace_path.empty()) {
    try {
      trace_file.emplace(trace_path);
    } catch (const RuntimeError& e) {
      std::fprintf(stderr, "osm demo: %s\n", e.what());
      return 2;
    }
  }
  if (const std::optional<int> failed = run_demo(ticks, quiet, store_path, trace_file)) {
    return *failed;
  }
  if (trace_file) {
    try {
      trace_file->commit();
    } catch (const RuntimeError& e) {
      std::fprintf(stderr, "osm demo: writing the trace failed: %s\n", e.what());
      return 2;
    }
  }
  return 0;
}

}  // namespace osm::cli
