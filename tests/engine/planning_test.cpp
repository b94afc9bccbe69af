// The planning perspective (engine/planning/planning.hpp) in a scripted world: Interactions 2 and
// 3, priority flow, every revision case, fragments' steps, the motivations.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "engine/planning/outcome_store.hpp"
#include "planning_world.hpp"

namespace osm {
namespace {

using test::run;
using test::TableWorld;

bool has(const std::string& line, const std::string& part) {
  return line.find(part) != std::string::npos;
}

std::string temp_path(const std::string& name) {
  const std::string path = ::testing::TempDir() + name;
  std::remove(path.c_str());
  std::remove((path + "-wal").c_str());
  std::remove((path + "-shm").c_str());
  return path;
}

ClassId group_class(const TableWorld& w) { return w.engine.classes().find("Group")->id; }

// Interaction 2: "Group the gray block and the green block." The gray block (a battery) is
// heavy: lifting it fails, and the failure changes the prediction so that the green block is
// moved instead.
void interaction_2(TableWorld& w, SchemaId* gray_out = nullptr, SchemaId* green_out = nullptr) {
  const SchemaId gray = w.object("gray", 0.30, 0.10);
  const SchemaId green = w.object("green", 0.30, -0.20);
  w.heavy.insert(gray);
  w.social->request(*w.planning, "Group", {gray, green});
  w.run_until_answered(2000);
  if (gray_out) *gray_out = gray;
  if (green_out) *green_out = green;
}

TEST(Planning, Interaction2FailedFragmentMakesTheOtherObjectsFragmentNext) {
  TableWorld w;
  SchemaId gray = 0, green = 0;
  interaction_2(w, &gray, &green);
  ASSERT_EQ(w.social->results().size(), 1u);
  EXPECT_TRUE(w.social->results()[0].achieved) << words(w.social->results()[0].why);
  const auto attached = w.events("plan.attached");
  ASSERT_EQ(attached.size(), 2u) << w.engine.trace().text();
  const std::string first_bind =
      "\"bind\":[" + std::to_string(gray) + "," + std::to_string(green) + "]";
  const std::string second_bind =
      "\"bind\":[" + std::to_string(green) + "," + std::to_string(gray) + "]";
  EXPECT_TRUE(has(attached[0], "\"class\":\"MoveObjectTo\"") && has(attached[0], first_bind))
      << attached[0];
  EXPECT_TRUE(has(attached[1], second_bind)) << attached[1];
  EXPECT_EQ(w.events("plan.discarded").size(), 1u);
  EXPECT_TRUE(w.grouped(gray, green));
  // The heavy block stayed where it was; the green one moved next to it.
  EXPECT_DOUBLE_EQ((*test::location(w.engine.belief(), gray))[1], 0.10);
}

// Two blocks alike to the eye: the first failure blames what they share (colour) as much as
// what tells them apart, so both moves are predicted alike; the planner then tries the other
// one rather than repeating the move that just failed.
TEST(Planning, ChildThatJustFailedGoesAfterAnEquallyPredictedOne) {
  TableWorld w;
  const SchemaId a = w.object("blue", 0.3, 0.1);
  const SchemaId b = w.object("blue", 0.3, -0.2);
  w.heavy.insert(a);
  w.social->request(*w.planning, "Group", {a, b});
  w.run_until_answered(400);
  ASSERT_EQ(w.social->results().size(), 1u);
  EXPECT_TRUE(w.social->results()[0].achieved) << words(w.social->results()[0].why);
  const auto attached = w.events("plan.attached");
  ASSERT_EQ(attached.size(), 2u) << w.engine.trace().text();
  const auto bind = [](SchemaId x, SchemaId y) {
    return "\"bind\":[" + std::to_string(x) + "," + std::to_string(y) + "]";
  };
  EXPECT_TRUE(has(attached[0], bind(a, b))) << attached[0];
  EXPECT_TRUE(has(attached[1], bind(b, a))) << attached[1];
}

// Interaction 3, in a new engine that remembers Interaction 2 through the outcome store:
// "Group the red apple and the blue block." (Blue, not the thesis's green: Interaction 2's one
// failure was moving the battery *to* the green block, which would already decide here.) The
// robot reaches for the apple; "the red apple is heavy" switches the plan within one planner
// cycle, and the abandoned lift loses the arm.
TEST(Planning, Interaction3AttributeSwitchesThePlanWithinOnePlannerCycle) {
  const std::string db = temp_path("interaction3.osmdb");
  {
    OutcomeStore store(db);
    TableWorld w({}, &store);
    interaction_2(w);
    ASSERT_TRUE(w.social->results().at(0).achieved) << words(w.social->results().at(0).why);
  }
  OutcomeStore store(db);
  TableWorld w({}, &store);
  w.lift_time = milliseconds(2000);
  const SchemaId apple = w.object("red", 0.25, 0.15);
  const SchemaId block = w.object("blue", 0.35, -0.15);
  w.social->request(*w.planning, "Group", {apple, block});
  run(w.engine, 40);
  auto attached = w.events("plan.attached");
  ASSERT_EQ(attached.size(), 1u);
  ASSERT_TRUE(has(attached[0], "\"bind\":[" + std::to_string(apple) + "," + std::to_string(block)))
      << attached[0];
  const ProcessId lifting = w.engine.holder("arm");
  ASSERT_NE(lifting, kNoProcess);
  EXPECT_EQ(w.engine.process(lifting)->cls->name, "Lift");

  const Tick said = w.engine.now();
  w.say(apple, "weight", std::string("heavy"));  // "The red apple is heavy."
  w.engine.tick();
  attached = w.events("plan.attached");
  ASSERT_EQ(attached.size(), 2u) << w.engine.trace().text();
  EXPECT_TRUE(has(attached[1], "\"t\":" + std::to_string(said) + ","));
  EXPECT_TRUE(has(attached[1], "\"why\":\"replaced\""));
  EXPECT_TRUE(has(attached[1], "\"bind\":[" + std::to_string(block) + "," + std::to_string(apple)));
  bool released = false;
  for (const std::string& e : w.events("resource.released")) {
    released |= has(e, "\"t\":" + std::to_string(said) + ",") &&
                has(e, "\"pid\":" + std::to_string(lifting) + "}");
  }
  EXPECT_TRUE(released) << "the abandoned lift gave up the arm at once";
  w.run_until_answered(2000);
  ASSERT_EQ(w.social->results().size(), 1u);
  EXPECT_TRUE(w.social->results()[0].achieved);
  EXPECT_TRUE(w.grouped(apple, block));
}

// thesis §3.5.1, Figure 3-7: "Group the green block and the gray block" bound to two reference
// schemas. The fragment waits on Resolved for each; when the references resolve, every process
// bound to them is rebound to the referents, so the plan below Group is built on the objects.
// A reference that finds nothing is deleted: what is bound to it fails with its reason, and the
// fragment, never bound to an object, teaches the statistics nothing.
TEST(Planning, ReferenceStandsInForItsReferentUntilItResolves) {
  TableWorld w;
  const SchemaId gray = w.object("gray", 0.30, 0.10);
  const SchemaId green = w.object("green", 0.30, -0.20);
  w.heavy.insert(gray);
  const SchemaId ref_green =
      w.engine.create_schema(SchemaType::Reference, "the green block", "Coord");
  const SchemaId ref_gray =
      w.engine.create_schema(SchemaType::Reference, "the gray block", "Coord");
  const ProcessId group = w.social->request(*w.planning, "Group", {ref_green, ref_gray});
  test::run(w.engine, 20);
  const PlanNode* n = w.planning->node(group);
  ASSERT_NE(n, nullptr) << w.engine.trace().text();
  ASSERT_EQ(n->children.size(), 2u);  // Resolved(ref) for each, and nothing else yet
  for (ProcessId c : n->children) EXPECT_EQ(w.engine.process(c)->cls->name, "Resolved");
  EXPECT_TRUE(w.events("plan.attached").empty());
  w.engine.resolve_reference(ref_green, green);
  w.engine.resolve_reference(ref_gray, gray);
  EXPECT_EQ(w.engine.process(group)->bindings, (std::vector<SchemaId>{green, gray}));
  EXPECT_EQ(w.engine.belief().schema(ref_green), nullptr);
  ASSERT_EQ(w.events("schema.resolved").size(), 2u);
  w.run_until_answered(2000);
  ASSERT_EQ(w.social->results().size(), 1u);
  EXPECT_TRUE(w.social->results()[0].achieved) << words(w.social->results()[0].why);
  EXPECT_TRUE(w.grouped(gray, green));
  const auto attached = w.events("plan.attached");
  ASSERT_FALSE(attached.empty());
  EXPECT_TRUE(has(attached[0], "\"class\":\"MoveObjectTo\"")) << attached[0];

  // A reference that finds nothing.
  const std::vector<SchemaId> pair = {green, gray};
  const double before = w.planning->predict(group_class(w), pair).likelihood;
  const SchemaId ref_blue =
      w.engine.create_schema(SchemaType::Reference, "the blue block", "Coord");
  w.social->request(*w.planning, "Group", {ref_blue, green});
  test::run(w.engine, 10);
  w.engine.delete_schema(ref_blue, "I can't find the blue block");
  w.run_until_answered(50);
  ASSERT_EQ(w.social->results().size(), 2u);
  EXPECT_FALSE(w.social->results()[1].achieved);
  const Failure& why = w.social->results()[1].why;
  EXPECT_EQ(innermost(why).kind, Failure::Kind::Cancelled) << words(why);
  EXPECT_EQ(innermost(why).text, "I can't find the blue block") << words(why);
  EXPECT_EQ(w.planning->predict(group_class(w), pair).likelihood, before);
}

TEST(Planning, OnlyLeavesHoldPriority) {
  TableWorld w;
  const SchemaId a = w.object("blue", 0.3, 0.1);
  const SchemaId b = w.object("green", 0.3, -0.2);
  const ProcessId root = w.social->request(*w.planning, "Group", {a, b});
  run(w.engine, 3);  // Group → Grouped (a leaf, so it holds priority and asks for the planner)
  const PlanNode* group = w.planning->node(root);
  ASSERT_NE(group, nullptr);
  ASSERT_EQ(group->children.size(), 1u);
  const ProcessId grouped = group->children[0];
  EXPECT_EQ(w.engine.process(root)->priority, 0.0);
  run(w.engine, 5);  // the planner attached MoveObjectTo, whose first step is a Lift
  const ProcessId move = w.planning->node(grouped)->children.at(0);
  const ProcessId lift = w.planning->node(move)->children.at(0);
  EXPECT_EQ(w.engine.process(root)->priority, 0.0);
  EXPECT_EQ(w.engine.process(grouped)->priority, 0.0);
  EXPECT_EQ(w.engine.process(move)->priority, 0.0);
  EXPECT_DOUBLE_EQ(w.engine.process(lift)->priority, w.planning->config().scores.social);
  EXPECT_EQ(w.engine.holder("arm"), lift);
}

TEST(Planning, ConditionTrueMidExecutionStopsItsChildAndEndsTheRoot) {
  TableWorld w;
  w.lift_time = milliseconds(3000);
  const SchemaId a = w.object("blue", 0.3, 0.1);
  const SchemaId b = w.object("green", 0.3, -0.2);
  const ProcessId root = w.social->request(*w.planning, "Grouped", {a, b});
  run(w.engine, 20);
  ASSERT_EQ(w.planning->node(root)->children.size(), 1u);
  const ProcessId move = w.planning->node(root)->children[0];
  w.say(a, "location", Vector{0.3, -0.15});  // the person moves the block over themselves
  w.run_until_answered(10);
  ASSERT_EQ(w.social->results().size(), 1u);
  EXPECT_TRUE(w.social->results()[0].achieved);
  EXPECT_EQ(w.engine.process(move), nullptr) << "the child was stopped and reclaimed";
  EXPECT_EQ(w.engine.holder("arm"), kNoProcess);
  EXPECT_TRUE(w.planning->roots().empty());
}

TEST(Planning, OvertimeChildIsStoppedCountedAFailureAndReplanned) {
  PlanningConfig config;
  config.overtime_factor = 3.0;
  TableWorld w(config);
  w.lift_time = seconds(100);  // this time the lift never ends
  const SchemaId a = w.object("blue", 0.3, 0.1);
  const SchemaId b = w.object("green", 0.3, -0.2);
  // Past moves took 1 s and always worked: t_s = 1 s.
  for (int i = 0; i < 6; ++i) {
    w.planning->record_outcome(w.engine.classes().find("MoveObjectTo")->id, std::vector<SchemaId>{},
                               true, 1.0);
  }
  w.social->request(*w.planning, "Grouped", {a, b});
  run(w.engine, 400);  // 4 s
  const auto overtime = w.events("plan.overtime");
  ASSERT_GE(overtime.size(), 1u) << w.engine.trace().text();
  EXPECT_TRUE(has(overtime[0], "\"predicted_s\":1"));
  EXPECT_GE(w.events("plan.attached").size(), 2u);
  EXPECT_EQ(w.planning->statistics().find({"MoveObjectTo", {}, {}, {}})->count, 7u);
}

TEST(Planning, UnplannableRootConditionTellsItsMotivation) {
  TableWorld w;
  w.planning->define(ConditionClass{
      .name = "Levitating",
      .slots = {{"x", SchemaType::Object}},
      .holds = [](const BeliefContext&, std::span<const SchemaId>) { return false; }});
  const SchemaId a = w.object("blue", 0.3, 0.1);
  w.social->request(*w.planning, "Levitating", {a});
  w.run_until_answered(20);
  ASSERT_EQ(w.social->results().size(), 1u);
  EXPECT_FALSE(w.social->results()[0].achieved);
  const Failure& why = w.social->results()[0].why;
  EXPECT_EQ(why.kind, Failure::Kind::NoPlan);
  EXPECT_EQ(why.text, "Levitating");
  EXPECT_EQ(why.cause, nullptr) << "nothing was tried";
  EXPECT_EQ(words(why), "no plan for Levitating");
}

TEST(Planning, BackchainingPermutesFreeSlotsAndBreaksTiesDeterministically) {
  TableWorld w;
  // NearAny(x) is made true by moving x next to any other object.
  w.planning->define(ConditionClass{
      .name = "NearAny",
      .slots = {{"x", SchemaType::Object}},
      .holds = [](const BeliefContext&, std::span<const SchemaId>) { return false; }});
  w.planning->define(
      PlanFragmentClass{.name = "MoveNextTo",
                        .slots = {{"object", SchemaType::Object}, {"target", SchemaType::Object}},
                        .steps = {{{"Place", {"object", "target"}}}},
                        .effects = {{"NearAny", {"object"}}}});
  const SchemaId a = w.object("blue", 0.3, 0.1);
  const SchemaId b = w.object("green", 0.3, -0.2);
  const SchemaId c = w.object("red", 0.1, -0.2);
  const ProcessId root = w.social->request(*w.planning, "NearAny", {a});
  run(w.engine, 2);
  const auto s = w.planning->suggestions(root);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].bindings, (std::vector<SchemaId>{a, b}));
  EXPECT_EQ(s[1].bindings, (std::vector<SchemaId>{a, c}));
  // Learning that moving another object next to green things fails, and next to red ones
  // works, makes c the choice.
  const SchemaId d = w.object("yellow", 0.0, 0.0);
  const ClassId move = w.engine.classes().find("MoveNextTo")->id;
  for (int i = 0; i < 3; ++i) {
    w.planning->record_outcome(move, std::vector<SchemaId>{d, b}, false, 1.0);
    w.planning->record_outcome(move, std::vector<SchemaId>{d, c}, true, 1.0);
  }
  const auto t = w.planning->suggestions(root);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].bindings, (std::vector<SchemaId>{a, c}));
  EXPECT_EQ(t[1].bindings, (std::vector<SchemaId>{a, d})) << "a tie with c, broken by schema id";
  EXPECT_EQ(t[2].bindings, (std::vector<SchemaId>{a, b}));
  EXPECT_EQ(t[2].prediction.likelihood, 0.0);
}

