// hal/link_tree: every URDF link posed from the joint readings (what /tf carries) agrees with the
// chains' forward kinematics, mimic joints follow theirs, and the camera's optical frame looks
// where the camera model says.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <urdf_model/model.h>

#include "hal/camera_geometry.hpp"
#include "hal/link_tree.hpp"
#include "hal/trisk_body.hpp"

namespace osm::hal {
namespace {

const std::string kModel = std::string(OSM_SOURCE_DIR) + "/sim/models/trisk.urdf";

// The pose of `link` in the torso's frame, composed from the transforms.
Pose in_torso(const std::vector<LinkTransform>& all, const std::string& link) {
  std::map<std::string, const LinkTransform*> by_child;
  for (const LinkTransform& t : all) by_child[t.child] = &t;
  Pose p = Pose::Identity();
  for (std::string at = link; at != "torso";) {
    const auto it = by_child.find(at);
    if (it == by_child.end()) ADD_FAILURE() << "no transform to " << at;
    if (it == by_child.end()) return p;
    p = it->second->pose * p;
    at = it->second->parent;
  }
  return p;
}

SensorSnapshot reading(const JointNames& names) {
  SensorSnapshot s;
  s.arm.q = {0.3, -0.4, 1.1, 0.2, 0.7, -0.5};
  s.hand.q = {0.5, 0.6, 0.7, 0.25};
  s.neck.q = {-0.2, 0.4};
  EXPECT_EQ(names.arm.size(), s.arm.q.size());
  EXPECT_EQ(names.neck.size(), s.neck.q.size());
  return s;
}

TEST(LinkTree, EveryUrdfLinkIsPosedAndTheArmAndNeckAgreeWithTheirChains) {
  const RobotModel model = RobotModel::load(kModel);
  const JointNames names = joint_names(model);
  LinkTree tree(model, names);
  const SensorSnapshot s = reading(names);
  const std::vector<LinkTransform>& all = tree.pose(s);
  // One transform per URDF joint and the optical frame: every link but the root is a child.
  EXPECT_EQ(all.size(), model.urdf().joints_.size() + 1);
  for (const auto& [name, link] : model.urdf().links_) {
    if (name == "torso") continue;
    EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const auto& t) { return t.child == name; }))
        << name;
  }
  const Pose tool = model.chain("torso", "tool").forward(s.arm.q);
  EXPECT_LT((in_torso(all, "tool").matrix() - tool.matrix()).norm(), 1e-9);
  const Pose camera = model.chain("torso", "camera").forward(s.neck.q);
  EXPECT_LT((in_torso(all, "camera").matrix() - camera.matrix()).norm(), 1e-9);
  // A changed reading moves the links below it, not the others.
  SensorSnapshot moved = s;
  moved.arm.q[2] += 0.5;
  tree.pose(moved);
  EXPECT_GT((in_torso(all, "tool").translation() - tool.translation()).norm(), 0.05);
  EXPECT_LT((in_torso(all, "camera").matrix() - camera.matrix()).norm(), 1e-9);
}

TEST(LinkTree, AMimicJointFollowsTheJointItMimics) {
  const RobotModel model = RobotModel::load(kModel);
  const JointNames names = joint_names(model);
  LinkTree tree(model, names);
  SensorSnapshot s = reading(names);
  const auto spread = [&](const std::string& base) {
    for (const LinkTransform& t : tree.transforms()) {
      if (t.child == base) return Eigen::AngleAxisd(t.pose.linear()).angle();
    }
    ADD_FAILURE() << "no " << base;
    return 0.0;
  };
  tree.pose(s);
  const double a = spread("finger_1_base"), b = spread("finger_2_base");
  s.hand.q[3] = 0.0;  // spread_1 back to zero: finger_2's base (spread_2 mimics it) too
  tree.pose(s);
  EXPECT_NEAR(spread("finger_2_base"), 0.0, 1e-9);
  EXPECT_NEAR(spread("finger_1_base"), 0.0, 1e-9);
  EXPECT_NEAR(a, 0.25, 1e-9);
  EXPECT_NEAR(b, 0.25, 1e-9);
}

TEST(LinkTree, TheOpticalFrameLooksAlongTheCameraLinksAxisWithImageAxes) {
  const RobotModel model = RobotModel::load(kModel);
  LinkTree tree(model, joint_names(model));
  const std::vector<LinkTransform>& all = tree.pose(reading(joint_names(model)));
  const LinkTransform& optical = all.back();
  EXPECT_EQ(optical.parent, "camera");
  EXPECT_EQ(optical.child, kCameraOpticalFrame);
  // Optical z (forward) is the link's x; optical y (down) is the link's -z.
  EXPECT_LT((optical.pose.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(),
            1e-12);
  EXPECT_LT((optical.pose.linear() * Eigen::Vector3d::UnitY() + Eigen::Vector3d::UnitZ()).norm(),
            1e-12);
  EXPECT_LT((optical.pose.linear() - optical_from_link().transpose()).norm(), 1e-12);
}

TEST(LinkTree, AReadingThatIsNotANumberPosesItsJointAtZero) {
  const RobotModel model = RobotModel::load(kModel);
  const JointNames names = joint_names(model);
  LinkTree tree(model, names);
  SensorSnapshot s = reading(names);
  s.neck.q = {std::nan(""), std::nan("")};
  tree.pose(s);
  const Pose camera = model.chain("torso", "camera").forward(std::vector<double>{0.0, 0.0});
  EXPECT_LT((in_torso(tree.transforms(), "camera").matrix() - camera.matrix()).norm(), 1e-9);
}

}  // namespace
}  // namespace osm::hal
