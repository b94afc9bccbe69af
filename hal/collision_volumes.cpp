// thesis §4.7.1 — location-based collision volumes with FCL; see collision_volumes.hpp.
#include "hal/collision_volumes.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>
#include <urdf_model/model.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

namespace osm::hal {

struct CollisionVolumes::Impl {
  struct Joint {
    std::string name;
    double angle = 0;
    int leader = -1;  // a mimic joint's leader
    double multiplier = 1, offset = 0;
  };
  struct Link {
    std::string name;
    int parent = -1;
    Pose origin = Pose::Identity();  // the joint frame in the parent link's frame
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    int joint = -1;       // -1: fixed
    int box_parent = -1;  // the nearest ancestor that has volumes
    bool hand = false;
    bool has_volume = false;
  };
  struct Volume {
    int link = -1;  // -1: a fixture
    const std::string* name;
    Pose offset = Pose::Identity();  // in the link's frame (a fixture: in the robot's)
    fcl::CollisionObjectd object;
  };

  std::vector<Joint> joints;
  std::map<std::string, int> joint_index;
  std::vector<Link> links;
  std::map<std::string, int> link_index;
  std::vector<Pose> poses;
  std::vector<Fixture> fixtures;
  std::vector<Volume> volumes;
  std::vector<std::pair<int, int>> pairs;  // volume indices
  std::vector<VolumeContact> contacts;
  std::vector<PosedBox> boxes;  // the robot's volumes, posed
  fcl::CollisionRequestd collision_request{1, true};
  fcl::CollisionResultd collision_result;
  fcl::DistanceRequestd distance_request{true};
  fcl::DistanceResultd distance_result;

  void pose_links() {
    for (std::size_t i = 0; i < links.size(); ++i) {
      const Link& l = links[i];
      Pose p =
          l.parent < 0 ? Pose::Identity() : poses[static_cast<std::size_t>(l.parent)] * l.origin;
      if (l.joint >= 0) {
        const Joint& j = joints[static_cast<std::size_t>(l.joint)];
        const double q =
            j.leader < 0
                ? j.angle
                : j.multiplier * joints[static_cast<std::size_t>(j.leader)].angle + j.offset;
        p = p * Eigen::AngleAxisd(q, l.axis);
      }
      poses[i] = p;
    }
    for (std::size_t i = 0; i < volumes.size(); ++i) {
      Volume& v = volumes[i];
      if (v.link < 0) continue;
      const Pose p = poses[static_cast<std::size_t>(v.link)] * v.offset;
      v.object.setTransform(p);
      v.object.computeAABB();
      boxes[i].pose = p;
    }
  }

  // Closer than `margin`: fills `out` and returns true.
  bool near(Volume& a, Volume& b, double margin, VolumeContact& out) {
    collision_result.clear();
    if (fcl::collide(&a.object, &b.object, collision_request, collision_result) > 0) {
      const fcl::Contactd& c = collision_result.getContact(0);
      out.point = c.pos;
      out.distance = -c.penetration_depth;
      return true;
    }
    if (margin <= 0) return false;
    distance_result.clear();
    const double d = fcl::distance(&a.object, &b.object, distance_request, distance_result);
    if (d >= margin) return false;
    out.point = (distance_result.nearest_points[0] + distance_result.nearest_points[1]) / 2;
    out.distance = d;
    return true;
  }

