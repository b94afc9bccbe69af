// thesis §4.7.1 "Object-Directed Actions", "Contact and collision": the action processes that
// take the arm and the hand (resources "arm" and "hand") and command them through the HAL, each
// watching its command to succeed or fail — and the engine writes every action's outcome and
// elapsed time to the histories of the schemas it is bound to (thesis §3.3.1).
//
//  MoveTo(obj)        the open hand to a grasp from above: over the object, then down to it,
//                     turned to leave the most room from its neighbours
//  MoveToSide(obj)    the hand to a grasp from the side: short of the object, then in to it
//  MoveAbove(obj)     the hand `approach_height` over the object
//  LiftUp(obj)        the held object straight up to `lift_height`  (fails if it slips out)
//  CarryTo(obj, tgt)  the held object over a place `beside` the target object, or over the
//                     target place itself, in a straight line, level     (fails if it slips)
//  CarryBack(obj)     the held object back over where it was grasped, level    (fails if it slips)
//  PutDown(obj)       the held object straight down to where it was grasped  (fails if it slips)
//  LowerToRest(obj)   the held object straight down until it rests on the table or on another
//                     object, felt at the fingertips; writes its `support`  (fails if it slips)
//  TapDown(obj)       the pointing hand down onto the object's top until the pointing fingertip
//                     touches it, turned to leave the most room from the neighbours (fails if
//                     another finger felt something, or the fingertip found the table)
//  MoveToPerson       what the hand holds carried out to the person, level (HandMe)
//  RetractHome        the arm back to its rest pose, out of the camera's view
//  CloseHand, OpenHand, SpreadForGrasp, PointFinger — the hand's commands
//  ShapeForGrasp(obj) the spread for a grasp, the fingers opened just wide enough for the object
//  LetGo(obj)         the fingers opened just past the object's width: it is let go of, and the
//                     neighbours it was put down among are not touched
//  AvoidCollision     the hand `withdraw` away from the newest collision point, at least as
//                     much up as across (the collision motivation's response, §4.7.1)
//  Weigh(obj)         a sensory process of the lifting steps: the load on the fingertips while
//                     the object is lifted, categorised light or heavy (§4.7.2); an object that
//                     slips out of the grip is heavy
// A moving action that loses the arm fails (it cannot resume mid-motion) and stops the arm.
// Every move takes its time times the `move_time_scale` parameter (1 unless a request asked for
// a manner: "touch the squares slowly").
#include <algorithm>
#include <array>
#include <cmath>

#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/hand_clearance.hpp"
#include "behaviors/motion.hpp"
#include "behaviors/trisk.hpp"
#include "engine/core/awaitables.hpp"

