// thesis §4.9 "Planning and Talking": the conditions and plan fragments of the Trisk instance,
// and the primary motivations that use them (§3.4.1). Conditions read only the belief context —
// the hand's body schema (`tool`, `joints`), the grasp detector's history, the objects'
// locations and `held` flags — never the robot directly.
//
// Conditions: AtObject(obj) — the open hand at the object's grasp point, no fingertip pressing
// on a top as high as the object's; IsGrasping(obj) — the
// hand holds it; HandEmpty — the hand open and holding nothing; PickUp(obj) — held at least
// `lift_height` above the table; AtLocation(obj, place) — the object, let go and resting (its
// centre less than `resting_above` over its support), within `at_location` of the place's
// location on the table; HeldAt(obj, place) — the same, still in the hand; Grouped(x, y) — within
// `beside` + 4 cm of each other on the table; HandClear — the hand at the approach height or
// higher; LookingAtTable — the neck turned to the table.
//
// Fragments (steps in brackets; a condition repeated in the next step is sustained):
//   Release           [OpenHand]                                   → HandEmpty
//   MoveToObject(o)   [HandEmpty] [HandEmpty, ShapeForGrasp(o)] [MoveTo(o)]        → AtObject(o)
//   Grasp(o)          [AtObject(o)] [CloseHand, AllowFingerContact]              → IsGrasping(o)
//   GraspFromSide(o)  [HandEmpty] [HandEmpty, SpreadForGrasp] [MoveToSide(o)]
//                     [CloseHand, AllowFingerContact]                            → IsGrasping(o)
//   Lift(o)           [IsGrasping(o)] [IsGrasping(o), LiftUp(o), Weigh(o)]         → PickUp(o)
//   MoveObjectTo(o,t) [IsGrasping(o)] [IsGrasping(o), LiftUp(o), Weigh(o)]
//                     [IsGrasping(o), CarryTo(o, t)] [PutDown(o)] [LetGo(o)]
//                                                          → Grouped(t, o), Grouped(o, t)
//   Explore(o)        [PickUp(o)] [PutDown(o)] [LetGo(o)] [RetractHome]   (curiosity, §4.9)
//   SetDown(o)        [IsGrasping(o)] [PutDown(o)] [LetGo(o)] [RetractHome]   ("put it down")
//   HandMe(o)         [PickUp(o)] [PickUp(o), MoveToPerson] [PutDown(o)] [LetGo(o)] [RetractHome]
//                     (held out to the person, then put down in front of them)
//   Tap(o)            [HandEmpty] [PointFinger] [TapDown(o), WithdrawOnContact] [RetractHome]
//   Group(x, y)       [Grouped(x, y)] [RetractHome]
//   Look              [LookAtTable]                                       → LookingAtTable
//   TakeOffered       [CloseHand, AllowFingerContact]   (curiosity, when something is pressed
//                     into the idle hand: the grasp detector makes it a schema)
//   SetHeavy(o), SetLight(o)   [DescribeHeavy(o)] / [DescribeLight(o)]: the weight, told
// AllowFingerContact raises the touch-collision threshold so that closing on an object is not a
// collision; WithdrawOnContact lowers it to the contact force so that a tap's touch is one.
#include <algorithm>
#include <cmath>
#include <memory>

#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/trisk.hpp"