// A fragment whose precondition is planned for (backchaining inside a fragment), then stays
// (sustained) through the next step, with a reaction-control child that changes a threshold
// only during its step, and a sensory step.
TEST(Planning, PreconditionsSustainedConditionsReactionControlAndSensorySteps) {
  TableWorld w;
  bool hand_ready = false;
  double force_during_squeeze = 0;
  w.planning->define(ConditionClass{
      .name = "HandReady",
      .slots = {{"x", SchemaType::Object}},
      .holds = [&](const BeliefContext&, std::span<const SchemaId>) { return hand_ready; }});
  w.engine.define({.name = "OpenHand",
                   .kind = ProcessKind::Action,
                   .slots = {{"x", SchemaType::Object}},
                   .resources = {"hand"},
                   .function = [&](ProcessRef) -> Behavior {
                     return [](bool* ready) -> Behavior {
                       co_await delay(milliseconds(100));
                       *ready = true;
                       co_return Outcome::success();
                     }(&hand_ready);
                   }});
  w.planning->wrap_action("PrepareHand", "OpenHand", {{"x", SchemaType::Object}}, {},
                          {{"HandReady", {"x"}}});
  w.planning->define_reaction_control("FirmGrip", "touch.collision_force", 9.0);
  w.engine.define({.name = "Squeeze",
                   .kind = ProcessKind::Action,
                   .slots = {{"x", SchemaType::Object}},
                   .resources = {"hand"},
                   .function = [&](ProcessRef self) -> Behavior {
                     return [](ProcessRef s, double* seen) -> Behavior {
                       co_await delay(milliseconds(50));
                       *seen = s.engine().parameters().get("touch.collision_force", 2.0);
                       co_return Outcome::success();
                     }(self, &force_during_squeeze);
                   }});
  w.engine.define({.name = "Weigh",
                   .kind = ProcessKind::Sensory,
                   .slots = {{"x", SchemaType::Object}},
                   .function = [](ProcessRef self) -> Behavior {
                     return [](ProcessRef s) -> Behavior {
                       s.write(s.binding(0), test::kWeight, "light");
                       co_return Outcome::success();
                     }(self);
                   }});
  const BehaviorClass& grip = w.planning->define(
      PlanFragmentClass{.name = "Grip",
                        .slots = {{"x", SchemaType::Object}},
                        .steps = {{{"HandReady", {"x"}}},
                                  {{"HandReady", {"x"}}, {"FirmGrip", {}}, {"Squeeze", {"x"}}},
                                  {{"Weigh", {"x"}}}}});
  const SchemaId a = w.object("blue", 0.3, 0.1);
  const ProcessId root = w.social->request(*w.planning, "Grip", {a});
  run(w.engine, 3);
  ASSERT_NE(w.planning->node(root), nullptr);
  ASSERT_EQ(w.planning->node(root)->children.size(), 1u);
  const ProcessId ready = w.planning->node(root)->children[0];
  run(w.engine, 3);
  ASSERT_EQ(w.planning->node(ready)->children.size(), 1u) << "the precondition was planned for";
  EXPECT_TRUE(has(w.events("plan.attached").at(0), "\"class\":\"PrepareHand\""));
  for (int i = 0; i < 40 && w.planning->node(root)->children.size() != 3; ++i) w.engine.tick();
  ASSERT_EQ(w.planning->node(root)->children.size(), 3u);
  EXPECT_EQ(w.planning->node(root)->children[0], ready) << "the same, sustained, condition";
  run(w.engine, 2);
  EXPECT_EQ(w.engine.parameters().get("touch.collision_force", 2.0), 9.0);
  w.run_until_answered(50);
  ASSERT_EQ(w.social->results().size(), 1u);
  EXPECT_TRUE(w.social->results()[0].achieved) << words(w.social->results()[0].why);
  EXPECT_EQ(force_during_squeeze, 9.0);
  EXPECT_FALSE(w.engine.parameters().find("touch.collision_force")) << "restored after its step";
  EXPECT_EQ(std::get<std::string>(
                w.engine.belief().schema(a)->history.latest("weight")->attribute()->value),
            "light");
  EXPECT_EQ(w.engine.belief().class_history(grip.id)->outcomes().size(), 1u);
}

