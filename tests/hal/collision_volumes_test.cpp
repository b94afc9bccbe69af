// hal/collision_volumes: the location-based collision check (§4.7.1) finds the hand in the table,
// the arm in the equipment cabinet and the hand against the torso, measures clearance within a
// margin, and reports nothing over the whole table workspace with the hand held above it.
#include <gtest/gtest.h>
#include <urdf_model/model.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "hal/arm.hpp"
#include "hal/collision_volumes.hpp"

namespace osm::hal {
namespace {

const std::string kModel = std::string(OSM_SOURCE_DIR) + "/sim/models/trisk.urdf";

class CollisionVolumesTest : public ::testing::Test {
 protected:
  CollisionVolumesTest()
      : model_(RobotModel::load(kModel)),
        arm_(model_.chain("torso", "tool")),
        volumes_(model_),
        arm_joints_(volumes_.joint_indices(arm_.movable_names())) {}

  std::span<const VolumeContact> at(const std::vector<double>& q, double margin = 0) {
    volumes_.set_angles(arm_joints_, q);
    return volumes_.check(margin);
  }
  static bool meets(std::span<const VolumeContact> contacts, const std::string& other) {
    return std::any_of(contacts.begin(), contacts.end(),
                       [&](const VolumeContact& c) { return *c.other == other; });
  }

  RobotModel model_;
  Chain arm_;
  CollisionVolumes volumes_;
  std::vector<int> arm_joints_;
};

TEST_F(CollisionVolumesTest, ArmStraightOutTouchesNothing) {
  EXPECT_GT(volumes_.pair_count(), 20u);
  EXPECT_TRUE(at({0, 0, 0, 0, 0, 0}).empty());
}

TEST_F(CollisionVolumesTest, HandPushedIntoTheTableIsReportedAtTheTableTop) {
  const auto contacts = at({0, 0.6, 0, 0, 0, 0});
  ASSERT_TRUE(meets(contacts, "table"));
  for (const VolumeContact& c : contacts) {
    if (*c.other != "table") continue;
    EXPECT_FALSE(c.self);
    EXPECT_LE(c.distance, 0.0);
    EXPECT_NEAR(c.point.z(), 0.0, 0.05) << *c.link;
  }
}

TEST_F(CollisionVolumesTest, ArmTurnedBackMeetsTheCabinet) {
  const auto contacts = at({2.0, 0.8, 0, 0, 0, 0});
  EXPECT_TRUE(meets(contacts, "cabinet"));
  EXPECT_FALSE(meets(at({-2.0, 0.8, 0, 0, 0, 0}), "cabinet"));  // the cabinet is on the left
}

TEST_F(CollisionVolumesTest, HandFoldedOntoTheTorsoIsASelfCollision) {
  const auto contacts = at({0, -0.3, 2.6, 0, 1.2, 0});
  const auto self =
      std::find_if(contacts.begin(), contacts.end(), [](const VolumeContact& c) { return c.self; });
  ASSERT_NE(self, contacts.end());
  EXPECT_EQ(*self->link, "torso");  // volumes are reported in model order: the torso first
  EXPECT_TRUE(self->other->starts_with("finger") || *self->other == "palm") << *self->other;
}

// The table's clearance within a margin equals the lowest corner of the arm's boxes above it.
TEST_F(CollisionVolumesTest, ClearanceWithinTheMarginIsTheHeightOfTheLowestCorner) {
  Pose down = Pose::Identity();
  down.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // approach axis straight down
  down.translation() = Eigen::Vector3d(0.5, 0.1, 0.06);
  const IkResult r = arm_.inverse(down, std::vector<double>{0.0, 0.5, 1.5, 0.0, 1.0, 0.0});
  ASSERT_TRUE(r.converged);
  ASSERT_TRUE(at(r.q).empty());
  const auto near = at(r.q, 0.1);
  double reported = 1;
  for (const VolumeContact& c : near) {
    if (*c.other == "table") reported = std::min(reported, c.distance);
  }
  double lowest = 1;
  for (const std::string link :
       {"upper_arm", "forearm", "palm", "finger_1_link", "finger_2_link", "finger_3_link"}) {
    const urdf::LinkConstSharedPtr l = model_.urdf().getLink(link);
    for (const urdf::CollisionSharedPtr& c : l->collision_array) {
      const auto& box = static_cast<const urdf::Box&>(*c->geometry);
      const Pose p = volumes_.link_pose(link) * from_urdf(c->origin);
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d corner((k & 1 ? 0.5 : -0.5) * box.dim.x,
                                     (k & 2 ? 0.5 : -0.5) * box.dim.y,
                                     (k & 4 ? 0.5 : -0.5) * box.dim.z);
        lowest = std::min(lowest, (p * corner).z());
      }
    }
  }
  ASSERT_GT(lowest, 0.0);
  ASSERT_LT(lowest, 0.1);
  EXPECT_NEAR(reported, lowest, 1e-3);
}

// The room the hand has from objects believed on the table (an action's check before it comes
// down among them): the distance from the hand's nearest volume to a block beside it, negative
// when it overlaps, and nothing to keep clear of without obstacles.
TEST_F(CollisionVolumesTest, HandClearanceIsTheDistanceToTheNearestObstacle) {
  Pose down = Pose::Identity();
  down.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  down.translation() = Eigen::Vector3d(0.5, 0.0, 0.06);
  const IkResult r = arm_.inverse(down, std::vector<double>{0.0, 0.5, 1.5, 0.0, 1.0, 0.0});
  ASSERT_TRUE(r.converged);
  volumes_.set_angles(arm_joints_, r.q);
  EXPECT_TRUE(std::isinf(volumes_.hand_clearance({})));
  // The hand's extent across y (the palm's half width, the fingers' spread) from the boxes.
  double reach_y = 0;
  for (const PosedBox& b : volumes_.boxes()) {
    if (*b.link != "palm" && b.link->find("finger") == std::string::npos) continue;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d c((k & 1 ? 0.5 : -0.5) * b.size.x(), (k & 2 ? 0.5 : -0.5) * b.size.y(),
                              (k & 4 ? 0.5 : -0.5) * b.size.z());
      reach_y = std::max(reach_y, (b.pose * c).y());
    }
  }
  Obstacle block;  // tall, so that only the distance across counts
  block.size = {0.05, 0.05, 0.5};
  block.pose.translation() = Eigen::Vector3d(0.5, reach_y + 0.02 + 0.025, 0.25);
  const std::array<Obstacle, 1> beside = {block};
  EXPECT_NEAR(volumes_.hand_clearance(beside), 0.02, 2e-3);
  block.pose.translation().y() = reach_y + 0.025 - 0.01;  // 1 cm into the hand's side
  const std::array<Obstacle, 1> overlapping = {block};
  EXPECT_LT(volumes_.hand_clearance(overlapping), 0.0);
  Obstacle disc;  // a cylinder far off: its distance, not the box's
  disc.round = true;
  disc.size = {0.06, 0.06, 0.03};
  disc.pose.translation() = Eigen::Vector3d(0.5, reach_y + 0.1 + 0.03, 0.015);
  const std::array<Obstacle, 2> both = {disc, block};
  EXPECT_LT(volumes_.hand_clearance(both), 0.0) << "the least of all";
  const std::array<Obstacle, 1> far = {disc};
  EXPECT_GT(volumes_.hand_clearance(far), 0.05);
}