namespace osm::behaviors {
namespace {

using Eigen::Vector3d;
using Slots = std::span<const SchemaId>;

const Vector* latest_vector(const BeliefContext& b, SchemaId s, Field<Vector> field) {
  const Schema* schema = b.schema(s);
  return schema ? schema->history.value(field) : nullptr;
}

bool hand_open(const Trisk& t, const BeliefContext& b) {
  const Vector* q = latest_vector(b, t.ids().hand_schema, kJoints);
  if (q == nullptr || q->size() < 3) return false;
  for (int f = 0; f < 3; ++f) {
    // Open is -0.3 rad; opened for a grasp among neighbours, up to a little past straight.
    if ((*q)[static_cast<std::size_t>(f)] > 0.25) return false;
  }
  return true;
}

bool grasping(const Trisk& t, const BeliefContext& b) {
  const InteractionHistory* h = b.unbound_history(t.ids().grasp_detector);
  return h && h->is_true(kGrasping);
}

bool held(const BeliefContext& b, SchemaId obj) {
  const Schema* s = b.schema(obj);
  return s && s->history.is_true(kHeld);
}

// Whether the object rests (its centre less than `resting_above` over its support) within
// `at_location` of the place on the table: an object that slipped out of the hand over the place
// is last believed in the air, not at it. In the hand, over what it comes down onto: taken to be
// over the pile it was lifted off, a token held anywhere below 15 cm was let go of.
bool resting_at(const Trisk& t, const BeliefContext& b, SchemaId obj, SchemaId place) {
  const auto at = location_of(b, obj), there = location_of(b, place);
  const double support = held(b, obj) ? support_in_hand(b, obj) : support_of(b, obj);
  return at && there && at->z() - support < t.actions.resting_above &&
         (*at - *there).head<2>().norm() < t.actions.at_location;
}

// Whether a fingertip presses on something as high as `top` (within `on_top`): the hand came
// down onto a top (the object was pushed under it, Interaction 4), not around the object.
bool fingertip_on_top(const Trisk& t, const BeliefContext& b, double top) {
  for (SchemaId finger : t.ids().finger_schemas) {
    const Vector* touch = latest_vector(b, finger, kTouch);
    if (touch && touch->size() == 4 && (*touch)[0] > t.actions.touch_contact &&
        (*touch)[3] > top - t.actions.on_top) {
      return true;
    }
  }
  return false;
}

Behavior DescribeWeight(ProcessRef self, std::string weight) {
  self.write(self.binding(0), kWeight, weight);
  co_return Outcome::success();
}

}  // namespace

bool looking_at_table(const Trisk& t, const BeliefContext& b) {
  const Vector* q = latest_vector(b, t.ids().neck_schema, kAngles);
  return q && q->size() == 2 && std::abs((*q)[0] - hal::kLookAtTable[0]) < 0.05 &&
         std::abs((*q)[1] - hal::kLookAtTable[1]) < 0.05;
}

namespace {

const BindingSlot kObj{"obj", SchemaType::Object};
const BindingSlot kTarget{"target", SchemaType::Object};
const BindingSlot kX{"x", SchemaType::Object}, kY{"y", SchemaType::Object};

// The conditions (§3.4.3): predicates over the belief context.
void define_conditions(Planning& planning, Trisk* t) {
  const BindingSlot& obj = kObj;
  const BindingSlot &x = kX, &y = kY;
  planning.define(ConditionClass{
      .name = kAtObject, .slots = {obj}, .holds = [t](const BeliefContext& b, Slots s) {
        const ActionConfig& a = t->actions;
        const auto tool = point_of(b, t->ids().hand_schema, kTool);
        const auto at = location_of(b, s[0]);
        if (!tool || !at || !hand_open(*t, b)) return false;
        const double top = 2 * (at->z() - support_of(b, s[0]));
        const double within = std::clamp(top - 0.02, a.at_grasp_low, a.at_object);
        return (*tool - *at).head<2>().norm() < a.at_object &&
               std::abs(tool->z() - support_of(b, s[0]) - a.grasp_height) < within &&
               !fingertip_on_top(*t, b, support_of(b, s[0]) + top);
      }});
  planning.define(ConditionClass{
      .name = kIsGrasping, .slots = {obj}, .holds = [](const BeliefContext& b, Slots s) {
        return held(b, s[0]);
      }});
  planning.define(ConditionClass{.name = kHandEmpty, .holds = [t](const BeliefContext& b, Slots) {
                                   return hand_open(*t, b) && !grasping(*t, b);
                                 }});
  planning.define(ConditionClass{
      .name = kPickUp, .slots = {obj}, .holds = [t](const BeliefContext& b, Slots s) {
        const auto at = location_of(b, s[0]);
        return at && held(b, s[0]) && at->z() >= t->actions.lift_height - 0.01;
      }});
  planning.define(ConditionClass{.name = kAtLocation,
                                 .slots = {obj, {"place", std::nullopt}},
                                 .holds = [t](const BeliefContext& b, Slots s) {
                                   return !held(b, s[0]) && resting_at(*t, b, s[0], s[1]);
                                 }});
  planning.define(ConditionClass{.name = kHeldAt,
                                 .slots = {obj, {"place", std::nullopt}},
                                 .holds = [t](const BeliefContext& b, Slots s) {
                                   return held(b, s[0]) && resting_at(*t, b, s[0], s[1]);
                                 }});
  planning.define(ConditionClass{
      .name = kGrouped, .slots = {x, y}, .holds = [t](const BeliefContext& b, Slots s) {
        const auto p = location_of(b, s[0]), q = location_of(b, s[1]);
        return p && q && !held(b, s[0]) && !held(b, s[1]) &&
               (*p - *q).head<2>().norm() < t->actions.beside + 0.04;
      }});
  planning.define(ConditionClass{.name = kHandClear, .holds = [t](const BeliefContext& b, Slots) {
                                   const auto tool = point_of(b, t->ids().hand_schema, kTool);
                                   return tool && tool->z() >= t->actions.approach_height - 0.02;
                                 }});
  planning.define(ConditionClass{
      .name = kLookingAtTable,
      .holds = [t](const BeliefContext& b, Slots) { return looking_at_table(*t, b); }});
}

// The reaction controls (§3.4.7) and the told weights (SetX's children).
void define_reaction_controls(Trisk& trisk, Planning& planning) {
  const ActionConfig& a = trisk.actions;
  const BindingSlot& obj = kObj;
  planning.define_reaction_control(kAllowFingerContact, std::string(kTouchCollision.name), 1e9);
  planning.define_reaction_control(kWithdrawOnContact, std::string(kTouchCollision.name),
                                   a.touch_contact);
  for (const char* weight : {"heavy", "light"}) {
    const std::string w = weight;
    trisk.engine.define({.name = w == "heavy" ? kDescribeHeavy : kDescribeLight,
                         .kind = ProcessKind::Sensory,
                         .slots = {obj},
                         .function = [w](ProcessRef self) { return DescribeWeight(self, w); }});
  }
}

// The plan fragments (§3.4.3): steps of conditions and actions, and their effects.
void define_fragments(Planning& planning) {
  const BindingSlot &obj = kObj, &target = kTarget, &x = kX, &y = kY;
  const std::vector<std::string> o = {"obj"};
  planning.define(PlanFragmentClass{
      .name = kRelease, .steps = {{{kOpenHand, {}}}}, .effects = {{kHandEmpty, {}}}});
  planning.define(PlanFragmentClass{
      .name = kMoveToObject,
      .slots = {obj},
      .steps = {{{kHandEmpty, {}}}, {{kHandEmpty, {}}, {kShapeForGrasp, o}}, {{kMoveTo, o}}},
      .effects = {{kAtObject, o}}});
  const Step close = {{kCloseHand, {}}, {kAllowFingerContact, {}}};
  planning.define(PlanFragmentClass{.name = kGrasp,
                                    .slots = {obj},
                                    .steps = {{{kAtObject, o}}, close},
                                    .effects = {{kIsGrasping, o}},
                                    .traits = {std::string(kGraspsItsObject)}});
  planning.define(PlanFragmentClass{.name = kGraspFromSide,
                                    .slots = {obj},
                                    .steps = {{{kHandEmpty, {}}},
                                              {{kHandEmpty, {}}, {kSpreadForGrasp, {}}},
                                              {{kMoveToSide, o}},
                                              close},
                                    .effects = {{kIsGrasping, o}},
                                    .traits = {std::string(kGraspsItsObject)}});
  const Step lift = {{kIsGrasping, o}, {kLiftUp, o}, {kWeigh, o}};
  planning.define(PlanFragmentClass{.name = kLift,
                                    .slots = {obj},
                                    .steps = {{{kIsGrasping, o}}, lift},
                                    .effects = {{kPickUp, o}}});
  planning.define(
      PlanFragmentClass{.name = kMoveObjectTo,
                        .slots = {obj, target},
                        .steps = {{{kIsGrasping, o}},
                                  lift,
                                  {{kIsGrasping, o}, {kCarryTo, {"obj", "target"}}},
                                  {{kPutDown, o}},
                                  {{kLetGo, o}}},
                        .effects = {{kGrouped, {"target", "obj"}}, {kGrouped, {"obj", "target"}}}});
  planning.define(PlanFragmentClass{
      .name = kExplore,
      .slots = {obj},
      .steps = {{{kPickUp, o}}, {{kPutDown, o}}, {{kLetGo, o}}, {{kRetractHome, {}}}}});
  planning.define(PlanFragmentClass{
      .name = kSetDown,
      .slots = {obj},
      .steps = {{{kIsGrasping, o}}, {{kPutDown, o}}, {{kLetGo, o}}, {{kRetractHome, {}}}}});
  planning.define(PlanFragmentClass{.name = kHandMe,
                                    .slots = {obj},
                                    .steps = {{{kPickUp, o}},
                                              {{kPickUp, o}, {kMoveToPerson, {}}},
                                              {{kPutDown, o}},
                                              {{kLetGo, o}},
                                              {{kRetractHome, {}}}}});
  planning.define(PlanFragmentClass{.name = kTap,
                                    .slots = {obj},
                                    .steps = {{{kHandEmpty, {}}},
                                              {{kPointFinger, {}}},
                                              {{kTapDown, o}, {kWithdrawOnContact, {}}},
                                              {{kRetractHome, {}}}}});
  planning.define(PlanFragmentClass{.name = kTakeOffered, .steps = {close}});
  planning.define(PlanFragmentClass{
      .name = kLook, .steps = {{{kLookAtTable, {}}}}, .effects = {{kLookingAtTable, {}}}});
  planning.define(PlanFragmentClass{
      .name = kGroup, .slots = {x, y}, .steps = {{{kGrouped, {"x", "y"}}}, {{kRetractHome, {}}}}});
  planning.define(
      PlanFragmentClass{.name = kSetHeavy, .slots = {obj}, .steps = {{{kDescribeHeavy, o}}}});
  planning.define(
      PlanFragmentClass{.name = kSetLight, .slots = {obj}, .steps = {{{kDescribeLight, o}}}});
}

// The primary motivations (§3.4.1) the instance is started with.
// The social motivation, if it is one of them (the language asks it).
SocialMotivation* define_motivations(Planning& planning,
                                     const std::vector<std::string>& motivations) {
  const auto wanted = [&](const char* m) {
    return std::find(motivations.begin(), motivations.end(), m) != motivations.end();
  };
  if (wanted("collision")) {
    planning.add(
        std::make_unique<CollisionMotivation>(std::string(kCollision.name), kAvoidCollision));
  }
  if (wanted("curiosity")) {
    planning.add(std::make_unique<CuriosityMotivation>(kExplore, kTakeOffered,
                                                       std::string(kInsideContact.name)));
  }
  if (!wanted("social")) return nullptr;
  return static_cast<SocialMotivation*>(&planning.add(std::make_unique<SocialMotivation>()));
}

}  // namespace

void define_plans(Trisk& trisk, TriskStart& start) {
  if (start.planning == nullptr) return;
  define_conditions(*start.planning, &trisk);
  define_reaction_controls(trisk, *start.planning);
  define_fragments(*start.planning);
  start.social = define_motivations(*start.planning, start.motivations);
}

}  // namespace osm::behaviors
