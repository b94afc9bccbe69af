// Every link of the robot posed from its joint readings — see link_tree.hpp.
#include "hal/link_tree.hpp"

#include <cmath>
#include <map>

#include <urdf_model/model.h>

#include "hal/camera_geometry.hpp"

namespace osm::hal {

LinkTree::LinkTree(const RobotModel& model, const JointNames& devices) {
  const urdf::ModelInterface& urdf = model.urdf();
  if (urdf.getLink("camera") == nullptr) {
    throw ModelError(model.path() + ": no link 'camera' for the camera's images");
  }
  std::map<std::string, int> at;  // URDF joint name → its place in joints_ (names in order)
  for (const auto& [name, j] : urdf.joints_) at[name] = static_cast<int>(at.size());
  const std::vector<std::string>* lists[] = {&devices.arm, &devices.hand, &devices.neck};
  for (const auto& [name, j] : urdf.joints_) {
    Joint out;
    out.origin = from_urdf(j->parent_to_joint_origin_transform);
    out.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
      out.kind = Joint::Kind::Turning;
    } else if (j->type == urdf::Joint::PRISMATIC) {
      out.kind = Joint::Kind::Sliding;
    }
    for (int d = 0; d < 3; ++d) {
      for (std::size_t i = 0; i < lists[d]->size(); ++i) {
        if ((*lists[d])[i] != name) continue;
        out.device = d;
        out.index = static_cast<int>(i);
      }
    }
    if (out.device < 0 && j->mimic && at.count(j->mimic->joint_name) > 0) {
      out.mimics = at[j->mimic->joint_name];
      out.multiplier = j->mimic->multiplier;
      out.offset = j->mimic->offset;
    }
    joints_.push_back(out);
    out_.push_back({j->parent_link_name, j->child_link_name, Pose::Identity(),
                    out.kind == Joint::Kind::Fixed});
  }
  Pose optical = Pose::Identity();
  optical.linear() = optical_from_link().transpose();  // the optical axes in the link's frame
  out_.push_back({"camera", kCameraOpticalFrame, optical, true});
}

double LinkTree::angle(const Joint& j, const SensorSnapshot& s) const {
  if (j.device < 0) {
    if (j.mimics < 0) return 0;
    return j.multiplier * angle(joints_[static_cast<std::size_t>(j.mimics)], s) + j.offset;
  }
  const JointState* states[] = {&s.arm, &s.hand, &s.neck};
  const std::vector<double>& q = states[j.device]->q;
  const auto i = static_cast<std::size_t>(j.index);
  return i < q.size() && std::isfinite(q[i]) ? q[i] : 0.0;
}

const std::vector<LinkTransform>& LinkTree::pose(const SensorSnapshot& s) {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    Pose p = j.origin;
    switch (j.kind) {
      case Joint::Kind::Fixed: break;
      case Joint::Kind::Turning: p.rotate(Eigen::AngleAxisd(angle(j, s), j.axis)); break;
      case Joint::Kind::Sliding: p.translate(angle(j, s) * j.axis); break;
    }
    out_[i].pose = p;
  }
  return out_;
}

}  // namespace osm::hal