TEST(Planning, SustainedConditionThatBreaksMakesTheStepWaitAndPlan) {
  TableWorld w;
  bool ready = true;
  w.planning->define(ConditionClass{
      .name = "Ready",
      .slots = {{"x", SchemaType::Object}},
      .holds = [&](const BeliefContext&, std::span<const SchemaId>) { return ready; }});
  w.planning->define(
      PlanFragmentClass{.name = "Careful",
                        .slots = {{"x", SchemaType::Object}},
                        .steps = {{{"Ready", {"x"}}}, {{"Ready", {"x"}}, {"Lift", {"x"}}}}});
  const SchemaId a = w.object("blue", 0.3, 0.1);
  w.lift_time = milliseconds(2000);
  w.social->request(*w.planning, "Careful", {a});
  run(w.engine, 10);
  ready = false;  // breaks while the lift runs: no fragment restores it, so the step fails
  w.run_until_answered(300);
  ASSERT_EQ(w.social->results().size(), 1u);
  EXPECT_FALSE(w.social->results()[0].achieved);
  const Failure& why = w.social->results()[0].why;
  ASSERT_EQ(why.kind, Failure::Kind::Step) << words(why);
  ASSERT_NE(why.cause, nullptr);
  EXPECT_EQ(why.cause->kind, Failure::Kind::NoPlan) << words(why);
  EXPECT_EQ(why.cause->text, "Ready");
}