TEST_F(CollisionVolumesTest, MimicJointsFollowTheirLeader) {
  const std::vector<int> spread = volumes_.joint_indices(std::vector<std::string>{"spread_1"});
  volumes_.set_angles(spread, std::vector<double>{0.7});
  const Pose palm = volumes_.link_pose("palm");
  const Eigen::Matrix3d f1 =
      palm.linear().transpose() * volumes_.link_pose("finger_1_base").linear();
  const Eigen::Matrix3d f2 =
      palm.linear().transpose() * volumes_.link_pose("finger_2_base").linear();
  EXPECT_NEAR(Eigen::AngleAxisd(f1).angle(), 0.7, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(f2).angle(), 0.7, 1e-9);
  EXPECT_THROW(volumes_.joint_indices(std::vector<std::string>{"no_such_joint"}), ModelError);
}

TEST_F(CollisionVolumesTest, NoCollisionAnywhereOverTheTableWithTheHandAbove) {
  std::vector<double> seed = {0.0, 0.5, 1.5, 0.0, 1.0, 0.0};
  int poses = 0;
  for (double x = 0.30; x <= 0.701; x += 0.1) {
    for (double y = -0.30; y <= 0.301; y += 0.1) {
      const Pose down = from_above({x, y, 0.08});
      const IkResult r = arm_.inverse(down, seed);
      ASSERT_TRUE(r.converged);
      const auto contacts = at(r.q);
      EXPECT_TRUE(contacts.empty())
          << "(" << x << ", " << y << "): " << *contacts[0].link << " meets " << *contacts[0].other;
      ++poses;
    }
  }
  EXPECT_EQ(poses, 35);
}

}  // namespace
}  // namespace osm::hal