  int box_distance(int a, int b) const {  // links apart in the tree of links with volumes
    std::vector<int> up;
    for (int x = a; x >= 0; x = links[static_cast<std::size_t>(x)].box_parent) up.push_back(x);
    int steps_b = 0;
    for (int y = b; y >= 0; y = links[static_cast<std::size_t>(y)].box_parent, ++steps_b) {
      const auto it = std::find(up.begin(), up.end(), y);
      if (it != up.end()) return static_cast<int>(it - up.begin()) + steps_b;
    }
    return 1 << 20;
  }
};

CollisionVolumes::CollisionVolumes(const RobotModel& model, std::vector<Fixture> fixtures)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.fixtures = std::move(fixtures);
  const urdf::ModelInterface& m = model.urdf();
  // Links in depth-first order from the root, so a parent is always posed before its children.
  std::function<void(const urdf::LinkConstSharedPtr&, int, int, bool)> add =
      [&](const urdf::LinkConstSharedPtr& link, int parent, int box_parent, bool hand) {
        Impl::Link l;
        l.name = link->name;
        l.parent = parent;
        l.box_parent = box_parent;
        l.hand = hand || link->name == "palm";
        if (const urdf::JointConstSharedPtr& j = link->parent_joint) {
          l.origin = from_urdf(j->parent_to_joint_origin_transform);
          l.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
          if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
            l.joint = static_cast<int>(s.joints.size());
            s.joint_index[j->name] = l.joint;
            Impl::Joint joint{j->name};
            if (j->mimic) {
              joint.multiplier = j->mimic->multiplier;
              joint.offset = j->mimic->offset;
              joint.leader = -2 - static_cast<int>(s.joints.size());  // resolved below
            }
            s.joints.push_back(joint);
          }
        }
        const int index = static_cast<int>(s.links.size());
        for (const urdf::CollisionSharedPtr& c : link->collision_array) {
          if (!c || !c->geometry || c->geometry->type != urdf::Geometry::BOX) continue;
          const auto& box = static_cast<const urdf::Box&>(*c->geometry);
          s.volumes.push_back({index, nullptr, from_urdf(c->origin),
                               fcl::CollisionObjectd(
                                   std::make_shared<fcl::Boxd>(box.dim.x, box.dim.y, box.dim.z))});
          l.has_volume = true;
        }
        s.links.push_back(l);
        s.link_index[l.name] = index;
        for (const urdf::JointSharedPtr& j : link->child_joints) {
          add(m.getLink(j->child_link_name), index, l.has_volume ? index : box_parent, l.hand);
        }
      };
  add(m.getRoot(), -1, -1, false);
  for (Impl::Joint& j : s.joints) {
    if (j.leader == -1) continue;
    const urdf::JointConstSharedPtr uj = m.getJoint(j.name);
    const auto it = s.joint_index.find(uj->mimic->joint_name);
    if (it == s.joint_index.end()) {
      throw ModelError(model.path() + ": joint '" + j.name + "' mimics an unknown joint");
    }
    j.leader = it->second;
  }
  for (Impl::Volume& v : s.volumes) {
    v.name = &s.links[static_cast<std::size_t>(v.link)].name;
    const auto& box = static_cast<const fcl::Boxd&>(*v.object.collisionGeometry());
    s.boxes.push_back({v.name, box.side, Pose::Identity()});
  }
  const int robot_volumes = static_cast<int>(s.volumes.size());
  for (const Fixture& f : s.fixtures) {
    s.volumes.push_back(
        {-1, &f.name, f.pose, fcl::CollisionObjectd(std::make_shared<fcl::Boxd>(f.size), f.pose)});
    s.volumes.back().object.computeAABB();
  }
  s.poses.assign(s.links.size(), Pose::Identity());
  s.pose_links();

  // Self pairs: not neighbours, not both in the hand, and apart at zero angles (a pair that
  // touches in the model's own rest pose is part of the design, like adjacent links).
  for (int a = 0; a < robot_volumes; ++a) {
    for (int b = a + 1; b < robot_volumes; ++b) {
      const Impl::Volume &va = s.volumes[static_cast<std::size_t>(a)],
                         &vb = s.volumes[static_cast<std::size_t>(b)];
      const Impl::Link &la = s.links[static_cast<std::size_t>(va.link)],
                       &lb = s.links[static_cast<std::size_t>(vb.link)];
      if (va.link == vb.link || (la.hand && lb.hand)) continue;
      if (s.box_distance(va.link, vb.link) <= 1) continue;
      VolumeContact rest;
      if (s.near(s.volumes[static_cast<std::size_t>(a)], s.volumes[static_cast<std::size_t>(b)], 0,
                 rest)) {
        continue;
      }
      s.pairs.emplace_back(a, b);
    }
  }
  for (int a = 0; a < robot_volumes; ++a) {
    for (int f = robot_volumes; f < static_cast<int>(s.volumes.size()); ++f)
      s.pairs.emplace_back(a, f);
  }
  s.contacts.reserve(s.pairs.size());
}

CollisionVolumes::~CollisionVolumes() = default;
CollisionVolumes::CollisionVolumes(CollisionVolumes&&) noexcept = default;
CollisionVolumes& CollisionVolumes::operator=(CollisionVolumes&&) noexcept = default;

std::vector<int> CollisionVolumes::joint_indices(std::span<const std::string> names) const {
  std::vector<int> out;
  for (const std::string& n : names) {
    const auto it = impl_->joint_index.find(n);
    if (it == impl_->joint_index.end()) {
      throw ModelError("collision volumes: no joint '" + n + "'");
    }
    out.push_back(it->second);
  }
  return out;
}

void CollisionVolumes::set_angles(std::span<const int> joints, std::span<const double> q) {
  for (std::size_t i = 0; i < joints.size() && i < q.size(); ++i) {
    impl_->joints[static_cast<std::size_t>(joints[i])].angle = q[i];
  }
  impl_->pose_links();
}

std::span<const VolumeContact> CollisionVolumes::check(double margin) {
  Impl& s = *impl_;
  s.contacts.clear();
  for (const auto& [a, b] : s.pairs) {
    Impl::Volume &va = s.volumes[static_cast<std::size_t>(a)],
                 &vb = s.volumes[static_cast<std::size_t>(b)];
    VolumeContact c{va.name, vb.name, vb.link >= 0};
    if (s.near(va, vb, margin, c)) s.contacts.push_back(c);
  }
  return s.contacts;
}

double CollisionVolumes::hand_clearance(std::span<const Obstacle> obstacles) const {
  double least = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : obstacles) {
    std::shared_ptr<fcl::CollisionGeometryd> shape;
    if (o.round) {
      shape = std::make_shared<fcl::Cylinderd>(o.size.x() / 2, o.size.z());
    } else {
      shape = std::make_shared<fcl::Boxd>(o.size);
    }
    const fcl::CollisionObjectd object(shape, o.pose);
    for (const Impl::Volume& v : impl_->volumes) {
      if (v.link < 0 || !impl_->links[static_cast<std::size_t>(v.link)].hand) continue;
      fcl::DistanceRequestd request;
      request.enable_signed_distance = true;
      fcl::DistanceResultd result;
      least = std::min(least, fcl::distance(&v.object, &object, request, result));
    }
  }
  return least;
}

std::size_t CollisionVolumes::pair_count() const { return impl_->pairs.size(); }

std::span<const PosedBox> CollisionVolumes::boxes() const { return impl_->boxes; }

Pose CollisionVolumes::link_pose(const std::string& link) const {
  const auto it = impl_->link_index.find(link);
  if (it == impl_->link_index.end()) {
    throw ModelError("collision volumes: no link '" + link + "'");
  }
  return impl_->poses[static_cast<std::size_t>(it->second)];
}

}  // namespace osm::hal
