// The names the Trisk parts share are declared once and checked. behaviors/history_fields.hpp is
// the whole list of fields: scenarios that exercise seeing, touching, lifting, grouping,
// colliding and speech write no interaction-history field that it lacks, and each field's values
// are of the type it gives. behaviors/class_names.hpp is the whole list of classes: the parts
// define exactly those, and a name on one side only is refused at start, named.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "behaviors/class_names.hpp"
#include "behaviors/history_fields.hpp"
#include "behaviors/trisk.hpp"
#include "engine/planning/planning.hpp"
#include "hal/kinematics.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_run.hpp"
#include "sim/scenario_world.hpp"
#include "tests/behaviors/trisk_world.hpp"
#include "tests/run_observers.hpp"

namespace osm::behaviors {
namespace {

// The type a written value is of ("unknown" is what a vector field holds when it is not known).
std::string type_of(const Value& value) {
  if (const auto* text = std::get_if<std::string>(&value))
    return *text == "unknown" ? "unknown" : "text";
  if (std::holds_alternative<Vector>(value)) return "vector";
  if (std::holds_alternative<bool>(value)) return "flag";
  if (std::holds_alternative<double>(value)) return "number";
  return "none";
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
          t == to_string(declared->type) || (t == "unknown" && declared->type == FieldType::Vector);
      EXPECT_TRUE(fits) << field << " holds a " << t << "; history_fields.hpp says "
                        << to_string(declared->type);
    }
  }
}

// The handles agree with the table (they would not compile otherwise): each names its row.
TEST(HistoryFields, AHandleNamesItsFieldWithTheTypeTheTableGives) {
  EXPECT_EQ(kHeld.name, "held");
  EXPECT_EQ(history_field(kHeld.name)->type, FieldType::Flag);
  EXPECT_EQ(history_field(kVisualLocation.name)->type, Field<Vector>::type);
  EXPECT_EQ(history_field(kShape.name)->type, Field<std::string>::type);
}

struct ClassNames : TriskWorld {
  // Starts Trisk with a planner; the number of classes defined before it (the planner's own).
  std::size_t start_planning() {
    engine.attach(&body);
    planning = std::make_unique<Planning>(engine);
    const std::size_t first = engine.classes().size();
    trisk = start_trisk(engine, body.robot(), kSource + "/behaviors", planning.get(), {"social"});
    return first;
  }
};

// Started with a planner, the parts define every class class_names.hpp declares, and no other.
TEST_F(ClassNames, ThePartsDefineExactlyTheDeclaredClasses) {
  const std::size_t before = start_planning();
  EXPECT_EQ(engine.classes().size() - before, kTriskClasses.size());
  for (std::string_view name : kTriskClasses)
    EXPECT_NE(engine.classes().find(name), nullptr) << name;
}

std::string refusal(const BehaviorRegistry& registry, std::size_t first,
                    std::span<const std::string_view> declared) {
  try {
    check_declared_classes(registry, first, declared, true);
    return "accepted";
  } catch (const LogicError& e) {
    return e.what();
  }
}

// A class a part defines that the list lacks, and a name the list has that no part defines, are
// each refused with the name.
TEST_F(ClassNames, AClassOnOneSideOfTheListOnlyIsRefusedAtStartWithItsName) {
  const std::size_t first = start_planning();
  std::vector<std::string_view> declared(kTriskClasses.begin(), kTriskClasses.end());
  EXPECT_EQ(refusal(engine.classes(), first, declared), "accepted");
  declared.erase(std::find(declared.begin(), declared.end(), std::string_view(kTap)));
  EXPECT_EQ(refusal(engine.classes(), first, declared),
            "a part defines the behavior class 'Tap', which behaviors/class_names.hpp does not "
            "declare");
  declared.push_back(kTap);
  declared.push_back("Tapp");
  EXPECT_EQ(refusal(engine.classes(), first, declared),
            "behaviors/class_names.hpp declares the behavior class 'Tapp', which no part defines");
}

}  // namespace
}  // namespace osm::behaviors
