// thesis §4.7.1 "Object-Directed Actions", §4.9: acts on an object that leave it on the table —
// pushing it along the table and turning it about the vertical — each checked by looking once
// the hand is out of the camera's view (§4.7.2: the object's visual_location, visual_yaw).
//
//  LocateAlong(place, obj)  a sensory process: the place (a location schema labelled left, right,
//                       forward or back, places.cpp's directions) `push_distance` (the engine
//                       parameter; unset, ActionConfig's) from where the object is seen now
//  PushFinger           the hand shaped to push: fingers 1 and 2 curled in, finger 3 straight,
//                       a paddle beside the approach axis
//  PushTo(obj, place)   the paddle down behind the object on the side away from the place —
//                       `push_standoff` behind its middle, in the middle of the gap to a
//                       neighbour behind it that is nearer, or up to `push_aside` to one side
//                       where a neighbour leaves no room (the hand's volumes against the
//                       neighbours believed, FCL) — stopping if it meets anything on the way
//                       down; along the table towards the place (stopping above `push_force`),
//                       back off and up; home, look: done within `push_tolerance` of the place,
//                       else pushed again from where it is seen (`push_attempts` in all). Never
//                       lifted. Fails "it is out of my reach", "there is no room for my finger
//                       behind it", "I can't push it that far". Where it rested is written as
//                       its `moved_from` ("now put it back")
//  AimTurn(obj)         a sensory process: refuses a round object ("a circle looks the same
//                       however it is turned"); writes the visual_yaw a turn by the engine
//                       parameter `turn_angle` is to leave it at as its `turn_goal`
//  TurnHeld(obj)        the held object raised `turn_raise`, the wrist turned by `turn_angle` in
//                       steps (the other way round when the straight way is out of the wrist's
//                       reach), put down where it was
//  SeeTurned(obj)       a sensory process: once the object is seen again, its visual_yaw within
//                       `turn_tolerance` of its turn_goal, modulo 90° (a square looks the same
//                       every quarter turn)
//
// Fragments:
//   Push(obj, place)  [LocateAlong(place, obj)] [HandEmpty] [PushFinger] [PushTo(obj, place)]
//   Turn(obj)         [AimTurn(obj)] [IsGrasping(obj)] [IsGrasping(obj), TurnHeld(obj)]
//                     [LetGo(obj)] [RetractHome] [SeeTurned(obj)]
#include <algorithm>
#include <cmath>

#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/hand_clearance.hpp"
#include "behaviors/motion.hpp"
#include "behaviors/trisk.hpp"
#include "engine/core/awaitables.hpp"

