// behaviors/hand_clearance: the hand among a Token Test board's neighbours (thesis §4.7.1) — the
// pointing fingertip on the approach axis and well below the rest of the hand; the fingers opened
// just wide enough for an object's width; of the poses an action could take, the one with the
// most room from the objects believed around it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "behaviors/hand_clearance.hpp"
#include "trisk_world.hpp"

namespace osm::behaviors {
namespace {

struct Hand : TriskWorld {
  void SetUp() override { start(); }
  hal::CollisionVolumes volumes{model};  // the test's own, as each process that poses them has
  // The lowest corner of each of the hand's boxes with the hand from above over (0.45, 0) and its
  // joints at `hand`, by link.
  std::map<std::string, double> lowest(const std::array<double, 4>& hand) {
    const hal::Pose tool = hal::from_above({0.45, 0.0, 0.10});
    const hal::IkResult ik = trisk->robot.arm.chain().inverse(tool, trisk->robot.arm.positions());
    EXPECT_TRUE(ik.converged);
    volumes.set_angles(trisk->arm_joints, ik.q);
    volumes.set_angles(trisk->hand_joints, hand);
    std::map<std::string, double> out;
    for (const hal::PosedBox& b : volumes.boxes()) {
      double z = 1e9;
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d c((k & 1 ? 0.5 : -0.5) * b.size.x(),
                                (k & 2 ? 0.5 : -0.5) * b.size.y(),
                                (k & 4 ? 0.5 : -0.5) * b.size.z());
        z = std::min(z, (b.pose * c).z());
      }
      out[*b.link] = z;
    }
    return out;
  }
};

TEST_F(Hand, ThePointingFingertipIsOnTheAxisAndWellBelowTheRestOfTheHand) {
  const Fingertip tip = pointing_fingertip(*trisk);
  EXPECT_LT(tip.across.norm(), 0.005) << "on the approach axis";
  EXPECT_GT(tip.beyond, 0.005) << "past the tool point";
  const hal::HandConfig& c = trisk->robot.hand.config();
  const auto z = lowest({c.closed_angle, c.closed_angle, c.point_angle, 0.0});
  EXPECT_NEAR(z.at("finger_3_link"), 0.10 - tip.beyond, 1e-3);
  for (const char* other : {"finger_1_link", "finger_2_link", "palm"}) {
    // A 2.5 cm token's top, a 5 cm neighbour's beside it: the rest of the hand stays above it.
    EXPECT_GT(z.at(other) - z.at("finger_3_link"), 0.04) << other;
  }
}

TEST_F(Hand, TheFingersOpenJustWideEnoughForTheWidth) {
  const double margin = trisk->actions.grasp_margin;
  const double disc = opening_for(*trisk, 0.06, margin), cube = opening_for(*trisk, 0.03, margin);
  EXPECT_LT(disc, cube) << "wider for the wider token";
  EXPECT_GE(disc, trisk->robot.hand.config().open_angle);
  EXPECT_DOUBLE_EQ(opening_for(*trisk, 0.5, margin), trisk->robot.hand.config().open_angle)
      << "nothing wider than the open hand";
  // At that angle the fingertips stand clear of the disc's side where they reach down to it, and
  // a centimetre further closed (0.15 rad of a 7 cm finger) they would not.
  for (const auto& [angle, clear] : {std::pair{disc, true}, std::pair{disc + 0.15, false}}) {
    const double tips = lowest({angle, angle, angle, 0.0}).at("finger_3_link");
    hal::Obstacle token;
    token.round = true;
    token.size = {0.06, 0.06, 0.01};
    token.pose.translation() = Eigen::Vector3d(0.45, 0.0, tips + 0.005);
    const std::array<hal::Obstacle, 1> around = {token};
    EXPECT_EQ(volumes.hand_clearance(around) > 0, clear)
        << angle << " " << volumes.hand_clearance(around);
  }
}

TEST_F(Hand, OfThePosesTheRoomiestFromTheNeighboursIsTaken) {
  // A tall block just beside where the hand comes down, on the robot's left: turned so that its
  // fingers point at the block, the hand has less room than turned along it.
  hal::Obstacle block;
  block.size = {0.05, 0.05, 0.3};
  block.pose.translation() = Eigen::Vector3d(0.45, 0.085, 0.15);
  const std::array<hal::Obstacle, 1> around = {block};
  const std::vector<hal::Pose> turns = {hal::from_above({0.45, 0.0, 0.06}, M_PI / 2),
                                        hal::from_above({0.45, 0.0, 0.06}, 0.0)};
  const hal::HandConfig& c = trisk->robot.hand.config();
  const auto aim =
      roomiest(*trisk, volumes, around, turns, {c.open_angle, c.open_angle, c.open_angle, 0.0});
  ASSERT_TRUE(aim);
  EXPECT_LT(std::abs(std::atan2(aim->tool.linear()(1, 0), aim->tool.linear()(0, 0))), 1e-9)
      << "the fingers closing along the robot's reach, not at the block";
  EXPECT_GT(aim->clearance, 0.0);
}

}  // namespace
}  // namespace osm::behaviors
