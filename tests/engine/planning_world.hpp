// A scripted table world for the planning tests — no physics. Objects are schemas whose
// `location` and `color` the test writes; Lift fails on objects the world says are heavy (and
// writes `weight`, as the thesis's lift fragment measures it); Place puts an object next to
// another. The vocabulary of Interactions 2 and 3: Group(x, y) needs Grouped(x, y), which
// MoveObjectTo(object, target) makes true either way round.
#pragma once
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "engine/core/awaitables.hpp"
#include "engine/planning/planning.hpp"
#include "fixtures.hpp"

namespace osm::test {

// The world's history fields.
inline constexpr Field<std::string> kWeight{"weight"};
inline constexpr Field<Vector> kLocation{"location"};
inline constexpr Field<Vector> kCollision{"collision"};

inline const Vector* location(const BeliefContext& b, SchemaId s) {
  const Schema* schema = b.schema(s);
  return schema ? schema->history.value(kLocation) : nullptr;
}

struct TableWorld {
  Engine engine;
  std::unique_ptr<Planning> planning;
  SocialMotivation* social = nullptr;
  std::set<SchemaId> heavy;  // ground truth the scripted Lift consults
  SimTime lift_time = milliseconds(500);

  explicit TableWorld(PlanningConfig config = {}, OutcomeStore* store = nullptr) {
    engine.trace().keep_text(true);
    define_coordination(engine);
    planning = std::make_unique<Planning>(engine, config);
    planning->attach(store);
    social = static_cast<SocialMotivation*>(&planning->add(std::make_unique<SocialMotivation>()));

    engine.define({.name = "Lift",
                   .kind = ProcessKind::Action,
                   .slots = {{"object", SchemaType::Object}},
                   .resources = {"arm"},
                   .function = [this](ProcessRef self) { return Lift(self); }});
    engine.define({.name = "Place",
                   .kind = ProcessKind::Action,
                   .slots = {{"object", SchemaType::Object}, {"target", SchemaType::Object}},
                   .resources = {"arm"},
                   .function = [](ProcessRef self) { return Place(self); }});
    planning->define(
        ConditionClass{.name = "Grouped",
                       .slots = {{"x", SchemaType::Object}, {"y", SchemaType::Object}},
                       .holds = [](const BeliefContext& b, std::span<const SchemaId> s) {
                         const Vector* p = location(b, s[0]);
                         const Vector* q = location(b, s[1]);
                         return p && q && std::hypot((*p)[0] - (*q)[0], (*p)[1] - (*q)[1]) < 0.1;
                       }});
    planning->define(PlanFragmentClass{
        .name = "MoveObjectTo",
        .slots = {{"object", SchemaType::Object}, {"target", SchemaType::Object}},
        .steps = {{{"Lift", {"object"}}}, {{"Place", {"object", "target"}}}},
        .effects = {{"Grouped", {"object", "target"}}, {"Grouped", {"target", "object"}}}});
    planning->define(
        PlanFragmentClass{.name = "Group",
                          .slots = {{"x", SchemaType::Object}, {"y", SchemaType::Object}},
                          .steps = {{{"Grouped", {"x", "y"}}}}});
  }

  Behavior Lift(ProcessRef self) {
    co_await delay(lift_time);
    const SchemaId obj = self.binding("object");
    const bool too_heavy = heavy.contains(obj);
    self.write(obj, kWeight, too_heavy ? "heavy" : "light");
    if (too_heavy) co_return Outcome::failure("slipped out of the hand");
    co_return Outcome::success();
  }

  static Behavior Place(ProcessRef self) {
    co_await delay(milliseconds(300));
    const Vector* there = location(self.belief(), self.binding("target"));
    if (there == nullptr) co_return Outcome::failure("no target location");
    self.write(self.binding("object"), kLocation, Vector{(*there)[0] + 0.05, (*there)[1]});
    co_return Outcome::success();
  }

  SchemaId object(std::string color, double x, double y) {
    const SchemaId s = engine.create_schema(SchemaType::Object, "obj", "Coord");
    say(s, "color", std::move(color));
    say(s, "location", Vector{x, y});
    return s;
  }

  // Writes an attribute as the schema's coordination process (a description, a measurement).
  void say(SchemaId s, std::string field, Value v) {
    engine.write(engine.belief().schema(s)->coordinator, s, field, std::move(v));
  }

  bool grouped(SchemaId a, SchemaId b) const {
    const Vector* p = location(engine.belief(), a);
    const Vector* q = location(engine.belief(), b);
    return p && q && std::hypot((*p)[0] - (*q)[0], (*p)[1] - (*q)[1]) < 0.1;
  }

  // Runs until the social motivation has a result or `ticks` pass.
  void run_until_answered(int ticks) {
    const std::size_t before = social->results().size();
    for (int i = 0; i < ticks && social->results().size() == before; ++i) engine.tick();
  }

  // The trace records of one kind, as lines.
  std::vector<std::string> events(const std::string& kind) const {
    std::vector<std::string> out;
    const std::string& text = engine.trace().text();
    const std::string needle = "\"ev\":\"" + kind + "\"";
    for (std::size_t at = 0, nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1) {
      const std::string line = text.substr(at, nl - at);
      if (line.find(needle) != std::string::npos) out.push_back(line);
    }
    return out;
  }
};

}  // namespace osm::test
