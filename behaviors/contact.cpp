// thesis §4.7.1 "Contact and collision", "Touch-Tracking Processes": the always-on unbound
// processes that watch the arm and hand for contact.
//
//  - LocationCollision: the arm's and hand's collision volumes (FCL) against the table, the
//    equipment and the robot itself; a new contact writes `collision` = the point between them.
//  - TorqueCollision: a joint torque residual over `torque_collision` (N·m); the contact point is
//    taken to be the wrist (most such collisions are the arm moving down onto something). For
//    `stop_settle` after a move is stopped short (cancelled, "stop") the residual is the arm's
//    own braking and is not taken for a collision.
//  - TouchContact: a fingertip force over `touch_contact` writes `contact` = the point; one over
//    the `touch_collision` parameter (a reaction-control process may change it, §3.4.7) while
//    the hand holds nothing writes `collision`. A contact on the inside of a fingertip writes
//    `inside_contact` too (a person handing the robot something).
//  - GraspDetection: fingertips 1 or 2 and the opposing fingertip 3 in contact, pressing inwards,
//    for three ticks is a grasp; it ends when that pattern has been gone for five. It is the one
//    writer of the grasp (Trisk::grasp). Its object is the one a running Grasp fragment is bound
//    to; a grasp with no such target starts a provisional touch tracker (touch_tracking.cpp),
//    whose object the grasp's becomes once it has bound itself to a new schema. When the
//    object's coordination writes `not_in_hand` (vision sees it far from the hand, §4.8), the
//    grasp is detached from it and a provisional tracker starts again.
// Each writes only when something begins, so a history holds events, not samples.
#include <cmath>

#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/trisk.hpp"
#include "engine/core/awaitables.hpp"
#include "hal/collision_volumes.hpp"

