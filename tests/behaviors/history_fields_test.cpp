// behaviors/history_fields.hpp is the whole list: scenarios that exercise seeing, touching,
// lifting, grouping, colliding and speech write no interaction-history field that it lacks, and
// each field's values are of the type it gives.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "behaviors/history_fields.hpp"
#include "behaviors/trisk.hpp"
#include "engine/planning/planning.hpp"
#include "hal/kinematics.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_run.hpp"
#include "sim/scenario_world.hpp"
#include "tests/run_observers.hpp"

namespace osm::behaviors {
namespace {

const std::string kSource = OSM_SOURCE_DIR;

// The type a written value is of ("unknown" is what a vector field holds when it is not known).
std::string type_of(const Value& value) {
  if (const auto* text = std::get_if<std::string>(&value))
    return *text == "unknown" ? "unknown" : "text";
  if (std::holds_alternative<Vector>(value)) return "vector";
  if (std::holds_alternative<bool>(value)) return "flag";
  if (std::holds_alternative<double>(value)) return "number";
  return "none";
}

std::string type_name(FieldType t) {
  switch (t) {
    case FieldType::Flag: return "flag";
    case FieldType::Number: return "number";
    case FieldType::Vector: return "vector";
    case FieldType::Text: return "text";
  }
  return "?";
}

TEST(HistoryFields, EveryFieldTheBehaviorsWriteIsListedWithItsType) {
  std::set<std::string_view> names;
  for (const HistoryField& f : kHistoryFields) EXPECT_TRUE(names.insert(f.name).second) << f.name;

  const hal::RobotModel model = hal::RobotModel::load(kSource + "/sim/models/trisk.urdf");
  std::map<std::string, std::set<std::string>> seen;  // field: the types its values had
  sim::RunOptions options;
  options.install = [](Engine& engine, Planning& planning, sim::ScenarioWorld& world,
                       const sim::Scenario& s) {
    return std::shared_ptr<void>(
        start_trisk(engine, world.robot(), kSource + "/behaviors", &planning, s.motivations));
  };
  test::OnRecord types([&](const Traced& e) {
    if (const auto* a = std::get_if<events::HistoryAttribute>(&e.event)) {
      seen[std::string(a->field)].insert(type_of(*a->value));
    }
  });
  options.observers = {&types};
  for (const char* file :
       {"thesis/interaction2_group_slip.yaml", "thesis/interaction4_collision_claim.yaml",
        "token_test/board_pick_up_large_circle.yaml"}) {
    const sim::RunReport r =
        sim::run_scenario(sim::load_scenario(kSource + "/scenarios/" + file), model, options);
    EXPECT_TRUE(r.all_met()) << file;
  }
  ASSERT_GT(seen.size(), 20u);
  for (const auto& [field, types] : seen) {
    if (field.starts_with(kConditionField)) continue;  // the planner's own (engine)
    const HistoryField* declared = history_field(field);
    ASSERT_NE(declared, nullptr) << "'" << field << "' is written but not in history_fields.hpp";
    for (const std::string& t : types) {
      const bool fits =
          t == type_name(declared->type) || (t == "unknown" && declared->type == FieldType::Vector);
      EXPECT_TRUE(fits) << field << " holds a " << t << "; history_fields.hpp says "
                        << type_name(declared->type);
    }
  }
}

}  // namespace
}  // namespace osm::behaviors