namespace osm::behaviors {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

Behavior LocateAlong(ProcessRef self, Trisk* t) {
  const SchemaId place = self.binding(0), obj = self.binding(1);
  const std::string& label = self.belief().schema(place)->label;
  const std::optional<Vector2d> dir = place_direction(label);
  if (!dir || dir->norm() < 0.5) co_return Outcome::failure("no such direction: " + label);
  const double d = self.engine().parameters().get(kPushDistance, t->actions.push_distance);
  if (!std::isfinite(d) || d <= 0) co_return Outcome::failure("no distance to push it");
  for (;;) {
    if (const auto at = location_of(self.belief(), obj)) {
      const Vector2d spot = at->head<2>() + d * *dir;
      self.write(place, kLocation, Vector{spot.x(), spot.y(), at->z()});
      co_return Outcome::success();
    }
    co_await next_tick();
  }
}

Behavior PushFinger(ProcessRef, Trisk* t) {
  co_return co_await AwaitHand(t->robot.hand.point(t->actions.push_finger));
}

// How far the object reaches back from its centre against `dir`, within the strip of the table
// `aside` ± `half` across `dir` (where the paddle meets it): a block by its top as vision saw it
// (a square whose corner points back reaches furthest at the corner), anything else as a disc of
// its width.
double reach_back(const BeliefContext& b, SchemaId obj, const Vector2d& dir, double aside,
                  double half) {
  const Vector2d across(-dir.y(), dir.x());
  const double width = number_of(b, obj, kVisualWidth).value_or(0.05);
  const Schema* s = b.schema(obj);
  const std::string* shape = s ? s->history.value(kShape) : nullptr;
  const auto yaw = number_of(b, obj, kVisualYaw);
  if (!shape || *shape != "block" || !yaw) {
    const double r = width / 2, nearest = std::max(0.0, std::abs(aside) - half);
    return nearest >= r ? 0.0 : std::sqrt(r * r - nearest * nearest);
  }
  // The top's outline (a square of its longer side), in (back, across) coordinates, clipped to
  // the strip; the furthest back of what is left.
  const double h = number_of(b, obj, kVisualLength).value_or(width) / 2;
  const Vector2d e1(std::cos(*yaw), std::sin(*yaw)), e2(-e1.y(), e1.x());
  std::vector<Vector2d> outline;
  for (const auto& [i, j] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
    const Vector2d p = h * (i * e1 + j * e2);
    outline.emplace_back(-p.dot(dir), p.dot(across));
  }
  for (const double sign : {1.0, -1.0}) {  // keep sign * (across - aside) <= half
    std::vector<Vector2d> kept;
    for (std::size_t k = 0; k < outline.size(); ++k) {
      const Vector2d& p = outline[k];
      const Vector2d& q = outline[(k + 1) % outline.size()];
      const double fp = sign * (p.y() - aside) - half, fq = sign * (q.y() - aside) - half;
      if (fp <= 0) kept.push_back(p);
      if ((fp < 0) != (fq < 0) && fp != fq) kept.push_back(p + (q - p) * (fp / (fp - fq)));
    }
    outline = std::move(kept);
  }
  double furthest = 0;
  for (const Vector2d& p : outline) furthest = std::max(furthest, p.x());
  return furthest;
}

// The hand's joints while it pushes (hal::Hand::point(push_finger)).
std::array<double, 4> push_hand(const Trisk& t) {
  const hal::HandConfig& hand = t.robot.hand.config();
  return {hand.closed_angle, hand.closed_angle, t.actions.push_finger, 0.0};
}

// Once the hand is out of the camera's view: home, then a fresh look at the object.
Behavior LookFromHome(ProcessRef self, Trisk* t) {
  const Outcome home = co_await RetractHome(self, t);
  if (!home.ok()) co_return home;
  co_await LookAgain(self, t, self.now());
  co_return Outcome::success();
}

// One push of the object from where it is believed to be towards the place: the paddle down
// behind it (stopping if it meets anything on the way down), along the table, back and up.
// Fails when the hand cannot reach or has no room there; a push that met something on the way
// down, or pressed harder than `push_force`, ends early and is looked at like any other.
Behavior PushOnce(ProcessRef self, Trisk* t, Vector3d at, Vector2d to) {
  const ActionConfig& a = t->actions;
  const SchemaId obj = self.binding(0);
  const BeliefContext& b = self.belief();
  const Fingertip tip = fingertip_at(*t, a.push_finger);
  const Vector2d way = to - at.head<2>();
  const Vector2d dir = way.normalized();
  const Vector3d along(dir.x(), dir.y(), 0);
  // The paddle (tool x along the push: finger 3 ahead of the hand) its standoff behind the
  // object's middle — where a neighbour behind is nearer than that, in the middle of the gap
  // between them; where that leaves it less than `push_clearance`, up to `push_aside` to either
  // side of the middle. (The object itself is the standoff away: by where the paddle is put, not
  // by its volume.)
  const Vector3d side(-dir.y(), dir.x(), 0);
  const std::vector<hal::Obstacle> around = neighbours(b, obj, at);
  hal::CollisionVolumes volumes(t->robot.model);
  const auto paddle_at = [&](double aside, double standoff) {
    const double behind = reach_back(b, obj, dir, aside, tip.wide / 2) + standoff + tip.ahead;
    const Vector3d paddle = Vector3d(at.x(), at.y(), support_of(b, obj) + a.push_height) -
                            behind * along + aside * side;
    hal::Pose pose = hal::from_above(Vector3d::Zero(), std::atan2(dir.y(), dir.x()));
    pose.translation() =
        paddle - pose.linear() * Vector3d(tip.across.x(), tip.across.y(), tip.beyond);
    const std::array<hal::Pose, 1> poses = {pose};
    return roomiest(*t, volumes, around, poses, push_hand(*t));
  };
  std::optional<hal::Pose> start;
  double standoff = a.push_standoff;  // the gap the paddle starts behind the object
  bool reached = false;
  for (const double share : {0.0, 1.0 / 3, -1.0 / 3, 2.0 / 3, -2.0 / 3, 1.0, -1.0}) {
    const double aside = share * a.push_aside;
    standoff = a.push_standoff;
    auto aim = paddle_at(aside, standoff);
    reached = reached || aim;
    if (aim && aim->clearance < a.push_standoff) {
      standoff = (a.push_standoff + aim->clearance) / 2;
      aim = paddle_at(aside, standoff);
    }
    if (aim && aim->clearance >= a.push_clearance) {
      start = aim->tool;
      break;
    }
  }
  if (!reached) co_return Outcome::failure("it is out of my reach");
  if (!start) co_return Outcome::failure("there is no room for my finger behind it");
  const hal::Pose end =
      moved_to(*start, start->translation() + (a.push_standoff + way.norm()) * along);
  if (!t->robot.arm.chain().inverse(end, t->robot.arm.positions()).converged) {
    co_return Outcome::failure("it is out of my reach");
  }
  const Vector3d over(start->translation().x(), start->translation().y(), a.approach_height);
  const Outcome above = co_await Reach(self, t, over, yaw_of(*start), kNoSchema);
  if (!above.ok()) co_return above;
  const StopWhen met = [t] { return any_contact(*t); };
  const Outcome down = co_await MoveStraight(self, t, *start, a.short_move, kNoSchema, &met);
  if (!down.ok()) co_return down;
  const bool landed = !met();
  if (landed) {
    const StopWhen stuck = [t] {
      return t->robot.hand.fingertip(kPointingFinger).force.norm() > t->actions.push_force;
    };
    const Outcome pushed = co_await MoveStraight(self, t, end, a.move_time, kNoSchema, &stuck);
    if (!pushed.ok()) co_return pushed;
    // Where the paddle left it (as far as the paddle went past the gap, at most the way asked):
    // its tracker looks for it there, not where it was (visual_tracking.cpp).
    const double went = (t->robot.arm.tool_pose().translation() - start->translation()).dot(along);
    const Vector2d left = at.head<2>() + std::clamp(went - standoff, 0.0, way.norm()) * dir;
    self.write(obj, kPushedTo, point_value(Vector3d(left.x(), left.y(), at.z())));
  }
  // Away: back off the object after a push (not after meeting something on the way down: the
  // neighbour is behind), then straight up.
  const hal::Pose now = t->robot.arm.tool_pose();
  Vector3d away = now.translation();
  if (landed) {
    away -= a.push_back * along;
    const Outcome off = co_await MoveArm(self, t, moved_to(now, away), a.short_move, kNoSchema);
    if (!off.ok()) co_return off;
  }
  away.z() = a.approach_height;
  co_return co_await MoveStraight(self, t, moved_to(now, away), a.short_move, kNoSchema);
}

Behavior PushTo(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0), place = self.binding(1);
  const ActionConfig& a = t->actions;
  for (int pushes = 0;; ++pushes) {
    const auto at = location_of(self.belief(), obj);
    const auto goal = location_of(self.belief(), place);
    if (!at || !goal) co_return Outcome::failure("the object has no location");
    const Vector2d to = goal->head<2>();
    if ((to - at->head<2>()).norm() <= a.push_tolerance) co_return Outcome::success();
    if (pushes == a.push_attempts) co_return Outcome::failure("I can't push it that far");
    if (pushes == 0) self.write(obj, kMovedFrom, point_value(*at));  // "now put it back"
    const Outcome pushed = co_await PushOnce(self, t, *at, to);
    if (!pushed.ok()) co_return pushed;
    const Outcome looked = co_await LookFromHome(self, t);
    if (!looked.ok()) co_return looked;
  }
}