TEST(Planning, WrappedActionIsAOneActionFragmentWithPreconditionsAndEffects) {
  TableWorld w;
  w.planning->define(
      ConditionClass{.name = "Lifted",
                     .slots = {{"x", SchemaType::Object}},
                     .holds = [](const BeliefContext& b, std::span<const SchemaId> s) {
                       const Schema* o = b.schema(s[0]);
                       const HistoryEntry* e = o ? o->history.latest("weight") : nullptr;
                       return e != nullptr;
                     }});
  const BehaviorClass& wrapped = w.planning->wrap_action(
      "LiftFragment", "Lift", {{"object", SchemaType::Object}}, {}, {{"Lifted", {"object"}}});
  EXPECT_EQ(wrapped.kind, ProcessKind::PlanFragment);
  const SchemaId a = w.object("blue", 0.3, 0.1);
  w.social->request(*w.planning, "Lifted", {a});
  w.run_until_answered(200);
  ASSERT_EQ(w.social->results().size(), 1u);
  EXPECT_TRUE(w.social->results()[0].achieved);
  EXPECT_TRUE(has(w.events("plan.attached").at(0), "\"class\":\"LiftFragment\""));
}

TEST(Planning, BadFragmentDeclarationIsRefusedNamingTheSlot) {
  TableWorld w;
  try {
    w.planning->define(PlanFragmentClass{
        .name = "Broken", .slots = {{"x", SchemaType::Object}}, .steps = {{{"Lift", {"y"}}}}});
    FAIL() << "expected an error";
  } catch (const LogicError& e) {
    EXPECT_STREQ(e.what(),
                 "plan fragment 'Broken': Lift is bound to 'y', which is not one of its slots");
  }
}

