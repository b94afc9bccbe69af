// The scenario format's fields for objects on objects and for what acts on them do (README.md
// "Scenarios"; thesis ch. 5, what each interaction must show): an object `on` another stands on
// its top and the check for objects placed in one another takes it; `displaced`, `turned`,
// `on_table` and `still` are judged from the ground truth and report what they saw; an `idle`
// trigger waits for the robot to have finished; each refuses its misuse naming the line and the
// field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "behaviors/trisk.hpp"
#include "sim/scenario_run.hpp"
#include "tests/run_observers.hpp"
#include "tests/scenario_refusal.hpp"
#include "tests/trisk_model.hpp"

namespace osm::sim {
namespace {

const std::string kRoot = OSM_SOURCE_DIR;

const hal::RobotModel& model() { return test::trisk_model(); }

using test::error_of;

const std::string kTwoBoxes =
    "duration: 1\nscene:\n  objects:\n"
    "    - {id: base, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0]}\n"
    "    - {id: top, shape: box, size: [0.03, 0.03, 0.03], color: blue, on: base}\n";

TEST(ScenarioFields, AnObjectOnAnotherStandsOnItsTopAndStaysThere) {
  const Scenario s = parse_scenario(kTwoBoxes +
                                        "expect:\n"
                                        "  - {relation: [top, on, base]}\n"
                                        "  - {on_table: base}\n"
                                        "  - {on_table: top}\n"
                                        "  - {still: true}\n",
                                    "on.yaml");
  const std::vector<ObjectSpec> placed = scene_objects(s, 1);
  ASSERT_EQ(placed.size(), 2u);
  EXPECT_EQ(placed[1].at, placed[0].at);
  EXPECT_NEAR(placed[1].bottom, 0.05, 0.001);
  const RunReport r = run_scenario(s, model());  // the overlap check takes it
  ASSERT_EQ(r.results.size(), 4u);
  EXPECT_TRUE(r.results[0].met) << r.results[0].observed;
  EXPECT_TRUE(r.results[1].met) << r.results[1].observed;
  EXPECT_FALSE(r.results[2].met);
  EXPECT_EQ(r.results[2].observed.rfind("its bottom 0.050 m above the table top", 0), 0u)
      << r.results[2].observed;
  EXPECT_TRUE(r.results[3].met) << r.results[3].observed;
}

TEST(ScenarioFields, OnIsRefusedWithAtOnItselfInACycleOnARoundTopAndNamingNothing) {
  const std::string head = "duration: 1\nscene:\n  objects:\n";
  const std::string base = "    - {id: a, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0]}\n";
  EXPECT_EQ(error_of(head + base +
                     "    - {id: b, shape: box, size: [0.03, 0.03, 0.03], at: [0.4, 0], on: a}\n"),
            "bad.yaml:5: field 'at': not with 'on': it stands where what it is on stands");
  EXPECT_EQ(error_of(head + "    - {id: a, shape: box, size: [0.05, 0.05, 0.05], on: a}\n"),
            "bad.yaml:4: field 'on': an object cannot rest on itself");
  EXPECT_EQ(error_of(head + base + "    - {id: b, shape: box, size: [0.03, 0.03, 0.03], on: c}\n"),
            "bad.yaml:5: field 'on': no object 'c' in the scene");
  EXPECT_EQ(error_of(head + "    - {id: b, shape: box, size: [0.03, 0.03, 0.03], on: c}\n" +
                     "    - {id: c, shape: box, size: [0.03, 0.03, 0.03], on: b}\n"),
            "bad.yaml:4: field 'on': 'b' would rest on itself (through 'c')");
  EXPECT_EQ(error_of(head + "    - {id: ball, shape: sphere, radius: 0.03, at: [0.45, 0]}\n" +
                     "    - {id: b, shape: box, size: [0.03, 0.03, 0.03], on: ball}\n"),
            "bad.yaml:5: field 'on': 'ball' is round: nothing rests on it");
  EXPECT_EQ(error_of(head + base + "events:\n  - {at: 0.5, add_object: {id: c, shape: box, " +
                     "size: [0.03, 0.03, 0.03], on: d}}\n"),
            "bad.yaml:6: field 'on': no object 'd' in the scene or added by an event");
  // On a board's token, where the seed put it.
  const Scenario on_token = parse_scenario(
      "duration: 1\nscene:\n  board: {tokens: large}\n  objects:\n"
      "    - {id: cup, shape: cylinder, radius: 0.02, length: 0.03, "
      "on: large_red_square}\n",
      "token.yaml");
  const std::vector<ObjectSpec> placed = scene_objects(on_token, 4);
  const auto square = std::find_if(placed.begin(), placed.end(),
                                   [](const ObjectSpec& o) { return o.id == "large_red_square"; });
  ASSERT_NE(square, placed.end());
  EXPECT_EQ(placed.front().at, square->at);
  EXPECT_NEAR(placed.front().bottom, 0.05, 0.001);
}

// An object added by an event on another stands on it where that one is then.
TEST(ScenarioFields, AnObjectAddedOnAnotherStandsWhereThatOneIsNow) {
  const Scenario s = parse_scenario(
      "duration: 2\nscene:\n  objects:\n"
      "    - {id: base, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0]}\n"
      "events:\n"
      "  - {at: 0.2, move_object: {id: base, to: [0.47, 0.1]}}\n"
      "  - {at: 0.6, add_object: {id: top, shape: box, size: [0.03, 0.03, 0.03], on: base}}\n"
      "expect:\n  - {relation: [top, on, base]}\n  - {displaced: base, direction: left, min: "
      "0.09, max: 0.11}\n",
      "added.yaml");
  const RunReport r = run_scenario(s, model());
  for (const ExpectationResult& x : r.results) EXPECT_TRUE(x.met) << x.observed;
}

// displaced: along the direction, in [min, max] (2 to 15 cm unless given), and across it less
// than half as far (at least 2 cm allowed).
TEST(ScenarioFields, DisplacedMeasuresAlongTheDirectionAndAcrossIt) {
  const std::string head =
      "duration: 1\nscene:\n  objects:\n"
      "    - {id: a, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0]}\n"
      "events:\n  - {at: 0.1, move_object: {id: a, to: [0.43, 0.06]}}\nexpect:\n";
  const RunReport r = run_scenario(parse_scenario(head + "  - {displaced: a, direction: left}\n"
                                                         "  - {displaced: a, direction: forward}\n"
                                                         "  - {displaced: a, direction: right}\n"
                                                         "  - {displaced: a, direction: left, max: "
                                                         "0.05}\n"
                                                         "  - {never: {displaced: a, direction: "
                                                         "back, min: 0.01}}\n",
                                                  "displaced.yaml"),
                                   model());
  ASSERT_EQ(r.results.size(), 5u);
  EXPECT_TRUE(r.results[0].met) << r.results[0].observed;
  EXPECT_EQ(r.results[0].observed, "displaced 0.060 m left, 0.020 m across at the end");
  EXPECT_FALSE(r.results[1].met) << "2 cm toward the robot, 6 cm across: " << r.results[1].observed;
  EXPECT_FALSE(r.results[2].met) << r.results[2].observed;
  EXPECT_FALSE(r.results[3].met) << r.results[3].observed;
  EXPECT_TRUE(r.results[4].met) << r.results[4].observed;
  EXPECT_EQ(error_of(head + "  - {displaced: a}\n"), "bad.yaml:8: field 'direction': missing");
  EXPECT_EQ(error_of(head + "  - {displaced: a, direction: up}\n"),
            "bad.yaml:8: field 'direction': expected left, right, back (away from the robot) or "
            "forward (toward it), not 'up'");
  EXPECT_EQ(error_of(head + "  - {moved: a, max: 0.1, direction: left}\n"),
            "bad.yaml:8: field 'direction': moved takes no direction");
  EXPECT_EQ(error_of(head + "  - {displaced: a, direction: left, min: 0.2}\n"),
            "bad.yaml:8: field 'displaced': its min is more than its max: never met");
}

// turned: the signed change of the yaw, counterclockwise positive, in degrees.
TEST(ScenarioFields, TurnedIsTheSignedChangeOfTheYawInDegrees) {
  // move_object puts an object down unturned: from 0.5 rad, a clockwise turn of 28.6 degrees.
  const std::string head =
      "duration: 1\nscene:\n  objects:\n"
      "    - {id: a, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0], yaw: 0.5}\n"
      "events:\n  - {at: 0.1, move_object: {id: a, to: [0.45, 0]}}\nexpect:\n";
  const RunReport r = run_scenario(parse_scenario(head + "  - {turned: a, min: -35, max: -25}\n"
                                                         "  - {turned: a, min: 25, max: 35}\n"
                                                         "  - {never: {turned: a, max: -40}}\n",
                                                  "turned.yaml"),
                                   model());
  ASSERT_EQ(r.results.size(), 3u);
  EXPECT_TRUE(r.results[0].met) << r.results[0].observed;
  EXPECT_EQ(r.results[0].observed, "turned -28.6 degrees at the end");
  EXPECT_FALSE(r.results[1].met);
  EXPECT_TRUE(r.results[2].met) << r.results[2].observed;
  EXPECT_EQ(error_of(head + "  - {turned: a}\n"),
            "bad.yaml:8: field 'turned': needs max or min (degrees)");
  EXPECT_EQ(error_of(head + "  - {turned: a, min: -200}\n"),
            "bad.yaml:8: field 'min': must be from -180 to 180 degrees, not -200");
}

// on_table: the bottom within 1 cm of the table top, over the table.
TEST(ScenarioFields, OnTableIsTheBottomAtTheTableTop) {
  const std::string head =
      "duration: 1.5\nscene:\n  objects:\n"
      "    - {id: a, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0]}\n"
      "    - {id: b, shape: cylinder, radius: 0.02, length: 0.03, on: a}\n"
      "events:\n  - {at: 0.2, remove_object: a}\nexpect:\n";
  const RunReport r =
      run_scenario(parse_scenario(head + "  - {on_table: b}\n"
                                         "  - {never: {on_table: b}}\n",
                                  "table.yaml"),
                   model());
  ASSERT_EQ(r.results.size(), 2u);
  EXPECT_TRUE(r.results[0].met) << "fallen onto the table when a went: " << r.results[0].observed;
  EXPECT_FALSE(r.results[1].met) << r.results[1].observed;
  EXPECT_EQ(error_of(head + "  - {on_table: b, max: 0.02}\n"),
            "bad.yaml:9: field 'max': on_table takes no max");
}

// still: nothing touched by the hand, nothing more than 1 cm from where it started.
TEST(ScenarioFields, StillIsNothingTouchedAndNothingMovedTheWholeRun) {
  const std::string head =
      "duration: 1\nscene:\n  objects:\n"
      "    - {id: a, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0]}\n";
  const auto still = [&](const std::string& events) {
    const RunReport r = run_scenario(
        parse_scenario(head + events + "expect:\n  - {still: true}\n", "still.yaml"), model());
    return r.results.at(0);
  };
  EXPECT_TRUE(still("").met) << still("").observed;
  const ExpectationResult pushed =
      still("events:\n  - {at: 0.1, move_object: {id: a, to: [0.47, 0]}}\n");
  EXPECT_FALSE(pushed.met);
  EXPECT_EQ(pushed.observed, "touched [], a moved 0.020 m at the end");
  EXPECT_EQ(error_of(head + "expect:\n  - {still: false}\n"),
            "bad.yaml:6: field 'still': expected true (nothing touched, nothing moved)");
  EXPECT_EQ(error_of(head + "expect:\n  - {never: {still: true}}\n")
                .rfind("bad.yaml:6: field 'still': still is judged over the whole run", 0),
            0u);
  EXPECT_EQ(error_of(head + "expect:\n  - {still: true, within: 1}\n")
                .rfind("bad.yaml:6: field 'within': still is judged over the whole run", 0),
            0u);
}

// idle: S seconds after the event before it fired, once no action has held the arm or the hand
// for S seconds — here after the robot has touched the block and its hand is home.
TEST(ScenarioFields, AnIdleEventWaitsUntilTheRobotHasFinished) {
  const Scenario s = parse_scenario(
      "duration: 30\nmotivations: [collision, social]\nscene:\n  objects:\n"
      "    - {id: red, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, "
      "at: [0.45, 0]}\n"
      "events:\n"
      "  - {at: 1, say: \"Touch the red block.\"}\n"
      "  - {when: {idle: 2}, move_object: {id: red, to: [0.45, 0.1]}}\n"
      "expect:\n  - {touched: [red]}\n",
      "idle.yaml");
  RunOptions o;
  o.install = [](Engine& engine, Planning& planning, ScenarioWorld& world, const Scenario& sc) {
    return std::shared_ptr<void>(behaviors::start_trisk(engine, world.robot(), kRoot + "/behaviors",
                                                        &planning, sc.motivations));
  };
  double moved_s = -1, last_action_s = -1;
  test::OnRecord watch([&](const Traced& e) {
    const double t = static_cast<double>(e.tick) / 100;
    if (const auto* fired = std::get_if<events::ScenarioEvent>(&e.event)) {
      if (fired->what == "move_object red") moved_s = t;
    }
    if (const auto* released = std::get_if<events::ResourceReleased>(&e.event)) {
      if (released->res == "arm" || released->res == "hand") last_action_s = t;
    }
  });
  o.observers = {&watch};
  const RunReport r = run_scenario(s, model(), o);
  EXPECT_TRUE(r.all_met()) << r.results.at(0).observed;
  ASSERT_GT(last_action_s, 1) << "the hand never went home";
  ASSERT_GT(moved_s, 0) << "the idle event never fired";
  EXPECT_NEAR(moved_s, last_action_s + 2, 0.05);
  EXPECT_EQ(error_of("duration: 5\nevents:\n  - {when: {idle: 0}, say: hi}\n"),
            "bad.yaml:3: field 'idle': must be more than 0 and at most 5 s (the run's duration), "
            "not 0");
  EXPECT_EQ(error_of("duration: 5\nevents:\n  - {when: {idle: 1, within: 2}, say: hi}\n"),
            "bad.yaml:3: field 'within': only hand_near takes it");
}

}  // namespace
}  // namespace osm::sim
