// thesis §4.7.1 "Robot State Processes", §4.7.2 "Coordinate Transformation", §4.7.3: the body
// schemas of the arm (with the hand) and of the camera. Each has a coordination process that
// writes the part's state to its history; the arm's coordinate-transformation process projects
// the arm's and hand's volumes into the camera image — the occlusion zone the visual trackers
// read.
#include <cmath>

#include "behaviors/pose_value.hpp"
#include "behaviors/trisk.hpp"
#include "engine/awaitables.hpp"
#include "hal/camera_geometry.hpp"

namespace osm::behaviors {
namespace {

bool moved(const Vector& a, std::span<const double> b, double tolerance) {
  if (a.size() != b.size()) return true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::abs(a[i] - b[i]) > tolerance) return true;
  }
  return false;
}

// The arm's and hand's joint angles, written when one changes by more than 0.3°. The buffers
// are reused: a still arm costs no allocation.
Behavior BodyCoordination(ProcessRef self, Trisk* t) {
  Vector last, now;
  for (;;) {
    const std::vector<double>& q = t->robot.arm.positions();
    now.assign(q.begin(), q.end());
    for (int f = 0; f < 3; ++f) now.push_back(t->robot.hand.finger(f));
    now.push_back(t->robot.hand.spread_angle());
    if (moved(last, now, 5e-3)) {
      self.write(self.binding(0), "joints", now);
      last = now;
    }
    co_await next_tick();
  }
}

// The camera's pose, written when it changes.
Behavior CameraCoordination(ProcessRef self, Trisk* t) {
  Vector last, now;
  for (;;) {
    to_value(t->robot.neck.tool_pose(), now);
    if (moved(last, now, 1e-4)) {
      self.write(self.binding(0), "pose", now);
      last = now;
    }
    co_await next_tick();
  }
}

// The arm's and hand's boxes projected into the image: per box the convex hull of its corners,
// written as [boxes, n1, u, v, …, n2, …] whenever the arm or the camera moves.
Behavior ArmProjection(ProcessRef self, Trisk* t) {
  Tick arm_seen = -1, camera_seen = -1;
  std::vector<Eigen::Vector2d> corners;
  for (;;) {
    const Schema* arm = self.belief().schema(t->arm_schema);
    const Schema* camera = self.belief().schema(t->camera_schema);
    const HistoryEntry* joints = arm ? arm->history.latest("joints") : nullptr;
    const HistoryEntry* pose = camera ? camera->history.latest("pose") : nullptr;
    if (joints && pose && (joints->tick != arm_seen || pose->tick != camera_seen)) {
      arm_seen = joints->tick;
      camera_seen = pose->tick;
      const Vector& q = std::get<Vector>(joints->attribute()->value);
      t->volumes.set_angles(t->arm_joints, std::span(q).first(6));
      t->volumes.set_angles(t->hand_joints, std::span(q).subspan(6));
      const hal::Pose cam = pose_of(std::get<Vector>(pose->attribute()->value));
      const hal::Intrinsics intr = t->robot.camera.intrinsics();
      Vector zone = {0};
      for (const hal::PosedBox& box : t->volumes.boxes()) {
        if (*box.link == "torso") continue;  // below the camera, never over the table
        corners.clear();
        for (int k = 0; k < 8; ++k) {
          const Eigen::Vector3d corner((k & 1 ? 0.5 : -0.5) * box.size.x(),
                                       (k & 2 ? 0.5 : -0.5) * box.size.y(),
                                       (k & 4 ? 0.5 : -0.5) * box.size.z());
          if (const auto px = hal::project(intr, cam, box.pose * corner)) corners.push_back(*px);
        }
        if (corners.size() < 8) continue;  // partly behind the camera: not over the table
        const std::vector<Eigen::Vector2d> hull = vision::convex_hull(corners);
        zone[0] += 1;
        zone.push_back(static_cast<double>(hull.size()));
        for (const Eigen::Vector2d& p : hull) zone.insert(zone.end(), {p.x(), p.y()});
      }
      self.write(self.binding(0), "image_zone", std::move(zone));
    }
    co_await next_tick();
  }
}

}  // namespace

void define_body_schemas(Trisk& t) {
  using K = ProcessKind;
  define(
      t,
      {.name = "BodyCoordination", .kind = K::Coordination, .slots = {{"body", SchemaType::Body}}},
      BodyCoordination);
  define(t,
         {.name = "CameraCoordination",
          .kind = K::Coordination,
          .slots = {{"body", SchemaType::Body}}},
         CameraCoordination);
  define(t,
         {.name = "ArmProjection", .kind = K::Translation, .slots = {{"body", SchemaType::Body}}},
         ArmProjection);
}

}  // namespace osm::behaviors
