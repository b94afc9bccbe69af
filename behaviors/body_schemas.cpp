// thesis §3.3.3, §4.7.1 "Robot State Processes", §4.7.2 "Coordinate Transformation", §4.7.3: the
// body schemas — the arm, the hand, each fingertip, the neck and the camera. Each has a
// coordination process that writes the part's state to its history; the arm's
// coordinate-transformation process projects the arm's and hand's volumes into the camera image
// — the occlusion zone the visual trackers read.
#include <array>
#include <cmath>

#include "behaviors/class_names.hpp"
#include "behaviors/pose_value.hpp"
#include "behaviors/trisk.hpp"
#include "engine/core/awaitables.hpp"
#include "hal/camera_geometry.hpp"
#include "hal/collision_volumes.hpp"

namespace osm::behaviors {
namespace {

bool moved(const Vector& a, std::span<const double> b, double tolerance) {
  if (a.size() != b.size()) return true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::abs(a[i] - b[i]) > tolerance) return true;
  }
  return false;
}

// Writes `now` to the part's `field` when it differs from what was last written by more than
// `tolerance`. The buffers are reused: a still part costs no allocation.
void write_if_moved(ProcessRef self, Field<Vector> field, Vector& last, const Vector& now,
                    double tolerance) {
  if (!moved(last, now, tolerance)) return;
  self.write(self.binding(0), field, now);
  last = now;
}

// The arm's joint angles, written when one changes by more than 0.3°.
Behavior ArmCoordination(ProcessRef self, Trisk* t) {
  Vector last, now;
  for (;;) {
    const std::vector<double>& q = t->robot.arm.positions();
    now.assign(q.begin(), q.end());
    write_if_moved(self, kJoints, last, now, 5e-3);
    co_await next_tick();
  }
}

// The hand: its finger and spread angles (`joints`: finger 1, 2, 3, spread) and the tool's pose
// (`tool`, from the arm's forward kinematics).
Behavior HandCoordination(ProcessRef self, Trisk* t) {
  Vector last_joints, joints, last_tool, tool;
  for (;;) {
    joints.clear();
    for (int f = 0; f < 3; ++f) joints.push_back(t->robot.hand.finger(f));
    joints.push_back(t->robot.hand.spread_angle());
    write_if_moved(self, kJoints, last_joints, joints, 5e-3);
    to_value(t->robot.arm.tool_pose(), tool);
    write_if_moved(self, kTool, last_tool, tool, 1e-3);
    co_await next_tick();
  }
}

// One fingertip (its schema's label names it): `force` [N] and the contact point, whenever the
// force changes by 0.1 N or the contact moves by 2 mm.
Behavior FingerCoordination(ProcessRef self, Trisk* t) {
  const std::string& label = self.belief().schema(self.binding(0))->label;
  const int finger = label.back() - '1';
  Vector last, now;
  for (;;) {
    const hal::FingertipReading& r = t->robot.hand.fingertip(finger);
    now.assign({r.force.norm(), r.point.x(), r.point.y(), r.point.z()});
    if (!r.contact) now.resize(1);
    if (moved(last, now, last.size() == now.size() && now.size() > 1 ? 2e-3 : 0.1)) {
      self.write(self.binding(0), kTouch, now);
      last = now;
    }
    co_await next_tick();
  }
}

// The neck's pan and tilt.
Behavior NeckCoordination(ProcessRef self, Trisk* t) {
  Vector last, now;
  for (;;) {
    const std::vector<double>& q = t->robot.neck.positions();
    now.assign(q.begin(), q.end());
    write_if_moved(self, kAngles, last, now, 5e-3);
    co_await next_tick();
  }
}

// The camera's pose, written when it changes.
Behavior CameraCoordination(ProcessRef self, Trisk* t) {
  Vector last, now;
  for (;;) {
    to_value(t->robot.neck.tool_pose(), now);
    write_if_moved(self, kPose, last, now, 1e-4);
    co_await next_tick();
  }
}