namespace osm::behaviors {
namespace {

Behavior LocationCollision(ProcessRef self, Trisk* t) {
  hal::CollisionVolumes volumes(t->robot.model);  // posed by this process only
  std::array<double, 4> fingers{};
  bool touching = false;
  for (;;) {
    volumes.set_angles(t->arm_joints, t->robot.arm.positions());
    for (int f = 0; f < 3; ++f) fingers[static_cast<std::size_t>(f)] = t->robot.hand.finger(f);
    fingers[3] = t->robot.hand.spread_angle();
    volumes.set_angles(t->hand_joints, fingers);
    const std::span<const hal::VolumeContact> contacts = volumes.check(t->actions.volume_margin);
    if (!contacts.empty() && !touching) {
      self.write_own(kCollision, point_value(contacts.front().point));
      self.write_own(kCollisionWith, *contacts.front().other);
    }
    touching = !contacts.empty();
    co_await next_tick();
  }
}

Behavior TorqueCollision(ProcessRef self, Trisk* t) {
  const SimTime tick = self.engine().tick_period();
  bool over = false;
  std::uint64_t was_running = 0;  // the command running at the last tick (0: none)
  Tick stopped = -1;              // when a command was stopped mid-move
  for (;;) {
    const hal::CommandState& c = t->robot.arm.command();
    if (was_running != 0 && c.id == was_running && c.failed()) stopped = self.now();
    was_running = c.running() ? c.id : 0;
    double worst = 0;
    for (double r : t->robot.arm.torque_residuals()) worst = std::max(worst, std::abs(r));
    // A move stopped short brakes the arm harder than any trajectory: the torque that takes is
    // the arm's own, not a collision's, for `stop_settle` after.
    const bool settling = stopped >= 0 && (self.now() - stopped) * tick < t->actions.stop_settle;
    const bool now_over = worst > t->actions.torque_collision && !settling;
    if (now_over && !over) {
      const hal::Pose tool = t->robot.arm.tool_pose();
      // The wrist: the tool frame is 0.15 m beyond it along the approach axis.
      self.write_own(kCollision, point_value(tool * Eigen::Vector3d(0, 0, -0.15)));
      self.write_own(kResidual, worst);
    }
    over = now_over;
    co_await next_tick();
  }
}

// Whether fingertip `f`'s force presses it outwards from the hand's axis: something is between
// the fingers.
bool inside(const Trisk& t, int f) {
  const hal::FingertipReading& r = t.robot.hand.fingertip(f);
  const hal::Pose tool = t.robot.arm.tool_pose();
  const Eigen::Vector3d axis = tool.linear().col(2);
  Eigen::Vector3d out = r.point - tool.translation();
  out -= out.dot(axis) * axis;
  return out.norm() > 1e-4 && r.force.dot(out) > 0;  // the finger is pushed back outwards
}

Behavior TouchContact(ProcessRef self, Trisk* t) {
  std::array<bool, 3> touching{}, colliding{};
  for (;;) {
    const double collision =
        self.engine().parameters().get(kTouchCollision, t->actions.touch_collision);
    for (int f = 0; f < 3; ++f) {
      const std::size_t i = static_cast<std::size_t>(f);
      const hal::FingertipReading& r = t->robot.hand.fingertip(f);
      const double force = r.contact ? r.force.norm() : 0.0;
      const bool touch = force > t->actions.touch_contact;
      const bool hit = force > collision && !t->grasp().holding;
      if (touch && !touching[i]) {
        self.write_own(kContact, point_value(r.point));
        if (inside(*t, f)) self.write_own(kInsideContact, point_value(r.point));
      }
      if (hit && !colliding[i]) self.write_own(kCollision, point_value(r.point));
      touching[i] = touch;
      colliding[i] = hit;
    }
    co_await next_tick();
  }
}

// The object a running fragment that grasps its object is bound to (a targeted grasp), if any.
SchemaId grasp_target(const Engine& engine) {
  for (const auto& [id, schema] : engine.belief().schemas()) {
    if (schema.type != SchemaType::Object) continue;
    for (ProcessId pid : schema.processes) {
      const Process* p = engine.process(pid);
      if (p && !p->finished() && p->cls->kind == ProcessKind::PlanFragment &&
          p->cls->has_trait(kGraspsItsObject)) {
        return id;
      }
    }
  }
  return kNoSchema;
}

// Whether the coordination of the grasp's object found since the grasp began that the hand holds
// something else.
bool not_in_hand(const BeliefContext& b, const Trisk::Grasp& g) {
  const Schema* s = b.schema(g.target);
  const HistoryEntry* e = s ? s->history.latest(kNotInHand) : nullptr;
  return e && e->tick >= g.since;
}

Behavior GraspDetection(ProcessRef self, Trisk* t) {
  int pattern = 0, gone = 0;           // consecutive ticks with, and without, the grasp pattern
  ProcessId provisional = kNoProcess;  // the provisional touch tracker of this grasp
  Trisk::Grasp& g = t->grasp_to_write(self);
  for (;;) {
    const hal::Hand& hand = t->robot.hand;
    auto pressing = [&](int f) {
      return hand.fingertip(f).contact && hand.fingertip(f).force.norm() > t->actions.touch_contact;
    };
    // Finger 3 and finger `f` squeeze something between them: each is pushed back away from the
    // other (not outwards from the hand's axis: an object gripped off-centre puts one contact
    // on the far side of it).
    auto opposed = [&](int f) {
      if (!pressing(2) || !pressing(f)) return false;
      const Eigen::Vector3d apart = hand.fingertip(2).point - hand.fingertip(f).point;
      return hand.fingertip(2).force.dot(apart) > 0 && hand.fingertip(f).force.dot(apart) < 0;
    };
    const bool now = opposed(0) || opposed(1);
    pattern = now ? pattern + 1 : 0;
    gone = now ? 0 : gone + 1;
    if (pattern >= 3) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int n = 0;
      for (int f = 0; f < 3; ++f) {
        if (pressing(f)) sum += hand.fingertip(f).point, ++n;
      }
      g.point = sum / n;
      if (!g.holding) {
        g.holding = true;
        g.since = self.now();
        g.tool_at = t->robot.arm.tool_pose().translation();
        g.target = grasp_target(self.engine());
        self.write_own(kGrasping, true);
        self.write_own(kGraspPoint, point_value(g.point));
        if (g.target == kNoSchema)
          provisional = self.engine().instantiate(kProvisionalTouchTracker, {kNoSchema});
      } else if (g.target != kNoSchema && not_in_hand(self.belief(), g)) {
        g.target = kNoSchema;
        g.detached = true;
        provisional = self.engine().instantiate(kProvisionalTouchTracker, {kNoSchema});
      } else if (g.target == kNoSchema) {
        const Process* p = self.engine().process(provisional);
        if (p && !p->bindings.empty()) g.target = p->bindings.front();
      }
    } else if (gone >= 5 && g.holding) {
      g = {};
      provisional = kNoProcess;
      self.write_own(kGrasping, false);
    }
    co_await next_tick();
  }
}

}  // namespace

void define_contact(Trisk& t, TriskStart&) {
  for (auto [name, fn] :
       {std::pair<const char*, TriskBehavior>{kLocationCollision, LocationCollision},
        std::pair<const char*, TriskBehavior>{kTorqueCollision, TorqueCollision},
        std::pair<const char*, TriskBehavior>{kTouchContact, TouchContact},
        std::pair<const char*, TriskBehavior>{kGraspDetection, GraspDetection}}) {
    define(t, {.name = name, .kind = ProcessKind::Sensory}, fn);
  }
}

}  // namespace osm::behaviors