bool round_shape(const BeliefContext& b, SchemaId obj) {
  const Schema* s = b.schema(obj);
  const std::string* shape = s ? s->history.value(kShape) : nullptr;
  return shape && (*shape == "cylinder" || *shape == "ball");
}

Behavior AimTurn(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  if (round_shape(self.belief(), obj)) {
    co_return Outcome::failure("a circle looks the same however it is turned");
  }
  const double angle = self.engine().parameters().get(kTurnAngle, t->actions.turn_angle);
  if (!std::isfinite(angle)) co_return Outcome::failure("no angle to turn it by");
  for (;;) {
    if (const auto yaw = number_of(self.belief(), obj, kVisualYaw)) {
      self.write(obj, kTurnGoal, std::remainder(*yaw + angle, M_PI / 2));
      co_return Outcome::success();
    }
    co_await next_tick();
  }
}

// The tool poses of a turn by `angle` about the vertical through the tool, in steps of at most
// `turn_step`, if the arm reaches every one of them from the one before (its joints within their
// limits all the way), else none.
std::optional<std::vector<hal::Pose>> turn_steps(const Trisk& t, double angle) {
  const hal::Pose from = t.robot.arm.tool_pose();
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(angle) / t.actions.turn_step)));
  std::vector<hal::Pose> out;
  std::vector<double> q = t.robot.arm.positions();
  for (int i = 1; i <= steps; ++i) {
    hal::Pose via = from;
    via.linear() =
        Eigen::AngleAxisd(angle * i / steps, Vector3d::UnitZ()).toRotationMatrix() * from.linear();
    const hal::IkResult ik = t.robot.arm.chain().inverse(via, q);
    if (!ik.converged) return std::nullopt;
    q = ik.q;
    out.push_back(via);
  }
  return out;
}