// The arm's and hand's boxes projected into the image: per box the convex hull of its corners,
// written as [boxes, n1, u, v, …, n2, …] whenever the arm or the camera moves.
Behavior ArmProjection(ProcessRef self, Trisk* t) {
  hal::CollisionVolumes volumes(t->robot.model);  // posed by this process only
  Tick arm_seen = -1, hand_seen = -1, camera_seen = -1;
  std::vector<Eigen::Vector2d> corners;
  for (;;) {
    const Schema* arm = self.belief().schema(t->ids().arm_schema);
    const Schema* hand = self.belief().schema(t->ids().hand_schema);
    const Schema* camera = self.belief().schema(t->ids().camera_schema);
    const HistoryEntry* joints = arm ? arm->history.latest(kJoints) : nullptr;
    const HistoryEntry* fingers = hand ? hand->history.latest(kJoints) : nullptr;
    const HistoryEntry* pose = camera ? camera->history.latest(kPose) : nullptr;
    if (joints && fingers && pose &&
        (joints->tick != arm_seen || fingers->tick != hand_seen || pose->tick != camera_seen)) {
      arm_seen = joints->tick;
      hand_seen = fingers->tick;
      camera_seen = pose->tick;
      volumes.set_angles(t->arm_joints, *value_in(joints, kJoints));
      volumes.set_angles(t->hand_joints, *value_in(fingers, kJoints));
      const hal::Pose cam = pose_of(*value_in(pose, kPose));
      const hal::Intrinsics intr = t->robot.camera.intrinsics();
      Vector zone = {0};
      const Eigen::Isometry3d to_optical = hal::optical_from_link() * cam.inverse();
      for (const hal::PosedBox& box : volumes.boxes()) {
        if (*box.link == "torso") continue;  // below the camera, never over the table
        // The box's corners in the optical frame, clipped to the part in front of the camera
        // (the upper arm passes beside the camera and can be half behind it): the corners in
        // front and where the edges cross the near plane.
        std::array<Eigen::Vector3d, 8> c;
        for (int k = 0; k < 8; ++k) {
          c[k] = to_optical * (box.pose * Eigen::Vector3d((k & 1 ? 0.5 : -0.5) * box.size.x(),
                                                          (k & 2 ? 0.5 : -0.5) * box.size.y(),
                                                          (k & 4 ? 0.5 : -0.5) * box.size.z()));
        }
        corners.clear();
        constexpr double kNear = 0.02;  // m
        for (int k = 0; k < 8; ++k) {
          if (c[k].z() >= kNear) corners.push_back(hal::pixel_of(intr, c[k]));
          for (int bit = 1; bit < 8; bit <<= 1) {
            const int j = k | bit;
            if (j == k || (c[k].z() >= kNear) == (c[j].z() >= kNear)) continue;
            const double f = (kNear - c[k].z()) / (c[j].z() - c[k].z());
            corners.push_back(hal::pixel_of(intr, c[k] + f * (c[j] - c[k])));
          }
        }
        if (corners.size() < 3) continue;  // wholly behind the camera
        const std::vector<Eigen::Vector2d> hull = vision::convex_hull(corners);
        zone[0] += 1;
        zone.push_back(static_cast<double>(hull.size()));
        for (const Eigen::Vector2d& p : hull) zone.insert(zone.end(), {p.x(), p.y()});
      }
      self.write(self.binding(0), kImageZone, std::move(zone));
    }
    co_await next_tick();
  }
}

}  // namespace

void define_body_schemas(Trisk& t, TriskStart&) {
  using K = ProcessKind;
  const auto coordination = [&](const char* name, Behavior (*fn)(ProcessRef, Trisk*)) {
    define(t, {.name = name, .kind = K::Coordination, .slots = {{"body", SchemaType::Body}}}, fn);
  };
  coordination(kArmCoordination, ArmCoordination);
  coordination(kHandCoordination, HandCoordination);
  coordination(kFingerCoordination, FingerCoordination);
  coordination(kNeckCoordination, NeckCoordination);
  coordination(kCameraCoordination, CameraCoordination);
  define(t, {.name = kArmProjection, .kind = K::Translation, .slots = {{"body", SchemaType::Body}}},
         ArmProjection);
}

}  // namespace osm::behaviors
