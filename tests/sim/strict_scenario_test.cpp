// A scenario means only what it says (README.md "Scenarios"): every expectation kind takes only
// its own fields, a scenario is one YAML document without tags, a check that cannot fail is
// refused, and the events that add, remove and move objects are played against what is on the
// table then — each refusal naming the file, the line and the field. What a board lays out and
// what an event puts on the table go through the initial scene's checks: on the table top, not
// inside another object.
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario.hpp"
#include "sim/scenario_world.hpp"
#include "tests/scenario_refusal.hpp"
#include "tests/sim/scripted.hpp"

namespace osm::sim {
namespace {

using test::error_of;

const std::string kScene =
    "duration: 5\nscene:\n  objects:\n"
    "    - {id: a, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0]}\n"
    "    - {id: b, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0.15]}\n";

std::string expecting(const std::string& line) { return kScene + "expect:\n  - " + line + "\n"; }

TEST(StrictScenario, AFieldAnotherKindTakesIsRefusedWithTheKind) {
  EXPECT_EQ(error_of(expecting("{relation: [a, beside, b], max: 0.01}")),
            "bad.yaml:7: field 'max': relation takes no max");
  EXPECT_EQ(error_of(expecting("{lifted: a, only: true}")),
            "bad.yaml:7: field 'only': lifted takes no only");
  EXPECT_EQ(error_of(expecting("{moved: a, max: 0.1, field: color, value: red}")),
            "bad.yaml:7: field 'field': moved takes no field");
  EXPECT_EQ(error_of(expecting("{touched: [a], max: 1}")),
            "bad.yaml:7: field 'max': touched takes no max");
  // What each kind does take is still taken.
  EXPECT_EQ(error_of(expecting("{touched: [a, b], only: true, in_order: true, within: 4}")),
            "(accepted)");
  EXPECT_EQ(error_of(expecting("{said: hello, min: 1, max: 2}")), "(accepted)");
  EXPECT_EQ(error_of(expecting("{belief: a, field: color, value: red, max: 0.03}")), "(accepted)");
}

TEST(StrictScenario, NeverTakesNoTimeWindowInsideOrBeside) {
  EXPECT_EQ(error_of(expecting("{never: {said: hello, within: 2}}")),
            "bad.yaml:7: field 'within': never is judged over the whole run: the expectation "
            "inside it takes no within");
  EXPECT_EQ(error_of(expecting("{within: 2, never: {said: hello}}")),
            "bad.yaml:7: field 'within': never is judged over the whole run: it takes the "
            "expectation inside it only");
  EXPECT_EQ(error_of(expecting("{never: {said: hello}}")), "(accepted)");
}

TEST(StrictScenario, ChecksThatCannotFailAreRefused) {
  EXPECT_EQ(error_of(expecting("{relation: [a, beside, a]}")),
            "bad.yaml:7: field 'relation': an object in a relation to itself checks nothing");
  EXPECT_EQ(error_of(expecting("{lifted: []}")),
            "bad.yaml:7: field 'lifted': an empty list checks nothing");
  EXPECT_EQ(error_of(expecting("{touched: []}")),
            "bad.yaml:7: field 'touched': an empty list is always met (with only: true: "
            "nothing)");
  EXPECT_EQ(error_of(expecting("{touched: [], only: true}")), "(accepted)");
  EXPECT_EQ(error_of(kScene + "events:\n  - {at: 1, swap: [a, a]}\n"),
            "bad.yaml:7: field 'swap': expected two different object ids");
}

TEST(StrictScenario, OneDocumentWithoutTags) {
  EXPECT_EQ(error_of(kScene + "---\nduration: 9\n"),
            "bad.yaml:7: a second YAML document (after ---): a scenario is one document");
  EXPECT_EQ(error_of("duration: !!str 5\n"),
            "bad.yaml:1: YAML tags (tag:yaml.org,2002:str) are not taken in a scenario");
  EXPECT_EQ(error_of(kScene + "name: !mine x\n"),
            "bad.yaml:6: YAML tags (!mine) are not taken in a scenario");
}

TEST(StrictScenario, EventsArePlayedAgainstWhatIsOnTheTableThen) {
  const std::string ball = "{id: c, shape: sphere, radius: 0.02, at: [0.4, -0.15]}";
  EXPECT_EQ(error_of(kScene + "events:\n  - {at: 1, add_object: {id: a, shape: sphere, "
                              "radius: 0.02, at: [0.4, -0.15]}}\n"),
            "bad.yaml:7: field 'id': adds 'a', which is on the table at 1.00 s already");
  EXPECT_EQ(error_of(kScene + "events:\n  - {at: 2, remove_object: a}\n"
                              "  - {at: 1, remove_object: a}\n"),
            "bad.yaml:7: field 'id': 'a' is not on the table at 2.00 s");
  EXPECT_EQ(error_of(kScene + "events:\n  - {at: 1, remove_object: b}\n"
                              "  - {at: 2, move_object: {id: b, to: [0.4, 0.1]}}\n"),
            "bad.yaml:8: field 'id': 'b' is not on the table at 2.00 s");
  // Removed, then added again: in time order, that is right.
  EXPECT_EQ(error_of(kScene + "events:\n  - {at: 3, add_object: " + ball +
                     "}\n  - {at: 1, add_object: " + ball + "}\n  - {at: 2, remove_object: c}\n"),
            "(accepted)");
}

// The world a scenario text makes (seed 1), and the message of the ScenarioError that making it
// or firing its events in order raises, or "(placed)".
std::string placing(const std::string& yaml) {
  static const hal::RobotModel model = hal::RobotModel::load(test::model_path());
  try {
    const Scenario s = parse_scenario(yaml, "bad.yaml");
    SimulatedWorld world(s, model, 1);
    for (std::size_t i = 0; i < s.events.size(); ++i) world.fire(i, "", s.events[i].when.at_s);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(placed)";
}

TEST(PlacedScenario, ABoardLaidOffTheTableIsRefused) {
  const std::string error = placing("duration: 5\nscene:\n  board: {gap: 0.1, at: [0.7, 0.4]}\n");
  EXPECT_NE(error.find("bad.yaml: field 'board': '"), std::string::npos) << error;
  EXPECT_NE(error.find(", off the table (x "), std::string::npos) << error;
  EXPECT_EQ(placing("duration: 5\nscene:\n  board: {tokens: all}\n"), "(placed)");
}

TEST(PlacedScenario, AnObjectAddedOrMovedIntoAnotherIsRefusedWithTheEventsLineAndTime) {
  EXPECT_EQ(placing(kScene + "events:\n  - {at: 1, add_object: {id: c, shape: box, size: [0.05, "
                             "0.05, 0.05], at: [0.46, 0.01]}}\n"),
            "bad.yaml:7: field 'events': at 1.00 s, objects 'a' and 'c' overlap by 40 mm where "
            "they are placed (the physics would throw them apart)");
  EXPECT_EQ(placing(kScene + "events:\n  - {at: 2, move_object: {id: b, to: [0.45, 0.02]}}\n"),
            "bad.yaml:7: field 'events': at 2.00 s, objects 'a' and 'b' overlap by 30 mm where "
            "they are placed (the physics would throw them apart)");
  // Beside it, or on it, is a place.
  EXPECT_EQ(placing(kScene + "events:\n  - {at: 1, add_object: {id: c, shape: box, size: [0.05, "
                             "0.05, 0.05], at: [0.45, -0.15]}}\n"
                             "  - {at: 2, add_object: {id: d, shape: box, size: [0.03, 0.03, "
                             "0.03], on: a}}\n  - {at: 3, move_object: {id: b, to: [0.6, 0.1]}}\n"),
            "(placed)");
}

}  // namespace
}  // namespace osm::sim
