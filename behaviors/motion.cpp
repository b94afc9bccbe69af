// thesis §4.7.1 "Object-Directed Actions" — the arm's and hand's motions the actions share; see
// motion.hpp.
#include "behaviors/motion.hpp"

#include <algorithm>
#include <cmath>

#include "behaviors/belief_read.hpp"
#include "behaviors/hand_clearance.hpp"
#include "engine/core/awaitables.hpp"

namespace osm::behaviors {

using Eigen::Vector3d;

bool holding(const Trisk& t, SchemaId obj) { return t.grasp().holding && t.grasp().target == obj; }

double vertical_load(const Trisk& t) {
  double up = 0;
  for (int f = 0; f < 3; ++f) up += t.robot.hand.fingertip(f).force.z();
  return std::abs(up);
}

Behavior AwaitArmReadings(ProcessRef self, Trisk* t) {
  for (SimTime waited = 0; !t->robot.arm.sensing() && waited < t->actions.reading_wait;
       waited += self.engine().tick_period()) {
    co_await next_tick();
  }
  co_return Outcome::success();
}

SimTime paced(ProcessRef self, SimTime duration) {
  const double scale = self.engine().parameters().get(kMoveTimeScale, 1.0);
  return static_cast<SimTime>(static_cast<double>(duration) * scale);
}

Behavior MoveArm(ProcessRef self, Trisk* t, hal::Pose target, SimTime duration, SchemaId held,
                 const StopWhen* stop) {
  co_await AwaitArmReadings(self, t);
  const hal::CommandState& c = t->robot.arm.move_to(target, paced(self, duration));
  const StopArmOnExit guard{t->robot.arm, c.id};
  while (c.running()) {
    if (held != kNoSchema && !holding(*t, held)) {
      t->robot.arm.stop("slipped");
      co_return Outcome::failure(t->grasp().holding ? "the hand holds something else"
                                                    : "it slipped out of the hand");
    }
    if (stop && (*stop)()) {
      t->robot.arm.stop("stopped short");
      co_return Outcome::success();
    }
    co_await next_tick();
  }
  if (!c.done()) co_return Outcome::failure("the arm did not get there: " + c.reason);
  co_return Outcome::success();
}

Behavior MoveStraight(ProcessRef self, Trisk* t, hal::Pose target, SimTime duration, SchemaId held,
                      const StopWhen* stop) {
  const hal::Pose from = t->robot.arm.tool_pose();
  const Vector3d delta = target.translation() - from.translation();
  const int steps =
      std::max(1, static_cast<int>(std::ceil(delta.norm() / t->actions.straight_step)));
  for (int i = 1; i <= steps; ++i) {
    hal::Pose via = target;
    via.translation() = from.translation() + delta * (static_cast<double>(i) / steps);
    const Outcome moved = co_await MoveArm(self, t, via, duration / steps, held, stop);
    if (!moved.ok()) co_return moved;
    if (stop && (*stop)()) break;
  }
  co_return Outcome::success();
}

hal::Pose moved_to(const hal::Pose& from, const Vector3d& to) {
  hal::Pose p = from;
  p.translation() = to;
  return p;
}

double yaw_of(const hal::Pose& p) { return std::atan2(p.linear()(1, 0), p.linear()(0, 0)); }

double hanging_load(const Trisk& t) {
  double down = 0;
  for (int f = 0; f < 3; ++f) down -= t.robot.hand.fingertip(f).force.z();
  return down;
}

double clear_height(const Trisk& t, const BeliefContext& b, const Vector3d& from,
                    const Vector3d& to, SchemaId carried, double floor) {
  const ActionConfig& a = t.actions;
  // How far below the tool the hand reaches: what it carries, or its lowest fingertip.
  double hang = 0;
  if (carried != kNoSchema) {
    hang = t.grasp().tool_at.z() - support_of(b, carried);
  } else {
    for (int f = 0; f < 3; ++f)
      hang = std::max(hang, fingertip_at(t, t.robot.hand.finger(f)).beyond);
  }
  const Eigen::Vector2d p = from.head<2>(), way = to.head<2>() - p;
  double height = floor;
  for (const auto& [id, s] : b.schemas()) {
    if (s.type != SchemaType::Object || id == carried) continue;
    const auto at = point_of(s.history.value(kLocation));
    if (!at) continue;
    const double along =
        way.squaredNorm() > 1e-12
            ? std::clamp((at->head<2>() - p).dot(way) / way.squaredNorm(), 0.0, 1.0)
            : 0.0;
    const double off = (at->head<2>() - (p + along * way)).norm();
    const double width = number_of(b, id, kVisualWidth).value_or(0.05);
    if (off > width / 2 + a.clear_reach) continue;
    const double top = 2 * at->z() - support_of(b, id);
    height = std::max(height, top + hang + a.clear_margin);
  }
  return height;
}

Behavior Reach(ProcessRef self, Trisk* t, Vector3d to, double yaw, SchemaId held) {
  const ActionConfig& a = t->actions;
  const Vector3d at = t->robot.arm.tool_pose().translation();
  const bool near = (at - to).head<2>().norm() < a.at_object;
  if (!near) {
    const double high = clear_height(*t, self.belief(), at, to, held, a.approach_height);
    if (at.z() < high - 0.03) {
      const hal::Pose up = moved_to(t->robot.arm.tool_pose(), {at.x(), at.y(), high});
      const Outcome rose = co_await MoveArm(self, t, up, a.short_move, held);
      if (!rose.ok()) co_return rose;
    }
    const hal::Pose over = hal::from_above({to.x(), to.y(), std::max(to.z(), high)}, yaw);
    const Outcome across = co_await MoveArm(self, t, over, a.move_time, held);
    if (!across.ok()) co_return across;
  }
  const hal::Pose there = hal::from_above(to, yaw);
  co_return co_await MoveArm(self, t, there, a.short_move, held);
}

Behavior LookAgain(ProcessRef self, Trisk* t, Tick since) {
  const SchemaId obj = self.binding(0);
  for (SimTime waited = 0; waited < t->actions.look_again; waited += self.engine().tick_period()) {
    const Schema* s = self.belief().schema(obj);
    const HistoryEntry* seen = s ? s->history.latest(kVisualLocation) : nullptr;
    if (seen && seen->tick > since) break;
    co_await next_tick();
  }
  co_return Outcome::success();
}

bool any_contact(const Trisk& t) {
  for (int f = 0; f < 3; ++f) {
    if (t.robot.hand.fingertip(f).force.norm() > t.actions.touch_contact) return true;
  }
  return false;
}

Behavior RetractHome(ProcessRef self, Trisk* t) {
  for (;;) {
    const hal::Pose now = t->robot.arm.tool_pose();
    const Vector3d at = now.translation();
    // Up first, over what is under the hand (a pile it has just put something on).
    const double high =
        clear_height(*t, self.belief(), at, at, kNoSchema, t->actions.approach_height);
    if (at.z() < high - 0.03 && at.x() > 0.2) {
      const hal::Pose up = moved_to(now, {at.x(), at.y(), high});
      const Outcome rose = co_await MoveArm(self, t, up, t->actions.short_move, kNoSchema);
      if (!rose.ok()) co_return rose;
    }
    co_await AwaitArmReadings(self, t);
    const hal::CommandState& c = t->robot.arm.move_joints(
        std::vector<double>(hal::kArmHome.begin(), hal::kArmHome.end()), seconds(2));
    const std::uint64_t mine = c.id;
    const StopArmOnExit guard{t->robot.arm, mine};
    while (c.id == mine && c.running()) co_await next_tick();
    if (c.id != mine) continue;  // another process moved the arm meanwhile: from where it is now
    if (!c.done()) co_return Outcome::failure("the arm did not get home: " + c.reason);
    co_return Outcome::success();
  }
}

Behavior AwaitHand(const hal::CommandState& c) {
  while (c.running()) co_await next_tick();
  if (!c.done()) co_return Outcome::failure(c.reason);
  co_return Outcome::success();
}

double seen_width(const BeliefContext& b, SchemaId obj) {
  return number_of(b, obj, kVisualLength).value_or(number_of(b, obj, kVisualWidth).value_or(0.08));
}
}  // namespace osm::behaviors