Behavior TurnHeld(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  const ActionConfig& a = t->actions;
  if (!holding(*t, obj)) co_return Outcome::failure("the hand does not hold it");
  const double angle = self.engine().parameters().get(kTurnAngle, a.turn_angle);
  const hal::Pose grasped = t->robot.arm.tool_pose();
  const Vector3d at = grasped.translation();
  const Outcome raised = co_await MoveStraight(
      self, t, moved_to(grasped, at + Vector3d(0, 0, a.turn_raise)), a.short_move, obj);
  if (!raised.ok()) co_return raised;
  // The straight way, or the other way round to the same orientation.
  auto steps = turn_steps(*t, angle);
  if (!steps) steps = turn_steps(*t, angle - std::copysign(2 * M_PI, angle));
  if (!steps) co_return Outcome::failure("my wrist does not turn so far");
  for (const hal::Pose& via : *steps) {
    const Outcome turned = co_await MoveArm(self, t, via, a.short_move, obj);
    if (!turned.ok()) co_return turned;
  }
  const hal::Pose now = t->robot.arm.tool_pose();
  co_return co_await MoveStraight(self, t, moved_to(now, at + Vector3d(0, 0, 0.005)), a.short_move,
                                  obj);
}

Behavior SeeTurned(ProcessRef self, Trisk* t) {
  const SchemaId obj = self.binding(0);
  const Tick since = self.now();
  co_await LookAgain(self, t, since);
  const Schema* s = self.belief().schema(obj);
  const HistoryEntry* seen = s ? s->history.latest(kVisualYaw) : nullptr;
  const auto goal = number_of(self.belief(), obj, kTurnGoal);
  if (seen == nullptr || seen->tick <= since || !goal) {
    co_return Outcome::failure("I can't see how it is turned");
  }
  const double off = std::remainder(*value_in(seen, kVisualYaw) - *goal, M_PI / 2);
  if (std::abs(off) > t->actions.turn_tolerance) {
    co_return Outcome::failure("it did not turn as far as my hand");
  }
  co_return Outcome::success();
}

}  // namespace

void define_manipulation(Trisk& t, TriskStart& start) {
  if (start.planning == nullptr) return;  // the acts are planned to
  Planning& planning = *start.planning;
  using K = ProcessKind;
  const BindingSlot obj{"obj", SchemaType::Object}, place{"place", SchemaType::Location};
  define(t, {.name = kLocateAlong, .kind = K::Sensory, .slots = {place, obj}}, LocateAlong);
  define(t,
         {.name = kPushFinger,
          .kind = K::Action,
          .resources = {"hand"},
          .on_resource_loss = OnResourceLoss::Fail},
         PushFinger);
  for (auto [name, fn, slots] : {std::tuple<const char*, TriskBehavior, std::vector<BindingSlot>>{
                                     kPushTo, PushTo, {obj, place}},
                                 std::tuple<const char*, TriskBehavior, std::vector<BindingSlot>>{
                                     kTurnHeld, TurnHeld, {obj}}}) {
    define(t,
           {.name = name,
            .kind = K::Action,
            .slots = slots,
            .resources = {"arm"},
            .on_resource_loss = OnResourceLoss::Fail},
           fn);
  }
  define(t, {.name = kAimTurn, .kind = K::Sensory, .slots = {obj}}, AimTurn);
  define(t, {.name = kSeeTurned, .kind = K::Sensory, .slots = {obj}}, SeeTurned);
  const std::vector<std::string> o = {"obj"};
  planning.define(PlanFragmentClass{.name = kPush,
                                    .slots = {obj, place},
                                    .steps = {{{kLocateAlong, {"place", "obj"}}},
                                              {{kHandEmpty, {}}},
                                              {{kPushFinger, {}}},
                                              {{kPushTo, {"obj", "place"}}}}});
  planning.define(PlanFragmentClass{.name = kTurn,
                                    .slots = {obj},
                                    .steps = {{{kAimTurn, o}},
                                              {{kIsGrasping, o}},
                                              {{kIsGrasping, o}, {kTurnHeld, o}},
                                              {{kLetGo, o}},
                                              {{kRetractHome, {}}},
                                              {{kSeeTurned, o}}}});
}

}  // namespace osm::behaviors
