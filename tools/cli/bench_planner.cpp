// `osm bench planner`: what the planning perspective costs (thesis §3.4.3–3.4.4).
//
//  us_per_plan_cycle_{10,100,1000}  one planner cycle with that many object schemas, a two-slot
//                                   Grouped condition and a dozen fragment classes (one of them
//                                   with a free slot, so suggestions grow with the schemas): the
//                                   suggestions, their predictions and the revision check of
//                                   the running child
//  ns_per_prediction_{1e3,1e6}      one prediction of a two-slot fragment over schemas with
//                                   four categorical attributes, after that many stored
//                                   outcomes
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/awaitables.hpp"
#include "engine/planning/planning.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/timing.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm bench planner [--json]\n"
    "\n"
    "Measures the planner: one plan cycle at 10, 100 and 1000 object schemas, and one success\n"
    "prediction after 1e3 and 1e6 stored outcomes.\n"
    "  --json   print one JSON object instead of a table\n";

constexpr const char* kColors[] = {"red", "green", "blue", "yellow", "white", "black", "gray"};
constexpr const char* kShapes[] = {"ball", "block", "cup", "apple"};

Behavior Forever(ProcessRef) {
  for (;;) co_await next_tick();
}

class Requests : public Motivation {
 public:
  std::string_view name() const override { return "bench"; }
  void examine(Planning&) override {}
  void root_ended(Planning&, ProcessId, bool, const Failure&) override {}
};

struct World {
  Engine engine;
  Planning planning{engine};
  Requests requests;
  std::vector<SchemaId> objects;

  explicit World(int n_objects) {
    engine.define({.name = "Coord",
                   .kind = ProcessKind::Coordination,
                   .slots = {{"schema", SchemaType::Object}},
                   .function = Forever});
    engine.define({.name = "Act",
                   .kind = ProcessKind::Action,
                   .slots = {{"a", {}}, {"b", {}}},
                   .resources = {"arm"},
                   .function = Forever});
    planning.define(ConditionClass{
        .name = "Grouped",
        .slots = {{"x", SchemaType::Object}, {"y", SchemaType::Object}},
        .holds = [](const BeliefContext&, std::span<const SchemaId>) { return false; }});
    const std::vector<BindingSlot> two = {{"object", SchemaType::Object},
                                          {"target", SchemaType::Object}};
    // Three fragments that group, one of them through a free `via` slot; nine that do not.
    for (const char* name : {"MoveObjectTo", "PushTo"}) {
      planning.define(PlanFragmentClass{
          .name = name,
          .slots = two,
          .steps = {{{"Act", {"object", "target"}}}},
          .effects = {{"Grouped", {"object", "target"}}, {"Grouped", {"target", "object"}}}});
    }
    planning.define(
        PlanFragmentClass{.name = "MoveVia",
                          .slots = {{"object", SchemaType::Object},
                                    {"target", SchemaType::Object},
                                    {"via", SchemaType::Object}},
                          .steps = {{{"Act", {"object", "via"}}}, {{"Act", {"via", "target"}}}},
                          .effects = {{"Grouped", {"object", "target"}}}});
    for (int i = 0; i < 9; ++i) {
      const std::string c = "Other" + std::to_string(i);
      planning.define(ConditionClass{
          .name = c + "Done",
          .slots = two,
          .holds = [](const BeliefContext&, std::span<const SchemaId>) { return false; }});
      planning.define(PlanFragmentClass{.name = c,
                                        .slots = two,
                                        .steps = {{{"Act", {"object", "target"}}}},
                                        .effects = {{c + "Done", {"object", "target"}}}});
    }
    for (int i = 0; i < n_objects; ++i) {
      const SchemaId s = engine.create_schema(SchemaType::Object, "obj", "Coord");
      const ProcessId coord = engine.belief().schema(s)->coordinator;
      engine.write(coord, s, "color", std::string(kColors[i % 7]));
      engine.write(coord, s, "shape", std::string(kShapes[i % 4]));
      engine.write(coord, s, "weight", std::string(i % 5 ? "light" : "heavy"));
      engine.write(coord, s, "reachable", i % 3 != 0);
      engine.write(coord, s, "location", Vector{0.01 * i, 0.0});
      objects.push_back(s);
    }
  }
};

double plan_cycle(int n_objects) {
  World w(n_objects);
  w.planning.support(w.requests, "Grouped", {w.objects[0], w.objects[1]}, 0.6);
  for (int i = 0; i < 5; ++i) w.engine.tick();  // the condition is planned and its child runs
  const int cycles = n_objects >= 1000 ? 20 : 200;
  return best_of(5, [&] {
    const auto start = Clock::now();
    for (int i = 0; i < cycles; ++i) w.planning.plan_cycle();
    return elapsed_ns(start) / cycles / 1000.0;
  });
}

double prediction(long outcomes) {
  World w(1000);
  const ClassId move = w.engine.classes().find("MoveObjectTo")->id;
  std::uint64_t lcg = 99;  // seeded: the same history every run
  for (long i = 0; i < outcomes; ++i) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    const std::vector<SchemaId> b = {w.objects[(lcg >> 20) % 1000], w.objects[(lcg >> 40) % 1000]};
    if (b[0] == b[1]) continue;
    w.planning.record_outcome(move, b, (lcg >> 33) % 3 != 0, 1.0 + static_cast<double>(lcg % 50));
  }
  const std::vector<SchemaId> target = {w.objects[3], w.objects[8]};
  constexpr int kPredictions = 200'000;
  double sink = 0;
  const double ns = best_of(5, [&] {
    const auto start = Clock::now();
    for (int i = 0; i < kPredictions; ++i) sink += w.planning.predict(move, target).k;
    return elapsed_ns(start) / kPredictions;
  });
  if (sink < 0) std::puts("");  // keep the predictions observable
  return ns;
}

}  // namespace

int bench_planner(std::span<const std::string_view> args) {
  bool json = false;
  if (const int status = parse_bench_args(args, "planner", kUsage, json); status >= 0) {
    return status;
  }
  const double c10 = plan_cycle(10), c100 = plan_cycle(100), c1000 = plan_cycle(1000);
  const double p3 = prediction(1'000), p6 = prediction(1'000'000);
  if (json) {
    std::printf(
        "{\"us_per_plan_cycle_10\":%.3f,\"us_per_plan_cycle_100\":%.3f,"
        "\"us_per_plan_cycle_1000\":%.3f,\"ns_per_prediction_1e3\":%.1f,"
        "\"ns_per_prediction_1e6\":%.1f}\n",
        c10, c100, c1000, p3, p6);
  } else {
    std::printf("plan cycle, 10 object schemas      %10.2f us\n", c10);
    std::printf("plan cycle, 100 object schemas     %10.2f us\n", c100);
    std::printf("plan cycle, 1000 object schemas    %10.2f us\n", c1000);
    std::printf("prediction, 1e3 stored outcomes    %10.1f ns\n", p3);
    std::printf("prediction, 1e6 stored outcomes    %10.1f ns   (%.2fx the 1e3 figure)\n", p6,
                p6 / p3);
  }
  return 0;
}

}  // namespace osm::cli
