// thesis §4.7.1 — the hand among the neighbours; see hand_clearance.hpp.
#include "behaviors/hand_clearance.hpp"

#include <urdf_model/model.h>
#include <algorithm>
#include <cmath>

#include "behaviors/belief_read.hpp"

namespace osm::behaviors {
namespace {

using Eigen::Vector3d;

// Finger 3's collision box in its link's frame: the model's, as the collision volumes pose it.
struct LinkBox {
  hal::Pose offset = hal::Pose::Identity();
  Vector3d size = Vector3d::Zero();
};
LinkBox finger_box(const hal::RobotModel& model) {
  LinkBox out;
  for (const urdf::CollisionSharedPtr& c : model.urdf().getLink("finger_3_link")->collision_array) {
    if (!c || !c->geometry || c->geometry->type != urdf::Geometry::BOX) continue;
    const auto& box = static_cast<const urdf::Box&>(*c->geometry);
    out = {hal::from_urdf(c->origin), Vector3d(box.dim.x, box.dim.y, box.dim.z)};
  }
  return out;
}

// The corners of finger 3's box in the tool frame with the finger at `angle`.
std::array<Vector3d, 8> finger_corners(const Trisk& t, double angle) {
  const hal::RobotModel& model = t.robot.model;
  const hal::Pose tool = model.chain("palm", "tool").forward({});
  const std::array<double, 1> q = {angle};
  const hal::Pose finger = tool.inverse() * model.chain("palm", "finger_3_link").forward(q);
  const LinkBox box = finger_box(model);
  std::array<Vector3d, 8> out;
  for (int c = 0; c < 8; ++c) {
    const Vector3d corner((c & 1 ? 0.5 : -0.5) * box.size.x(), (c & 2 ? 0.5 : -0.5) * box.size.y(),
                          (c & 4 ? 0.5 : -0.5) * box.size.z());
    out[static_cast<std::size_t>(c)] = finger * box.offset * corner;
  }
  return out;
}

}  // namespace

Fingertip pointing_fingertip(const Trisk& t) {
  return fingertip_at(t, t.robot.hand.config().point_angle);
}

Fingertip fingertip_at(const Trisk& t, double angle) {
  Fingertip tip;
  tip.beyond = -1e9;
  const auto corners = finger_corners(t, angle);
  for (int c = 0; c < 8; ++c) {
    const Vector3d& p = corners[static_cast<std::size_t>(c)];
    tip.beyond = std::max(tip.beyond, p.z());
    if (c & 1) tip.across += p.head<2>() / 4;  // the end away from the knuckle
  }
  for (int c = 1; c < 8; c += 2) {
    const Vector3d& p = corners[static_cast<std::size_t>(c)];
    tip.ahead = std::max(tip.ahead, p.x() - tip.across.x());
    tip.wide = std::max(tip.wide, 2 * std::abs(p.y() - tip.across.y()));
  }
  return tip;
}

double opening_for(const Trisk& t, double width, double margin) {
  const hal::HandConfig& hand = t.robot.hand.config();
  double angle = hand.open_angle;
  for (double q = hand.open_angle; q <= hand.closed_angle; q += 0.01) {
    double nearest = 1e9;  // of the fingertip's corners (the end away from the knuckle) to the axis
    const auto corners = finger_corners(t, q);
    for (int c = 1; c < 8; c += 2) {
      nearest = std::min(nearest, corners[static_cast<std::size_t>(c)].head<2>().norm());
    }
    if (nearest < width / 2 + margin) break;
    angle = q;
  }
  return angle;
}

std::vector<hal::Obstacle> neighbours(const BeliefContext& b, SchemaId obj, const Vector3d& at) {
  std::vector<hal::Obstacle> out;
  for (const auto& [id, s] : b.schemas()) {
    if (id == obj || s.type != SchemaType::Object) continue;
    const auto p = point_of(s.history.value(kLocation));
    if (!p || (*p - at).head<2>().norm() > 0.2) continue;
    const double width = number_of(b, id, kVisualWidth).value_or(0.05);
    const double support = support_of(b, id);
    const double height = std::max(0.01, 2 * (p->z() - support));
    const std::string* shape = s.history.value(kShape);
    hal::Obstacle o;
    o.round = !shape || *shape != "block";
    o.size = {width, width, height};
    o.pose =
        hal::Pose(Eigen::AngleAxisd(number_of(b, id, kVisualYaw).value_or(0.0), Vector3d::UnitZ()));
    o.pose.translation() = Vector3d(p->x(), p->y(), support + height / 2);
    out.push_back(o);
  }
  return out;
}

std::optional<Aim> roomiest(const Trisk& t, hal::CollisionVolumes& volumes,
                            std::span<const hal::Obstacle> obstacles,
                            std::span<const hal::Pose> candidates,
                            const std::array<double, 4>& hand) {
  volumes.set_angles(t.hand_joints, hand);
  std::optional<Aim> best;
  for (const hal::Pose& tool : candidates) {
    const hal::IkResult ik = t.robot.arm.chain().inverse(tool, t.robot.arm.positions());
    if (!ik.converged) continue;
    volumes.set_angles(t.arm_joints, ik.q);
    const double room = volumes.hand_clearance(obstacles);
    if (!best || room > best->clearance) best = Aim{tool, room};
  }
  return best;
}

}  // namespace osm::behaviors
