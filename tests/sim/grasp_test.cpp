// The simulated hand's grasp through the HAL, as the behaviors make it (thesis §4.7.1 "Object-
// Directed Actions"): every Token Test token, at any yaw, gripped with the behaviors' force, held
// 120 s without creeping and carried across the table's reach without slipping.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviors/action_config.hpp"
#include "engine/core/engine.hpp"
#include "scripted.hpp"
#include "sim/board.hpp"
#include "sim/trisk.hpp"

namespace osm {
namespace {

struct Grasp : ::testing::Test {
  hal::RobotModel model = hal::RobotModel::load(test::model_path());
  sim::SimulatedTrisk trisk{model};
  Engine engine;
  behaviors::ActionConfig actions;
  void SetUp() override {
    engine.attach(&trisk);
    engine.tick();
  }

  void run(SimTime t) {
    for (SimTime d = 0; d < t; d += engine.tick_period()) engine.tick();
  }
  // The arm's move, to its end (or failure).
  bool move(const hal::Pose& to, SimTime duration) {
    const hal::CommandState& c = trisk.arm().move_to(to, duration);
    while (c.running()) engine.tick();
    return c.done();
  }
  // A straight line in the behaviors' steps (MoveStraight): `straight_step` at a time, the
  // whole in `duration`; calls `watch` each tick.
  template <typename Watch>
  bool move_straight(const Eigen::Vector3d& to, double yaw, SimTime duration, Watch&& watch) {
    const Eigen::Vector3d from = trisk.arm().tool_pose().translation();
    const int steps =
        std::max(1, static_cast<int>(std::ceil((to - from).norm() / actions.straight_step)));
    for (int i = 1; i <= steps; ++i) {
      const hal::CommandState& c = trisk.arm().move_to(
          hal::from_above(from + (to - from) * (static_cast<double>(i) / steps), yaw),
          duration / steps);
      while (c.running()) engine.tick(), watch();
      if (!c.done()) return false;
    }
    return true;
  }
  // Where the object is in the tool's frame.
  Eigen::Vector3d in_hand(const std::string& id) const {
    return trisk.scene().link_pose("tool").inverse() * trisk.scene().object(id)->pose.translation();
  }
  // Down over `at` turned to `yaw`, the hand opened wide, closed with the behaviors' grip, then
  // lifted straight up to the lift height; false if the hand found nothing.
  bool pick(const Eigen::Vector2d& at, double yaw) {
    trisk.hand().spread_for_grasp();
    run(milliseconds(500));
    trisk.hand().open();
    if (!move(hal::from_above({at.x(), at.y(), actions.approach_height}, yaw), actions.move_time))
      return false;
    if (!move(hal::from_above({at.x(), at.y(), actions.grasp_height}, yaw), actions.short_move))
      return false;
    const hal::CommandState& c = trisk.hand().close(actions.grip_force);
    while (c.running()) engine.tick();
    // A grip that does not settle evenly (an object gripped off-centre) yet touches is held.
    for (int i = 0; i < 3; ++i) {
      if (!trisk.hand().fingertip(i).contact) return false;
    }
    for (double z = actions.grasp_height + actions.straight_step; z < actions.lift_height + 1e-9;
         z += actions.straight_step) {
      if (!move(hal::from_above({at.x(), at.y(), z}, yaw), actions.short_move / 3)) return false;
    }
    return true;
  }
};

sim::ObjectSpec token(int kind) { return sim::token_object({kind < 2, kind % 2 == 0, "red"}); }

struct EveryToken : Grasp, ::testing::WithParamInterface<int> {};

TEST_P(EveryToken, IsHeldTwoMinutesWithLessThanAMillimetreOfCreep) {
  sim::ObjectSpec t = token(GetParam());
  t.at = {0.45, 0.05};
  t.yaw = 0.3;
  trisk.scene().add_object(t);
  ASSERT_TRUE(pick(t.at, t.yaw));
  run(seconds(1));
  const Eigen::Vector3d held = in_hand(t.id);
  double worst = 0;
  for (int s = 0; s < 120; ++s) {
    run(seconds(1));
    worst = std::max(worst, (in_hand(t.id) - held).norm());
  }
  RecordProperty("creep_mm", std::to_string(worst * 1e3));
  EXPECT_LT(worst, 0.001);
}

// Carried level at the lift height, the behaviors' way (straight, in 1.5 s) to the corners of the
// table's reach and back, turned every 15° from one face to the next: it never moves in the hand
// by more than 2 mm.
TEST_P(EveryToken, IsCarriedAcrossTheReachAtEveryYawWithoutSlipping) {
  const sim::ObjectSpec kind = token(GetParam());
  for (int k = 0; k < 7; ++k) {
    SCOPED_TRACE(k * 15);
    sim::ObjectSpec t = kind;
    t.id += "_" + std::to_string(k);
    t.at = {0.45, 0.0};
    t.yaw = k * M_PI / 12;
    trisk.scene().add_object(t);
    run(milliseconds(300));
    ASSERT_TRUE(pick(t.at, t.yaw));
    run(milliseconds(500));
    const Eigen::Vector3d held = in_hand(t.id);
    double worst = 0;
    auto watch = [&] { worst = std::max(worst, (in_hand(t.id) - held).norm()); };
    for (const Eigen::Vector2d& to :
         {Eigen::Vector2d(0.30, 0.30), Eigen::Vector2d(0.62, 0.25), Eigen::Vector2d(0.62, -0.25),
          Eigen::Vector2d(0.30, -0.30), Eigen::Vector2d(0.45, 0.0)}) {
      ASSERT_TRUE(
          move_straight({to.x(), to.y(), actions.lift_height}, t.yaw, actions.move_time, watch));
    }
    RecordProperty("moved_mm_at_" + std::to_string(k * 15), std::to_string(worst * 1e3));
    EXPECT_LT(worst, 0.002);
    trisk.scene().remove_object(t.id);
    trisk.hand().open();
    run(milliseconds(500));
  }
}

INSTANTIATE_TEST_SUITE_P(Tokens, EveryToken, ::testing::Range(0, 4),
                         [](const auto& info) { return token(info.param).id; });

}  // namespace
}  // namespace osm