// The check pass, once every class is defined: a name that no class has, an effect that is not a
// condition, a mapping that binds too few schemas — each fails before anything runs, naming the
// fragment, where in it, and the name.
std::string check_error(const PlanFragmentClass& fragment) {
  TableWorld w;
  w.planning->check();  // the world's own declarations pass
  w.planning->define(fragment);
  try {
    w.planning->check();
  } catch (const LogicError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Planning, TheCheckPassNamesAnUnknownChildAWrongEffectAndASlotMismatch) {
  const std::vector<BindingSlot> x = {{"x", SchemaType::Object}};
  EXPECT_EQ(check_error({.name = "Typo", .slots = x, .steps = {{{"Lfit", {"x"}}}}}),
            "plan fragment 'Typo', step 1 names 'Lfit', which is not a defined class");
  EXPECT_EQ(check_error({.name = "NotACondition",
                         .slots = x,
                         .steps = {{{"Lift", {"x"}}}},
                         .effects = {{"Lift", {"x"}}}}),
            "plan fragment 'NotACondition', effect names 'Lift' (kind action), which is not a "
            "condition");
  EXPECT_EQ(check_error({.name = "Short", .slots = x, .steps = {{}, {{"Place", {"x"}}}}}),
            "plan fragment 'Short', step 2 binds 1 schemas to 'Place', which has 2 slots");
  EXPECT_EQ(check_error({.name = "Fine", .slots = x, .steps = {{{"Lift", {"x"}}}}}), "no error");
}

Behavior Detector(ProcessRef self) {
  co_await delay(milliseconds(200));
  self.write_own(test::kCollision, Vector{0.3, 0.0, 0.1});
  for (;;) co_await next_tick();
}

TEST(Planning, CollisionMotivationPreemptsCuriosityByTheDirectPathway) {
  TableWorld w;
  w.planning->add(std::make_unique<CollisionMotivation>("collision", "Withdraw"));
  auto& curiosity = static_cast<CuriosityMotivation&>(
      w.planning->add(std::make_unique<CuriosityMotivation>("Explore")));
  w.engine.define({.name = "Withdraw",
                   .kind = ProcessKind::Action,
                   .resources = {"arm"},
                   .function = [](ProcessRef) -> Behavior {
                     co_await delay(milliseconds(100));
                     co_return Outcome::success();
                   }});
  w.planning->define(PlanFragmentClass{
      .name = "Explore", .slots = {{"x", SchemaType::Object}}, .steps = {{{"Lift", {"x"}}}}});
  w.engine.define({.name = "Detector", .kind = ProcessKind::Sensory, .function = Detector});
  w.engine.instantiate("Detector");
  const SchemaId a = w.object("blue", 0.3, 0.1);
  const SchemaId b = w.object("green", 0.3, -0.2);
  run(w.engine, 25);
  const ProcessId withdraw = w.engine.holder("arm");
  ASSERT_NE(withdraw, kNoProcess);
  EXPECT_EQ(w.engine.process(withdraw)->cls->name, "Withdraw");
  EXPECT_DOUBLE_EQ(w.engine.process(withdraw)->priority, 0.95);
  run(w.engine, 200);
  EXPECT_TRUE(curiosity.explored(a));
  EXPECT_TRUE(curiosity.explored(b)) << "each object in turn, oldest first";
}

}  // namespace
}  // namespace osm
