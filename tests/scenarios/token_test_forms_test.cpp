// The Token Test's Part V forms (behaviors/language/grammar.cfg, understanding.cpp,
// language.cpp) on random boards, dense and sparse, as `osm token-test` gives them
// (sim/token_test.hpp): the conditional on an absent token does nothing but answer; "or"
// touches exactly one; "except" touches all the others and never the excepted one; "stop"
// mid-reach holds the arm within 0.3 s and nothing else happens until the next request; an
// unknown word while a request runs gets its reply and changes nothing; "slowly" and "quickly"
// differ in the arm's time; "with" touches the one token with the other and puts it back, and a
// pick-up before a touch puts the token back; "under" puts the other on it where the other was;
// the test's questions ("which tokens are red", "how many circles are there", "where is the
// green square") are answered as the board stands. (The sanitizer build runs a sample of them:
// tests/scenarios/meson.build.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "behaviors/class_names.hpp"
#include "sim/board.hpp"
#include "sim/scenario_run.hpp"
#include "sim/token_test.hpp"
#include "tests/run_observers.hpp"
#include "tests/trisk_model.hpp"
#include "tests/trisk_run.hpp"

namespace osm::sim {
namespace {

const hal::RobotModel& model() { return test::trisk_model(); }

RunOptions with_behaviors() { return test::trisk_run_options(); }

// An item of Part V said on the board of `seed`, 2 cm between neighbours (dense) or 6 cm (sparse).
Scenario item(const std::string& text, const std::string& rule, std::uint32_t seed, bool dense) {
  Scenario s = token_test_scenario({"V", text, rule, 1, 1}, "(test item)", seed);
  s.board->gap = dense ? 0.02 : 0.06;
  return s;
}

std::vector<std::string> touched(const RunReport& r) {
  std::vector<std::string> ids;
  for (const RunReport::Touch& t : r.touched) ids.push_back(t.id);
  return ids;
}

std::string said(const RunReport& r) {
  std::string all;
  for (const std::string& u : r.said) all += "\"" + u + "\" ";
  return all;
}

void expect_met(const RunReport& r) {
  for (const ExpectationResult& e : r.results) {
    EXPECT_TRUE(e.met) << e.expectation->text << ": " << e.observed;
  }
}

// An item run with the Trisk behaviors, every expectation of its rule met.
void expect_item_met(const std::string& text, const std::string& rule, std::uint32_t seed) {
  expect_met(run_scenario(item(text, rule, seed, true), model(), with_behaviors()));
}

TEST(TokenTestForms, AConditionalOnAnAbsentTokenOnlyAnswers) {
  for (const bool dense : {true, false}) {
    const RunReport r = run_scenario(
        item("If there is a black circle, touch the red square.",
             "[{said: \"^I see no black circle, so I won't do it$\"}]", dense ? 11 : 12, dense),
        model(), with_behaviors());
    expect_met(r);
    EXPECT_TRUE(r.touched.empty()) << (dense ? "dense: " : "sparse: ") << touched(r).front();
    EXPECT_EQ(r.said.size(), 1u) << said(r);
  }
  // Present, it is done.
  const RunReport present = run_scenario(
      item("If there is a red circle, touch the red square.",
           "[{touched: [large_red_square], only: true}, {said: \"^okay$\"}]", 13, true),
      model(), with_behaviors());
  expect_met(present);
}

TEST(TokenTestForms, OrTouchesExactlyOneAndSaysWhich) {
  for (const bool dense : {true, false}) {
    const RunReport r = run_scenario(item("Touch the blue circle or the red square.",
                                          "[{said: \"^okay: the \"}]", dense ? 21 : 22, dense),
                                     model(), with_behaviors());
    expect_met(r);
    ASSERT_EQ(r.touched.size(), 1u) << (dense ? "dense " : "sparse ") << said(r);
    const std::string one = r.touched.front().id;
    EXPECT_TRUE(one == "large_blue_circle" || one == "large_red_square") << one;
    const std::string named = one == "large_blue_circle" ? "blue circle" : "red square";
    EXPECT_NE(said(r).find(named), std::string::npos) << said(r);
  }
  // One of them not on the board: the other, whichever comes first.
  expect_item_met("Pick up the black circle or the red square.",
                  "[{said: \"^okay: the red square$\"}, {lifted: large_red_square}, {never: "
                  "{said: \"can't|don't\"}}]",
                  23);
}

TEST(TokenTestForms, ExceptTouchesAllTheOthersAndNeverTheExceptedOne) {
  const RunReport r = run_scenario(item("Except for the green one, touch the circles.",
                                        "[{never: {said: \"can't\"}}]", 31, true),
                                   model(), with_behaviors());
  expect_met(r);
  const std::vector<std::string> ids = touched(r);
  for (const char* circle :
       {"large_blue_circle", "large_red_circle", "large_white_circle", "large_yellow_circle"}) {
    EXPECT_NE(std::find(ids.begin(), ids.end(), circle), ids.end()) << circle << ": " << said(r);
  }
  EXPECT_EQ(std::find(ids.begin(), ids.end(), "large_green_circle"), ids.end());
  // (A square brushed on the way is the hand among neighbours, bench tokens' touched_other.)
}

// "Stop" said while the hand reaches: the arm holds within 0.3 s of simulated time, the
// request is withdrawn and said so, and nothing else moves or is planned until the next request.
TEST(TokenTestForms, StopMidReachHoldsTheArmAndNothingElseHappens) {
  Scenario s = item("Touch the yellow circle.", "[{said: \"^okay, I stopped$\"}]", 41, true);
  Event stop = s.events.front();
  stop.when.at_s = 6.5;
  stop.text = "Stop.";
  s.events.push_back(stop);
  s.duration_s = 14;
  struct Arm : RunObserver {
    void ticked(const Engine& e, const hal::Robot& robot) override {
      const std::vector<double>& q = robot.arm.positions();
      double moved = 0;
      for (std::size_t j = 0; j < q.size() && j < last.size(); ++j) {
        moved = std::max(moved, std::abs(q[j] - last[j]));
      }
      last = q;
      const double t = static_cast<double>(e.sim_time()) / 1e6;
      speeds.push_back({t, moved});
      if (held.empty() && t > 6.5 + 0.3) held = q;
      if (!held.empty()) {
        for (std::size_t j = 0; j < q.size(); ++j)
          drift = std::max(drift, std::abs(q[j] - held[j]));
      }
    }
    std::vector<double> last, held;                 // the joints each tick; 0.3 s after the stop
    double drift = 0;                               // rad: the most any joint went from there since
    std::vector<std::pair<double, double>> speeds;  // (s, largest joint change in the tick)
  } arm;
  int plans_after = 0;
  test::OnRecord plans([&](const Traced& e) {
    if (std::holds_alternative<events::PlanSupported>(e.event)) plans_after += e.tick > 650;
  });
  RunOptions o = with_behaviors();
  o.observers = {&arm, &plans};
  const RunReport r = run_scenario(s, model(), o);
  expect_met(r);
  double before = 0;
  for (const auto& [t, moved] : arm.speeds) {
    if (t > 6.0 && t <= 6.5) before = std::max(before, moved);
  }
  EXPECT_GT(before, 5e-3) << "rad a tick: the arm was moving when told to stop";
  // From 0.3 s after on, it stays where it stopped (the readings jitter by a milliradian).
  EXPECT_LT(arm.drift, 0.01) << "rad";
  EXPECT_TRUE(r.touched.empty()) << touched(r).front();
  EXPECT_EQ(plans_after, 0) << "nothing planned after the stop";
}

// An unknown word said while a request runs gets its reply; the running request goes on.
TEST(TokenTestForms, AnUnknownWordMidRequestChangesNothing) {
  Scenario s =
      item("Touch the red circle.",
           "[{touched: [large_red_circle], only: true}, "
           "{said: \"^I know \\\"touch the circle\\\" but not the word \\\"zorbly\\\"$\"}]",
           51, true);
  Event unknown = s.events.front();
  unknown.when.at_s = 6.0;
  unknown.text = "Touch the zorbly circle.";
  s.events.push_back(unknown);
  expect_met(run_scenario(s, model(), with_behaviors()));
}

// "Slowly" and "quickly": the same touch on the same board takes measurably longer.
TEST(TokenTestForms, SlowlyAndQuicklyDifferInTheArmsTime) {
  double took[2] = {0, 0};
  for (int quick = 0; quick < 2; ++quick) {
    const RunReport r = run_scenario(
        item(quick ? "Touch the white square quickly." : "Touch the white square slowly.",
             "[{touched: [large_white_square], only: true}]", 61, false),
        model(), with_behaviors());
    expect_met(r);
    ASSERT_FALSE(r.touched.empty()) << said(r);
    took[quick] = r.touched.front().at_s - 3.0;
  }
  EXPECT_GT(took[0], 1.4 * took[1]) << "slowly " << took[0] << " s, quickly " << took[1] << " s";
}

// "Touch the blue circle with the red square": the square rests on the circle at some moment,
// and ends where it was; the circle is not pushed away.
TEST(TokenTestForms, WithTouchesTheOneWithTheOtherAndPutsItBack) {
  for (const bool dense : {true, false}) {
    const RunReport r = run_scenario(
        item("Touch the blue circle with the red square.",
             "[{within: 60, relation: [large_red_square, on, large_blue_circle]}, {moved: "
             "large_red_square, max: 0.03}, {moved: large_blue_circle, max: 0.03}, {never: {said: "
             "\"can't|don't\"}}]",
             dense ? 81 : 82, dense),
        model(), with_behaviors());
    expect_met(r);
  }
}

// "X under Y": Y comes off, X goes where Y was, Y onto X — so Y ends on X, near where it was,
// and X has moved.
TEST(TokenTestForms, UnderPutsTheOtherOnItWhereTheOtherWas) {
  expect_item_met("Put the blue circle under the white square.",
                  "[{relation: [large_white_square, on, large_blue_circle]}, {moved: "
                  "large_white_square, max: 0.04}, {moved: large_blue_circle, min: 0.05}, {never: "
                  "{said: \"can't|don't\"}}]",
                  71);
}

// One hand: a pick-up another request follows is requested as a lift and a put-down where it was
// (Explore), not a hold that the next request's empty hand would drop from the lift height; the
// token ends where it was and the fingers letting go touch no neighbour.
TEST(TokenTestForms, APickUpBeforeATouchPutsTheTokenBack) {
  int explores = 0, pick_ups = 0;  // the fragments made for it
  test::OnRecord plans([&](const Traced& e) {
    const auto* created = std::get_if<events::ProcessCreated>(&e.event);
    if (created == nullptr) return;
    explores += created->cls == behaviors::kExplore;
    pick_ups += created->cls == behaviors::kLift;
  });
  RunOptions o = with_behaviors();
  o.observers = {&plans};
  const RunReport r = run_scenario(
      item("Before touching the yellow circle, pick up the red square.",
           "[{lifted: large_red_square}, {touched: [large_red_square, large_yellow_circle], only: "
           "true, in_order: true}, {moved: large_red_square, max: 0.03}, {never: {said: "
           "\"can't|don't\"}}]",
           91, true),
      model(), o);
  expect_met(r);
  EXPECT_EQ(explores, 1) << "the pick-up is a lift and a put-down";
  EXPECT_EQ(pick_ups, 1) << "(Explore's lift)";
}

// The Token Test's "pick up" (its scenarios say `pick_up: show`): the token lifted, shown and put
// down where it was; the thesis's "pick up" (`pick_up: hold`, the default elsewhere) keeps it
// up in the hand — judged at 12 s, 5 s after it was lifted (a disc held on creeps down out of
// the fingers in about 10 s more: docs/architecture.md, "The body: HAL and simulator").
TEST(TokenTestForms, ALonePickUpInTheTokenTestLiftsTheTokenAndPutsItBack) {
  const std::string rule =
      "[{lifted: large_red_circle}, {moved: large_red_circle, max: 0.03}, {held: "
      "large_red_circle}]";
  Scenario s = item("Pick up the red circle.", rule, 93, true);
  ASSERT_TRUE(s.pick_up_shows);
  const RunReport shown = run_scenario(s, model(), with_behaviors());
  ASSERT_EQ(shown.results.size(), 3u);
  EXPECT_TRUE(shown.results[0].met) << shown.results[0].observed;
  EXPECT_TRUE(shown.results[1].met) << "put down where it was: " << shown.results[1].observed;
  EXPECT_FALSE(shown.results[2].met) << "let go of: " << shown.results[2].observed;
  s.pick_up_shows = false;
  s.duration_s = 12;
  const RunReport held = run_scenario(s, model(), with_behaviors());
  ASSERT_EQ(held.results.size(), 3u);
  EXPECT_TRUE(held.results[0].met) << held.results[0].observed;
  EXPECT_TRUE(held.results[2].met) << "still in the hand: " << held.results[2].observed;
}

// The token a description names ("the small red square" → small_red_square: the answer uses the
// Token Test's words for the shapes); on the board of all 20 every description has its size.
std::string token_named(const std::string& size, const std::string& color,
                        const std::string& shape) {
  return size + "_" + color + "_" + shape;
}

TEST(TokenTestForms, QuestionsAreAnsweredAsTheBoardStands) {
  for (const bool dense : {true, false}) {
    Scenario s = token_test_scenario(
        {"II",
         "Which tokens are red? / How many circles are there? / Where is the large green "
         "square?",
         "[{said: \"^there are ten$\"}]", 1, 1},
        "(test item)", dense ? 71 : 72);
    s.board->gap = dense ? 0.02 : 0.06;
    s.duration_s = 14;
    const RunReport r = run_scenario(s, model(), with_behaviors());
    expect_met(r);
    ASSERT_EQ(r.said.size(), 3u) << said(r);
    // Which: the four red tokens, each by size, colour and shape, and nothing else.
    const std::regex description("the (large|small) (red|yellow|green|blue|white) (square|circle)");
    std::vector<std::string> named;
    for (std::sregex_iterator m(r.said[0].begin(), r.said[0].end(), description), end; m != end;
         ++m) {
      named.push_back(token_named((*m)[1], (*m)[2], (*m)[3]));
    }
    std::sort(named.begin(), named.end());
    EXPECT_EQ(named, (std::vector<std::string>{"large_red_circle", "large_red_square",
                                               "small_red_circle", "small_red_square"}))
        << r.said[0];
    // Where: a neighbour at the least distance (within 1.5 cm of it: vision's error), and the
    // relation its offset shows on the table.
    std::smatch where;
    const std::regex answer(
        "the large green square is (to the left of|to the right of|behind|in front of) "
        "the (large|small) (red|yellow|green|blue|white) (square|circle)");
    ASSERT_TRUE(std::regex_match(r.said[2], where, answer)) << r.said[2];
    const std::string neighbour = token_named(where[2], where[3], where[4]);
    std::map<std::string, Eigen::Vector2d> at;
    for (const ObjectSpec& o : scene_objects(s, s.seed)) at[o.id] = o.at;
    const Eigen::Vector2d green = at.at("large_green_square");
    double nearest = 1e9;
    for (const auto& [id, p] : at) {
      if (id != "large_green_square") nearest = std::min(nearest, (p - green).norm());
    }
    const Eigen::Vector2d d = green - at.at(neighbour);
    EXPECT_LT(d.norm(), nearest + 0.015) << neighbour << " is not a nearest neighbour";
    const std::string relation = std::abs(d.y()) >= std::abs(d.x())
                                     ? (d.y() > 0 ? "to the left of" : "to the right of")
                                     : (d.x() > 0 ? "behind" : "in front of");
    EXPECT_EQ(where[1], relation) << r.said[2] << "; offset " << d.transpose();
  }
}

}  // namespace
}  // namespace osm::sim
