// The simulated body (sim/scene): joints reach IK targets, a light block lifted by friction stays
// held, a heavy battery slips during transport by physics alone, what falls off the table rests on
// the floor, and the scene is deterministic
// within and across processes.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "scripted.hpp"

namespace osm {
namespace {

using test::Scripted;

TEST(Scene, ArmReachesAnIkTargetAboveTheTable) {
  Scripted s;
  const hal::Pose target = Scripted::down_at(0.45, 0.10, 0.15);
  ASSERT_TRUE(s.move_to(target, 2.0, 0.5));
  const Eigen::Vector3d at = s.scene.link_pose("tool").translation();
  EXPECT_LT((at - target.translation()).norm(), 0.005) << at.transpose();
}

// Reach down over the object, close the hand, then transport it: lift 15 cm and carry it 20 cm
// sideways, then hold. The object slips when it no longer moves with the hand: its offset from
// the tool grows by more than 3 cm from what it was when the hand closed.
struct Pick {
  bool reached = false;
  double slip_time = -1;  // seconds from the start of the transport
  double z_at_end = 0;
};

Pick pick_and_carry(Scripted& s, const std::string& id, double grasp_z, double torque,
                    double hold_s = 0) {
  Pick p;
  s.open_hand();
  p.reached = s.move_to(Scripted::down_at(0.45, 0.0, grasp_z + 0.12), 1.5) &&
              s.move_to(Scripted::down_at(0.45, 0.0, grasp_z), 1.0);
  s.close_hand(torque);
  s.run(1.5);  // until the fingers have closed on it and the grip has built up
  auto offset = [&]() -> Eigen::Vector3d {  // a value, not an Eigen expression of temporaries
    return s.scene.link_pose("tool").translation() - s.scene.object(id)->pose.translation();
  };
  const Eigen::Vector3d grasped = offset();
  const double dt = s.scene.config().step_s;
  std::int64_t step = 0;
  auto watch = [&] {
    ++step;
    if (p.slip_time < 0 && (offset() - grasped).norm() > 0.03) p.slip_time = step * dt;
  };
  for (const hal::Pose& via : {Scripted::down_at(0.45, 0.0, grasp_z + 0.15),
                               Scripted::down_at(0.45, 0.20, grasp_z + 0.15)}) {
    const std::vector<double> from = s.q();
    const auto to = s.solve(via);
    if (!to) return p;
    const int n = static_cast<int>(1.5 / dt);
    for (int i = 1; i <= n; ++i) {
      s.move_step(from, *to, i, n);
      watch();
    }
  }
  for (int i = 0; i < static_cast<int>(hold_s / dt); ++i) {
    s.scene.step();
    watch();
  }
  p.z_at_end = s.scene.object(id)->pose.translation().z();
  return p;
}

// The same grip (0.3 N·m per finger, twice that for the opposing one) for both objects.
constexpr double kGrip = 0.3;

TEST(Scene, LightBlockIsLiftedAndStaysHeldForTenSeconds) {
  Scripted s;
  s.scene.add_object({.id = "green_block",
                      .shape = sim::Shape::Box,
                      .size = {0.05, 0.05, 0.05},
                      .color = "green",
                      .mass = 0.1,
                      .friction = 0.8,
                      .at = {0.45, 0.0}});
  s.run(0.5);
  const Pick p = pick_and_carry(s, "green_block", 0.04, kGrip, 10.0);
  ASSERT_TRUE(p.reached);
  EXPECT_LT(p.slip_time, 0) << "slipped " << p.slip_time << " s into the transport";
  EXPECT_GT(p.z_at_end, 0.15) << "still up in the hand";
}

// The thesis Interaction 2's battery (scenarios/thesis/interaction2_group_slip.yaml), gripped
// where the behaviors grip a 5 cm block: the fingertips, 7 cm from the knuckles, press with
// 0.3 / 0.07 ≈ 4.3 N (finger 3 twice that), so friction bears at most 0.8 × 17 N ≈ 14 N of its
// 24.5 N weight.
TEST(Scene, HeavyBatterySlipsWithinTwoSecondsOfTransport) {
  Scripted s;
  s.scene.add_object({.id = "battery",
                      .shape = sim::Shape::Box,
                      .size = {0.05, 0.05, 0.05},
                      .color = "gray",
                      .mass = 2.5,
                      .friction = 0.8,
                      .at = {0.45, 0.0}});
  s.run(0.5);
  const Pick p = pick_and_carry(s, "battery", 0.03, kGrip);
  ASSERT_TRUE(p.reached);
  EXPECT_GE(p.slip_time, 0) << "it never slipped";
  EXPECT_LT(p.slip_time, 2.0);
  EXPECT_LT(p.z_at_end, 0.06) << "it is back on the table";
}

// A scripted run of 10 000 steps: two objects, a reach, a grasp attempt.
std::uint64_t scripted_hash() {
  Scripted s;
  s.scene.add_object({.id = "a", .shape = sim::Shape::Box, .mass = 0.1, .at = {0.45, 0.0}});
  s.scene.add_object({.id = "b",
                      .shape = sim::Shape::Sphere,
                      .size = {0.03, 0, 0},
                      .mass = 0.2,
                      .at = {0.55, 0.2}});
  s.open_hand();
  s.move_to(Scripted::down_at(0.45, 0.0, 0.025), 3.0, 0.0);
  s.close_hand(0.3);
  const auto left = 10'000 - s.scene.steps();
  for (std::int64_t i = 0; i < left; ++i) s.scene.step();
  EXPECT_EQ(s.scene.steps(), 10'000);
  return s.scene.state_hash();
}

sim::ObjectSpec block(const std::string& id, double x, double y) {
  return {.id = id, .shape = sim::Shape::Box, .size = {0.05, 0.05, 0.05}, .at = {x, y}};
}

// What ODE refuses (a scenario's loader refuses it first) is an error the run can report, not an
// abort of the process.
TEST(Scene, WhatOdeRefusesIsAnErrorNotAnAbort) {
  Scripted s;
  sim::ObjectSpec negative = block("cube", 0.45, 0);
  negative.mass = -1;
  try {
    s.scene.add_object(negative);
    ADD_FAILURE() << "a negative mass was taken";
  } catch (const sim::PhysicsError& e) {
    EXPECT_NE(std::string(e.what()).find("the physics (ODE) failed: "), std::string::npos)
        << e.what();
  }
}

// Two objects placed in one another are found before anything runs; objects side by side are not.
TEST(Scene, ObjectsPlacedInOneAnotherAreFound) {
  Scripted s;
  s.scene.add_object(block("a", 0.45, 0));
  s.scene.add_object(block("b", 0.50, 0));  // edge to edge
  EXPECT_FALSE(s.scene.overlap(0.002).has_value());
  s.scene.add_object(block("c", 0.45, 0.03));  // 2 cm into a
  const std::optional<sim::Scene::Overlap> o = s.scene.overlap(0.002);
  ASSERT_TRUE(o.has_value());
  EXPECT_EQ(o->a, "a");
  EXPECT_EQ(o->b, "c");
  EXPECT_NEAR(o->depth, 0.02, 0.005);
}

// A physics that diverges (here: an object thrown faster than anything on the table moves)
// stops the run with what happened, instead of flying on silently.
TEST(Scene, AnObjectFasterThanAnythingOnTheTableStopsTheRun) {
  Scripted s;
  s.scene.add_object(block("a", 0.45, 0));
  s.scene.set_object_velocity("a", {0, 0, 10});
  EXPECT_NO_THROW(s.run(0.01));
  s.scene.add_object(block("falling", 0.45, 0.3));
  s.scene.set_object_velocity("falling", {0, 0, -150});  // as after 15 s off the table
  EXPECT_NO_THROW(s.run(0.01));
  s.scene.set_object_velocity("a", {0, 0, 150});
  try {
    s.run(0.01);
    ADD_FAILURE() << "an object at 150 m/s went on";
  } catch (const sim::PhysicsError& e) {
    EXPECT_NE(std::string(e.what()).find("the physics diverged: object 'a' moved at "),
              std::string::npos)
        << e.what();
  }
}

// What is pushed off the table falls to the floor and comes to rest there, not for ever.
TEST(Scene, AnObjectOffTheTableComesToRestOnTheFloor) {
  Scripted s;
  s.scene.add_object(block("a", 0.80, 0.0));  // 5 cm from the table's far edge
  s.scene.set_object_velocity("a", {1.0, 0, 0});
  s.run(3.0);
  const auto a = s.scene.object("a");
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->pose.translation().z(), sim::kFloorHeight + 0.025, 0.003);
  EXPECT_LT(a->velocity.norm(), 0.01);
}

TEST(Scene, StateHashIsIdenticalAcrossRunsAndProcesses) {
  if (std::getenv("OSM_PRINT_STATE_HASH")) {
    std::printf("state_hash=%016llx\n", static_cast<unsigned long long>(scripted_hash()));
    return;
  }
  const std::uint64_t here = scripted_hash();
  EXPECT_EQ(here, scripted_hash());
  // Another process (its own address-space layout) must reach the same state.
  const char* self = std::getenv("OSM_SIM_TEST_BIN");
  ASSERT_NE(self, nullptr);
  const std::string command = std::string("OSM_PRINT_STATE_HASH=1 ") + self +
                              " --gtest_filter=Scene.StateHashIsIdenticalAcrossRunsAndProcesses";
  std::FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[256];
  std::string found;
  while (std::fgets(line, sizeof line, pipe)) {
    const std::string l = line;
    if (l.rfind("state_hash=", 0) == 0) found = l.substr(11, 16);
  }
  pclose(pipe);
  char expect[17];
  std::snprintf(expect, sizeof expect, "%016llx", static_cast<unsigned long long>(here));
  EXPECT_EQ(found, expect);
}

}  // namespace
}  // namespace osm
