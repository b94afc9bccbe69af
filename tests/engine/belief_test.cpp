// The belief context (thesis §3.3): histories and their queries, the write-permission rule,
// schema creation, deletion and merging, outcomes, potential processes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fixtures.hpp"

namespace osm {
namespace {

using test::define;
using test::define_coordination;
using test::run;

constexpr Field<std::string> kColor{"color"};
constexpr Field<Vector> kContact{"contact"};

Behavior ColourTracker(ProcessRef self, std::vector<std::string> colours) {
  for (const std::string& c : colours) {
    // Read the binding each time: it follows the process through rebinding and merging.
    self.write(self.binding("obj"), kColor, c, 0.8);
    co_await next_tick();
  }
  for (;;) co_await next_tick();
}

Behavior Trespasser(ProcessRef self, SchemaId other) {
  self.write(other, kColor, "blue");
  co_return Outcome::success();
}

Behavior Collisions(ProcessRef self) {
  self.write_own(kContact, Vector{0.1, 0.2, 0.0});
  co_await next_tick();
  self.write_own(kContact, Vector{0.3, 0.2, 0.0});
  for (;;) co_await next_tick();
}

struct Belief : ::testing::Test {
  Engine e;
  test::EventWatch events{e};
  void SetUp() override {
    define_coordination(e);
    define(e, "Tracker",
           [](ProcessRef s) {
             return ColourTracker(s, {"red", "red", "orange"});
           },
           {}, ProcessKind::Sensory, {{"obj", SchemaType::Object}});
    define(e, "Collisions", Collisions, {}, ProcessKind::Sensory);
  }
};

TEST_F(Belief, LatestSinceAndBySourceAnswerWithTicks) {
  SchemaId obj = e.create_schema(SchemaType::Object, "obj", "Coord");
  ProcessId tracker = e.instantiate("Tracker", {obj});
  run(e, 5);
  const InteractionHistory& h = e.belief().schema(obj)->history;
  const HistoryEntry* latest = h.latest("color");
  ASSERT_NE(latest, nullptr);
  EXPECT_EQ(std::get<std::string>(latest->attribute()->value), "orange");
  EXPECT_EQ(latest->tick, 2);
  EXPECT_EQ(latest->source, tracker);
  EXPECT_EQ(latest->attribute()->confidence, 0.8);
  EXPECT_EQ(h.since("color", 1).size(), 2u);
  EXPECT_EQ(h.since("color", 3).size(), 0u) << "nothing new since tick 3: the data is stale";
  EXPECT_EQ(h.by_source(tracker).size(), 3u);
  EXPECT_EQ(h.latest("shape"), nullptr);
}

// A history written for hours stays bounded — each field's newest values and every
// outcome are kept, in order, and the latest of every field is still the latest.
TEST(History, KeepsEveryOutcomeAndEachFieldsNewestValues) {
  InteractionHistory h;
  const std::size_t keep = InteractionHistory::kKeepPerField;
  h.append({.tick = 0, .source = 1, .data = Attribute{"color", std::string("red"), {}}});
  OutcomeRecord done;
  done.cls = 7;
  for (Tick t = 1; t <= 5000; ++t) {
    h.append({.tick = t, .source = 2, .data = Attribute{"location", Vector{double(t), 0, 0}, {}}});
    if (t % 1000 == 0) h.append({.tick = t, .source = 3, .data = done});
  }
  EXPECT_LE(h.size(), 2 * keep + 1 + 5);
  EXPECT_EQ(h.outcomes().size(), 5u);
  ASSERT_NE(h.latest("color"), nullptr) << "a field written once long ago keeps its value";
  EXPECT_EQ(std::get<std::string>(h.latest("color")->attribute()->value), "red");
  EXPECT_EQ(h.latest("location")->tick, 5000);
  const auto recent = h.since("location", 0);
  ASSERT_GE(recent.size(), keep);
  for (std::size_t i = 1; i < recent.size(); ++i)
    EXPECT_EQ(recent[i]->tick, recent[i - 1]->tick + 1);
  for (std::size_t i = 1; i < h.entries().size(); ++i) {
    EXPECT_LE(h.entries()[i - 1].tick, h.entries()[i].tick) << "in order";
  }
}

TEST_F(Belief, BoundProcessMayWriteOnlyToItsOwnSchemas) {
  SchemaId mine = e.create_schema(SchemaType::Object, "obj", "Coord");
  SchemaId other = e.create_schema(SchemaType::Object, "obj", "Coord");
  define(e, "Trespasser", [other](ProcessRef s) { return Trespasser(s, other); }, {},
         ProcessKind::Sensory, {{"obj", SchemaType::Object}});
  ProcessId p = e.instantiate("Trespasser", {mine});
  run(e, 2);
  EXPECT_EQ(e.belief().schema(other)->history.size(), 0u);
  EXPECT_EQ(events.failed[p], "exception: process " + std::to_string(p) +
                                  " (Trespasser) is not bound to schema " + std::to_string(other) +
                                  " and may not write 'color' to its history");
  // The engine itself refuses such a write from outside a behavior, too.
  ProcessId tracker = e.instantiate("Tracker", {mine});
  EXPECT_THROW(e.write(tracker, other, "color", std::string("x")), PermissionError);
  EXPECT_THROW(e.write_own(tracker, "color", std::string("x")), PermissionError);
}

TEST_F(Belief, UnboundProcessWritesToItsOwnHistory) {
  ProcessId c = e.instantiate("Collisions");
  run(e, 3);
  const InteractionHistory* h = e.belief().unbound_history(c);
  ASSERT_NE(h, nullptr);
  ASSERT_EQ(h->size(), 2u);
  EXPECT_EQ(std::get<Vector>(h->latest("contact")->attribute()->value), (Vector{0.3, 0.2, 0.0}));
  SchemaId obj = e.create_schema(SchemaType::Object, "obj", "Coord");
  EXPECT_THROW(e.write(c, obj, "contact", 1.0), PermissionError);
}

// A field's handle carries its type: a value of another type is not written (it does not
// compile — a number to a flag, a flag to a number, text to a vector), and a read answers with
// the field's type, or nothing when the value is of another (a lost tracker's "unknown").
template <class F, class V>
constexpr bool writable = requires(ProcessRef r, F f, V v) {
  r.write(SchemaId{}, f, v);
};
static_assert(writable<Field<bool>, bool> && writable<Field<double>, int> &&
              writable<Field<Vector>, Vector> && writable<Field<std::string>, const char*>);
static_assert(!writable<Field<bool>, double> && !writable<Field<double>, bool> &&
              !writable<Field<Vector>, std::string> && !writable<Field<std::string>, double>);

TEST(History, AFieldIsReadAsItsTypeAndAnotherTypeReadsAsNothing) {
  constexpr Field<Vector> kWhere{"where"};
  constexpr Field<bool> kHeld{"held"};
  InteractionHistory h;
  h.append({.tick = 1, .data = Attribute{"held", true, std::nullopt}});
  h.append({.tick = 2, .data = Attribute{"where", Vector{0.1, 0.2}, std::nullopt}});
  ASSERT_NE(h.value(kWhere), nullptr);
  EXPECT_EQ(*h.value(kWhere), (Vector{0.1, 0.2}));
  EXPECT_TRUE(h.is_true(kHeld));
  h.append({.tick = 3, .data = Attribute{"where", std::string("unknown"), std::nullopt}});
  EXPECT_EQ(h.value(kWhere), nullptr) << "lost: no location";
  EXPECT_EQ(h.latest(kWhere)->tick, 3) << "though the entry says when it was lost";
  EXPECT_FALSE(h.is_true(Field<bool>{"never_written"}));
}

TEST_F(Belief, SchemaComesWithItsCoordinationProcess) {
  SchemaId obj = e.create_schema(SchemaType::Object, "obj", "Coord");
  const Schema* s = e.belief().schema(obj);
  ASSERT_NE(s, nullptr);
  ASSERT_NE(s->coordinator, kNoProcess);
  EXPECT_EQ(e.process(s->coordinator)->bindings, (std::vector<SchemaId>{obj}));
  EXPECT_TRUE(s->processes.contains(s->coordinator));
  EXPECT_THROW(e.rebind(s->coordinator, 0, kNoSchema), LogicError);
  EXPECT_THROW(e.create_schema(SchemaType::Object, "obj", "Tracker"), LogicError);
}

TEST_F(Belief, DeletingASchemaEndsItsProcessesSafely) {
  SchemaId obj = e.create_schema(SchemaType::Object, "obj", "Coord");
  ProcessId tracker = e.instantiate("Tracker", {obj});
  run(e, 2);
  const ProcessId coord = e.belief().schema(obj)->coordinator;
  e.delete_schema(obj);
  EXPECT_EQ(e.belief().schema(obj), nullptr);
  EXPECT_TRUE(e.process(tracker)->finished());
  EXPECT_EQ(e.process(tracker)->outcome.reason(), "schema 1 deleted");
  EXPECT_TRUE(e.process(coord)->finished());
  EXPECT_NO_THROW(run(e, 3));
  EXPECT_EQ(e.live_processes(), 0u);
}

TEST_F(Belief, MergingRebindsProcessesAndKeepsBothHistories) {
  SchemaId seen = e.create_schema(SchemaType::Object, "obj", "Coord");
  SchemaId felt = e.create_schema(SchemaType::Object, "obj", "Coord");
  ProcessId tracker = e.instantiate("Tracker", {felt});
  run(e, 2);
  e.merge_schemas(seen, felt);
  EXPECT_EQ(e.belief().schema(felt), nullptr);
  EXPECT_EQ(e.process(tracker)->bindings, (std::vector<SchemaId>{seen}));
  EXPECT_TRUE(e.belief().schema(seen)->processes.contains(tracker));
  EXPECT_EQ(e.belief().schema(seen)->history.size(), 2u);
  run(e, 2);  // the tracker now writes to the kept schema
  EXPECT_EQ(e.belief().schema(seen)->history.size(), 3u);
  EXPECT_EQ(
      std::get<std::string>(e.belief().schema(seen)->history.latest("color")->attribute()->value),
      "orange");
}

Behavior Attempt(ProcessRef self, bool succeed) {
  co_await delay(milliseconds(20));
  (void)self;
  co_return succeed ? Outcome::success() : Outcome::failure("slipped");
}

TEST_F(Belief, ActionOutcomesGoToSchemaAndClassHistories) {
  const BehaviorClass& grasp = define(e, "Grasp", [](ProcessRef s) { return Attempt(s, false); },
                                      {}, ProcessKind::Action, {{"obj", SchemaType::Object}});
  SchemaId obj = e.create_schema(SchemaType::Object, "obj", "Coord");
  e.instantiate("Grasp", {obj});
  run(e, 5);
  auto outcomes = e.belief().schema(obj)->history.outcomes();
  ASSERT_EQ(outcomes.size(), 1u);
  const OutcomeRecord& o = *outcomes[0]->outcome();
  EXPECT_FALSE(o.success);
  EXPECT_EQ(o.reason, "slipped");
  EXPECT_EQ(o.elapsed, 2);
  EXPECT_EQ(o.bindings, (std::vector<SchemaId>{obj}));
  ASSERT_NE(e.belief().class_history(grasp.id), nullptr);
  EXPECT_EQ(e.belief().class_history(grasp.id)->outcomes().size(), 1u);
}

TEST_F(Belief, PotentialProcessesPermuteDistinctSchemasOfTheRightTypes) {
  const BehaviorClass& move =
      define(e, "Move", [](ProcessRef s) { return Attempt(s, true); }, {}, ProcessKind::Action,
             {{"x", SchemaType::Object}, {"y", std::nullopt}});
  SchemaId o1 = e.create_schema(SchemaType::Object, "obj", "Coord");
  SchemaId o2 = e.create_schema(SchemaType::Object, "obj", "Coord");
  SchemaId l1 = e.create_schema(SchemaType::Location, "left-of", "Coord");
  auto pp = e.potential_processes(move.id);
  std::vector<std::vector<SchemaId>> got;
  for (const PotentialProcess& p : pp) got.push_back(p.bindings);
  EXPECT_EQ(got, (std::vector<std::vector<SchemaId>>{{o1, o2}, {o1, l1}, {o2, o1}, {o2, l1}}));
}

}  // namespace
}  // namespace osm