namespace osm::behaviors {
namespace {

using Eigen::Vector3d;

// The fingers' closing direction for a grasp of `obj` at `at`: square to the faces vision saw
// (`visual_yaw`), of the four such the one nearest pointing away from the robot; pointing away
// from the robot when vision gave no yaw.
double grasp_yaw(const BeliefContext& b, SchemaId obj, const Vector3d& at) {
  const double radial = std::atan2(at.y(), at.x());
  const Schema* s = b.schema(obj);
  const double* faces = s ? s->history.value(kVisualYaw) : nullptr;
  if (faces == nullptr) return radial;
  return radial + std::remainder(*faces - radial, M_PI / 2);
}

std::optional<Vector3d> object_at(ProcessRef self, std::size_t slot) {
  return location_of(self.belief(), self.binding(slot));
}

// The fingertip onto the object's top, the hand turned every 30° from square to the reach, for
// the most room from the neighbours (hand_clearance.hpp).
std::optional<Aim> aim_tap(const Trisk& t, hal::CollisionVolumes& volumes, const BeliefContext& b,
                           SchemaId obj, const Vector3d& at, double top, const Fingertip& tip) {
  std::vector<hal::Pose> turns;
  for (int k = 0; k < 12; ++k) {
    hal::Pose touch = hal::from_above(Vector3d::Zero(), std::atan2(at.y(), at.x()) + k * M_PI / 6);
    touch.translation() = Vector3d(at.x(), at.y(), top) -
                          touch.linear() * Vector3d(tip.across.x(), tip.across.y(), tip.beyond);
    turns.push_back(touch);
  }
  const hal::HandConfig& hand = t.robot.hand.config();
  return roomiest(t, volumes, neighbours(b, obj, at), turns,
                  {hand.closed_angle, hand.closed_angle, hand.point_angle, 0.0});
}

// The tool poses of a grasp from above, `grasp_height` over what the object stands on: the
// fingers closing square to the faces vision saw (a block: its four faces' directions, the
// nearest pointing away from the robot first) or at any turn (every 15°).
std::vector<hal::Pose> grasp_turns(const BeliefContext& b, SchemaId obj, const Vector3d& at,
                                   double grasp_height) {
  const Vector3d grasp(at.x(), at.y(), support_of(b, obj) + grasp_height);
  const Schema* s = b.schema(obj);
  const std::string* shape = s->history.value(kShape);
  const bool faces = shape && *shape == "block" && s->history.latest(kVisualYaw);
  const double first = grasp_yaw(b, obj, at);
  std::vector<hal::Pose> turns;
  for (int k = 0; k < (faces ? 4 : 24); ++k) {
    turns.push_back(hal::from_above(grasp, first + k * (faces ? M_PI / 2 : M_PI / 12)));
  }
  return turns;
}

// The open hand to a grasp from above, turned to leave the hand, opened as it is, the most room
// from the neighbours, down to `grasp_height` over what the object stands on. An object last placed
// by touch (a fingertip that met its edge) is looked at again first.
Behavior MoveTo(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  const Schema* s = self.belief().schema(obj);
  const HistoryEntry* felt = s ? s->history.latest(kTouchLocation) : nullptr;
  const HistoryEntry* seen = s ? s->history.latest(kVisualLocation) : nullptr;
  if (felt && (!seen || felt->tick > seen->tick)) co_await LookAgain(self, t, felt->tick);
  const auto at = object_at(self, 0);
  if (!at) co_return Outcome::failure("the object has no location");
  const hal::Hand& hand = t->robot.hand;
  hal::CollisionVolumes volumes(t->robot.model);
  const auto aim = roomiest(*t, volumes, neighbours(self.belief(), obj, *at),
                            grasp_turns(self.belief(), obj, *at, t->actions.grasp_height),
                            {hand.finger(0), hand.finger(1), hand.finger(2), hand.spread_angle()});
  if (!aim) co_return Outcome::failure("I cannot reach it");
  co_return co_await Reach(self, t, aim->tool.translation(), yaw_of(aim->tool), kNoSchema);
}

Behavior MoveAbove(ProcessRef self, Trisk* t) {
  const auto at = object_at(self, 0);
  if (!at) co_return Outcome::failure("the object has no location");
  const Vector3d over(at->x(), at->y(), t->actions.approach_height);
  co_return co_await Reach(self, t, over, std::atan2(at->y(), at->x()), kNoSchema);
}

// The tool horizontal, pointing away from the robot through the object, fingers closing
// sideways.
hal::Pose from_side(const Vector3d& at) {
  const Vector3d out = Vector3d(at.x(), at.y(), 0).normalized();
  hal::Pose p = hal::Pose::Identity();
  p.linear().col(2) = out;
  p.linear().col(0) = Vector3d(-out.y(), out.x(), 0);
  p.linear().col(1) = out.cross(p.linear().col(0));
  p.translation() = at;
  return p;
}

Behavior MoveToSide(ProcessRef self, Trisk* t) {
  const ActionConfig& a = t->actions;
  const auto at = object_at(self, 0);
  if (!at) co_return Outcome::failure("the object has no location");
  const Vector3d grasp(at->x(), at->y(), a.side_height);
  const Vector3d out = Vector3d(at->x(), at->y(), 0).normalized();
  const hal::Pose high = from_side(grasp - a.side_standoff * out + Vector3d(0, 0, 0.1));
  const hal::Pose start = from_side(grasp - a.side_standoff * out);
  const hal::Pose in = from_side(grasp);
  const Outcome above = co_await MoveArm(self, t, high, a.move_time, kNoSchema);
  if (!above.ok()) co_return above;
  const Outcome short_of = co_await MoveArm(self, t, start, a.short_move, kNoSchema);
  if (!short_of.ok()) co_return short_of;
  co_return co_await MoveArm(self, t, in, a.short_move, kNoSchema);
}

// The held object (the process's first binding) straight up or down until the tool is at `z`.
Behavior MoveHeldTo(ProcessRef self, Trisk* t, double z) {
  const SchemaId obj = self.binding(0);
  if (!holding(*t, obj)) co_return Outcome::failure("the hand does not hold it");
  const hal::Pose now = t->robot.arm.tool_pose();
  const hal::Pose there = moved_to(now, {now.translation().x(), now.translation().y(), z});
  co_return co_await MoveStraight(self, t, there, t->actions.move_time, obj);
}

// Up to the lift height, or over what is under the hand (the object taken off a pile). Where it
// rested is written as its `moved_from` ("now put it back").
Behavior LiftUp(ProcessRef self, Trisk* t) {
  const Vector3d at = t->robot.arm.tool_pose().translation();
  if (const auto rested = location_of(self.belief(), self.binding(0))) {
    self.write(self.binding(0), kMovedFrom, point_value(*rested));
  }
  co_return co_await MoveHeldTo(
      self, t,
      clear_height(*t, self.belief(), at, at, self.binding(0), t->actions.lift_height + 0.03));
}

Behavior CarryTo(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  const auto target = object_at(self, 1);
  if (!target) co_return Outcome::failure("the target has no location");
  if (!holding(*t, obj)) co_return Outcome::failure("the hand does not hold it");
  const Vector3d from = t->robot.arm.tool_pose().translation();
  // Beside an object, on the side the hand comes from; onto a place itself.
  const Schema* to = self.belief().schema(self.binding(1));
  const double offset = to && to->type == SchemaType::Location ? 0.0 : t->actions.beside;
  Eigen::Vector2d side = (from - *target).head<2>();
  side = side.norm() > 1e-3 ? side.normalized() : Eigen::Vector2d(-1, 0);
  Vector3d place(target->x() + offset * side.x(), target->y() + offset * side.y(), from.z());
  // Level, over whatever is under the way (a pile to put it on): up first if need be.
  place.z() = clear_height(*t, self.belief(), from, place, obj, from.z());
  if (place.z() > from.z()) {
    const Outcome rose = co_await MoveHeldTo(self, t, place.z());
    if (!rose.ok()) co_return rose;
  }
  const hal::Pose over = hal::from_above(place, yaw_of(t->robot.arm.tool_pose()));
  co_return co_await MoveStraight(self, t, over, t->actions.move_time, obj);
}

// Back over where the grasp began, level (TouchWith puts the object back where it was).
Behavior CarryBack(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  if (!holding(*t, obj)) co_return Outcome::failure("the hand does not hold it");
  const Vector3d from = t->robot.arm.tool_pose().translation();
  const Vector3d back(t->grasp().tool_at.x(), t->grasp().tool_at.y(), from.z());
  const hal::Pose over = hal::from_above(back, yaw_of(t->robot.arm.tool_pose()));
  co_return co_await MoveStraight(self, t, over, t->actions.move_time, obj);
}

// Down to the height it was grasped from, onto the table (Explore, MoveObjectTo); it stands on the
// table again.
Behavior PutDown(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  const Outcome put = co_await MoveHeldTo(self, t, t->grasp().tool_at.z() + 0.005);
  if (put.ok() && support_of(self.belief(), obj) != 0.0) self.write(obj, kSupport, 0.0);
  co_return put;
}

// Down until the held object rests on something: the table, or the top of another object ("put
// the red block on the blue block", PutAt). The fingertips feel it as the vertical load falling
// under `rest_load` of what they carried; an object too light to feel goes down to the height it
// was grasped from. The height it rests at is written as its `support` (the coordinate
// transform's plane, §4.7.2).
Behavior LowerToRest(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  if (!holding(*t, obj)) co_return Outcome::failure("the hand does not hold it");
  const ActionConfig& a = t->actions;
  // (Signed: once the object is pressed onto what it rests on the fingertips are pushed up; the
  // moment the weight they carry passes through zero lasts less than a tick.)
  const double carried = hanging_load(*t);
  const double rests_below = a.rest_load * carried;
  const StopWhen rests = [t, rests_below] { return hanging_load(*t) < rests_below; };
  const double above_bottom = t->grasp().tool_at.z() - support_of(self.belief(), obj);
  const hal::Pose now = t->robot.arm.tool_pose();
  const Vector3d at = now.translation();
  const hal::Pose down = moved_to(now, {at.x(), at.y(), above_bottom + 0.005});
  const Outcome put = co_await MoveStraight(self, t, down, a.move_time, obj,
                                            carried >= a.felt_load ? &rests : nullptr);
  if (!put.ok()) co_return put;
  const double rests_at = t->robot.arm.tool_pose().translation().z() - above_bottom;
  self.write(obj, kSupport, rests_at >= a.min_support ? rests_at : 0.0);
  co_return Outcome::success();
}

// Down onto the object's top until the pointing fingertip touches it (the Tap fragment's reaction
// control makes that touch a collision, and the collision reaction withdraws the hand). The hand
// comes down turned for the most room from the neighbours, and the touch counts only if the
// pointing finger felt it near the object's top. A fingertip that goes `tap_overshoot` below
// where the top should be and feels nothing has found nothing there: the hand stops (before it
// meets the table), goes out of the camera's way, looks again and comes down where the object is
// seen now, up to `tap_attempts` times. Where the fingertip stopped is written as the object's
// `touch_height`.
Behavior TapDown(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  const ActionConfig& a = t->actions;
  const Fingertip tip = pointing_fingertip(*t);
  hal::CollisionVolumes volumes(t->robot.model);
  for (int attempt = 1;; ++attempt) {
    const auto at = object_at(self, 0);
    if (!at) co_return Outcome::failure("the object has no location");
    const double support = support_of(self.belief(), obj);
    const double top = support + 2 * (at->z() - support);
    const auto aim = aim_tap(*t, volumes, self.belief(), obj, *at, top, tip);
    if (!aim) co_return Outcome::failure("I cannot reach it");
    if (aim->clearance < a.tap_clearance) {
      co_return Outcome::failure("there is no room for my finger beside it");
    }
    hal::Pose over = aim->tool;
    over.translation().z() = std::max(a.approach_height, over.translation().z() + 0.05);
    const Outcome reached = co_await Reach(self, t, over.translation(), yaw_of(over), kNoSchema);
    if (!reached.ok()) co_return reached;
    hal::Pose down = aim->tool;
    down.translation().z() -= std::min(a.tap_overshoot, top - support - 0.005);
    {
      const hal::CommandState& c = t->robot.arm.move_to(down, paced(self, a.move_time));
      const StopArmOnExit guard{t->robot.arm, c.id};
      while (c.running() && !any_contact(*t)) co_await next_tick();
    }
    if (any_contact(*t)) break;
    if (attempt == a.tap_attempts) {
      co_return Outcome::failure(Failure::said("I reached for it " + std::to_string(attempt) +
                                                   " times where I saw it and " +
                                                   std::string(kFoundNothing),
                                               kNotWhereSeen));
    }
    // Out of the camera's way, to see where it is now.
    const Tick missed = self.now();
    const Outcome away = co_await RetractHome(self, t);
    if (!away.ok()) co_return away;
    co_await LookAgain(self, t, missed);
  }
  t->robot.arm.stop("touched");
  for (int f = 0; f < 3; ++f) {
    if (f != kPointingFinger && t->robot.hand.fingertip(f).force.norm() > a.touch_contact) {
      co_return Outcome::failure("my hand touched something beside it");
    }
  }
  // (The fingertips' reported contact point lags a new contact; the tool's height does not.)
  const double support = support_of(self.belief(), obj);
  const double felt_at = t->robot.arm.tool_pose().translation().z() - tip.beyond;
  self.write(obj, kTouchHeight, felt_at - support);
  co_return Outcome::success();
}

// Held out to the person: carried level in a straight line, at the height it was lifted to, to
// the side of the table where the person is (a swing of the arm there shook a disc out of the
// fingers).
Behavior MoveToPerson(ProcessRef self, Trisk* t) {
  const hal::Pose now = t->robot.arm.tool_pose();
  const Vector3d to(t->actions.person_at[0], t->actions.person_at[1],
                    std::max(now.translation().z(), t->actions.lift_height));
  const SchemaId held = t->grasp().holding ? t->grasp().target : kNoSchema;
  co_return co_await MoveStraight(self, t, moved_to(now, to), t->actions.move_time, held);
}

// Closes until the fingertips feel the object: done when the grip settles, or when the grasp
// detector has held a grasp for `grasp_settled` (an object gripped off-centre never settles
// evenly, yet is held).
Behavior CloseHand(ProcessRef self, Trisk* t) {
  const hal::CommandState& c = t->robot.hand.close(t->actions.grip_force);
  const Tick settled = t->actions.grasp_settled / self.engine().tick_period();
  while (c.running() && !(t->grasp().holding && self.now() - t->grasp().since >= settled)) {
    co_await next_tick();
  }
  if (c.failed() && !t->grasp().holding) co_return Outcome::failure(c.reason);
  co_return Outcome::success();
}
Behavior OpenHand(ProcessRef, Trisk* t) { co_return co_await AwaitHand(t->robot.hand.open()); }
Behavior SpreadForGrasp(ProcessRef, Trisk* t) {
  co_return co_await AwaitHand(t->robot.hand.spread_for_grasp());
}
Behavior PointFinger(ProcessRef, Trisk* t) { co_return co_await AwaitHand(t->robot.hand.point()); }
// Spread for a grasp and open the fingers as wide as the neighbours leave room for, at least
// `grasp_margin` beyond the object's longer side (a block's top) or its width: wide open for an
// object on its own, which forgives an error in where it is believed to be; just wide enough on
// a Token Test board.
Behavior ShapeForGrasp(ProcessRef self, Trisk* t) {
  const Outcome spread = co_await AwaitHand(t->robot.hand.spread_for_grasp());
  if (!spread.ok()) co_return spread;
  const SchemaId obj = self.binding(0);
  const BeliefContext& b = self.belief();
  const auto at = object_at(self, 0);
  const hal::HandConfig& hand = t->robot.hand.config();
  double opening = opening_for(*t, seen_width(b, obj), t->actions.grasp_margin);
  if (at) {
    const std::vector<hal::Obstacle> around = neighbours(b, obj, *at);
    const std::vector<hal::Pose> turns = grasp_turns(b, obj, *at, t->actions.grasp_height);
    hal::CollisionVolumes volumes(t->robot.model);
    for (double q = hand.open_angle; q < opening; q += 0.05) {
      const auto aim = roomiest(*t, volumes, around, turns, {q, q, q, 0.0});
      if (aim && aim->clearance >= t->actions.grasp_clearance) {
        opening = q;
        break;
      }
    }
  }
  co_return co_await AwaitHand(t->robot.hand.open_to(opening));
}

// Lets go of the object put down: the fingers opened just `grasp_margin` past its width, no
// wider, for the neighbours it stands among (OpenHand opens them all the way). Let go of without
// being felt coming to rest since it was grasped, it came down onto the table
// (`support_in_hand`): that is its support now, not the pile it was lifted off.
Behavior LetGo(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  const double width = seen_width(self.belief(), obj);
  // (Written first: the put is done, and this ends, once the object is seen let go.)
  const double onto = support_in_hand(self.belief(), obj);
  if (support_of(self.belief(), obj) != onto) self.write(obj, kSupport, onto);
  co_return co_await AwaitHand(
      t->robot.hand.open_to(opening_for(*t, width, t->actions.grasp_margin)));
}

Behavior AvoidCollision(ProcessRef self, Trisk* t) {
  const HistoryEntry* newest = nullptr;
  for (ProcessId source : t->ids().contact_sources) {
    const InteractionHistory* h = self.belief().unbound_history(source);
    const HistoryEntry* e = h ? h->latest(kCollision) : nullptr;
    if (e && (!newest || e->tick > newest->tick)) newest = e;
  }
  const hal::Pose now = t->robot.arm.tool_pose();
  const auto contact = point_of(value_in(newest, kCollision));
  // Away from the contact and at least as much up as across (a fingertip that met a top from
  // above lifts off it rather than dragging it along); straight up when the contact is above
  // the hand (a torque-based collision, placed at the wrist: the arm was coming down onto
  // something).
  Vector3d away = contact ? Vector3d(now.translation() - *contact) : Vector3d::UnitZ();
  if (away.z() < 0 || away.norm() < 1e-3) away = Vector3d::UnitZ();
  away.z() = std::max(away.z(), away.head<2>().norm());
  away.normalize();
  hal::Pose clear = moved_to(now, now.translation() + t->actions.withdraw * away);
  if (!t->robot.arm.chain().inverse(clear, t->robot.arm.positions()).converged) {
    clear = moved_to(now, now.translation() + t->actions.withdraw * Vector3d::UnitZ());
  }
  co_return co_await MoveArm(self, t, clear, t->actions.short_move, kNoSchema);
}

Behavior Weigh(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  const double start_z = t->robot.arm.tool_pose().translation().z();
  auto slipped = [&] { return !holding(*t, obj); };
  // (Held up already — picked up before a "put it …" — it rises no more: it is weighed as it is.)
  const double risen = std::min(start_z + 0.05, t->actions.lift_height);
  while (!slipped() && t->robot.arm.tool_pose().translation().z() < risen) {
    co_await next_tick();
  }
  // The median load over 30 ticks: a fingertip reading's spike (a sensor fault) moves it little.
  std::array<double, 30> loads{};
  std::size_t samples = 0;
  for (; samples < loads.size() && !slipped(); ++samples) {
    loads[samples] = vertical_load(*t);
    co_await next_tick();
  }
  const auto middle = loads.begin() + static_cast<std::ptrdiff_t>(samples / 2);
  std::nth_element(loads.begin(), middle, loads.begin() + static_cast<std::ptrdiff_t>(samples));
  const double load = samples > 0 ? *middle : 0.0;
  const bool heavy = slipped() || load > t->actions.heavy_newtons;
  if (samples > 0) self.write(obj, kLoad, load);
  self.write(obj, kWeight, std::string(heavy ? "heavy" : "light"));
  co_return Outcome::success();
}

}  // namespace

void define_actions(Trisk& t, TriskStart&) {
  using K = ProcessKind;
  const std::vector<BindingSlot> object = {{"obj", SchemaType::Object}};
  const auto arm = [&](const char* name, std::vector<BindingSlot> slots,
                       Behavior (*fn)(ProcessRef, Trisk*)) {
    define(t,
           {.name = name,
            .kind = K::Action,
            .slots = std::move(slots),
            .resources = {"arm"},
            .on_resource_loss = OnResourceLoss::Fail},
           fn);
  };
  arm(kMoveTo, object, MoveTo);
  arm(kMoveToSide, object, MoveToSide);
  arm(kMoveAbove, object, MoveAbove);
  arm(kLiftUp, object, LiftUp);
  arm(kCarryTo, {{"obj", SchemaType::Object}, {"target", std::nullopt}}, CarryTo);
  arm(kCarryBack, object, CarryBack);
  arm(kPutDown, object, PutDown);
  arm(kLowerToRest, object, LowerToRest);
  arm(kTapDown, object, TapDown);
  arm(kMoveToPerson, {}, MoveToPerson);
  define(t,
         {.name = kRetractHome,
          .kind = K::Action,
          .resources = {"arm"},
          .on_resource_loss = OnResourceLoss::Suspend},
         RetractHome);
  arm(kAvoidCollision, {}, AvoidCollision);
  for (auto [name, fn] : {std::pair<const char*, TriskBehavior>{kCloseHand, CloseHand},
                          std::pair<const char*, TriskBehavior>{kOpenHand, OpenHand},
                          std::pair<const char*, TriskBehavior>{kSpreadForGrasp, SpreadForGrasp},
                          std::pair<const char*, TriskBehavior>{kPointFinger, PointFinger}}) {
    define(t,
           {.name = name,
            .kind = K::Action,
            .resources = {"hand"},
            .on_resource_loss = OnResourceLoss::Fail},
           fn);
  }
  for (auto [name, fn] : {std::pair<const char*, TriskBehavior>{kShapeForGrasp, ShapeForGrasp},
                          std::pair<const char*, TriskBehavior>{kLetGo, LetGo}}) {
    define(t,
           {.name = name,
            .kind = K::Action,
            .slots = object,
            .resources = {"hand"},
            .on_resource_loss = OnResourceLoss::Fail},
           fn);
  }
  define(t, {.name = kWeigh, .kind = K::Sensory, .slots = object}, Weigh);
}

}  // namespace osm::behaviors
