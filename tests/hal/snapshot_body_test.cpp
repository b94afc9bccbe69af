// The embedding seam (hal/snapshot_body.hpp): a controller that feeds sensor snapshots and sends
// the commands gets the very run the simulator's own body gives, and bad snapshots are refused
// with the device named.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "behaviors/trisk.hpp"
#include "engine/planning/planning.hpp"
#include "hal/snapshot_body.hpp"
#include "sim/hardware.hpp"
#include "sim/trisk.hpp"

namespace osm::hal {
namespace {

const std::string kRoot = OSM_SOURCE_DIR;

const RobotModel& model() {
  static const RobotModel m = RobotModel::load(kRoot + "/sim/models/trisk.urdf");
  return m;
}

void place_blocks(sim::Scene& scene) {
  for (auto [color, y] : {std::pair{"red", 0.12}, {"green", -0.12}}) {
    sim::ObjectSpec block;
    block.id = block.color = color;
    block.at = {0.45, y};
    scene.add_object(block);
  }
}

constexpr Tick kTicks = 700, kRequestAt = 150;
const char* const kRequest = "touch the green block";

struct RunResult {
  std::uint64_t trace_hash = 0;
  std::vector<std::string> said;
};

// Trisk started on `body` (the engine's), the social and collision motivations only.
void start(Engine& engine, Planning& planning, Robot robot) {
  behaviors::start_trisk(engine, robot, kRoot + "/behaviors", &planning, {"collision", "social"});
}

RunResult through_the_simulators_body() {
  sim::SimulatedTrisk trisk(model());
  place_blocks(trisk.scene());
  Engine engine;
  engine.attach(&trisk);
  Planning planning(engine);
  start(engine, planning, trisk.robot());
  for (Tick t = 0; t < kTicks; ++t) {
    if (t == kRequestAt) trisk.speech().hear(kRequest);
    engine.tick();
  }
  return {engine.trace().hash(), trisk.speech().spoken()};
}

RunResult through_snapshots() {
  sim::TriskHardware robot(model());
  place_blocks(robot.scene());
  SnapshotBody body(model(), robot.devices().camera.intrinsics());
  Engine engine;
  engine.attach(&body);
  Planning planning(engine);
  start(engine, planning, body.robot());
  SensorSnapshot snapshot = sized_snapshot(model());
  for (Tick t = 0; t < kTicks; ++t) {
    if (t == kRequestAt) robot.speech().hear(kRequest);
    robot.sense(engine.now());
    read(robot.devices(), snapshot.frame.taken, snapshot);
    body.feed(snapshot);
    engine.tick();
    for (double x : body.commands().arm.target) EXPECT_TRUE(std::isfinite(x));
    send(body.commands(), robot.devices());
    robot.step();
  }
  return {engine.trace().hash(), robot.speech().spoken()};
}

TEST(SnapshotBody, AControllerFeedingSnapshotsGetsTheSimulatorsOwnRunByteForByte) {
  const RunResult own = through_the_simulators_body();
  const RunResult fed = through_snapshots();
  ASSERT_FALSE(own.said.empty());  // the request was heard and answered
  EXPECT_EQ(own.said.front(), "okay");
  EXPECT_EQ(fed.said, own.said);
  EXPECT_EQ(fed.trace_hash, own.trace_hash);
}

TEST(SnapshotBody, ASnapshotOfTheWrongSizeIsRefusedNamingTheDevice) {
  SnapshotBody body(model(), {});
  SensorSnapshot s = sized_snapshot(model());
  s.arm.q.pop_back();
  try {
    body.feed(s);
    FAIL() << "fed a five-joint arm state";
  } catch (const LogicError& e) {
    EXPECT_NE(std::string(e.what()).find("the arm has 6 joints"), std::string::npos) << e.what();
  }
  s = sized_snapshot(model());
  s.frame.width = 4;
  s.frame.height = 2;
  s.frame.taken = 0;
  s.frame.rgb.resize(10);
  EXPECT_THROW(body.feed(s), LogicError);
}

TEST(SnapshotBody, WhatTheRobotSaysIsInTheCommandsOfTheTickItWasSaidOnly) {
  SnapshotBody body(model(), {});
  body.feed(sized_snapshot(model()));
  body.sense(0);
  body.robot().speech.say("hello");
  body.actuate(0);
  ASSERT_EQ(body.commands().said.size(), 1u);
  EXPECT_EQ(body.commands().said[0], "hello");
  EXPECT_EQ(body.commands().arm.target.size(), 6u);  // the arm held where it is
  body.sense(1);
  body.actuate(1);
  EXPECT_TRUE(body.commands().said.empty());
}

TEST(SnapshotBody, ABodyNeverFedCommandsNothing) {
  SnapshotBody body(model(), {});
  for (Tick t = 0; t < 3; ++t) body.sense(t), body.actuate(t);
  EXPECT_TRUE(body.commands().arm.target.empty());
  EXPECT_TRUE(body.commands().hand.target.empty());
  EXPECT_TRUE(body.commands().neck.target.empty());
  body.feed(sized_snapshot(model()));
  body.sense(3), body.actuate(3);
  EXPECT_EQ(body.commands().arm.target, std::vector<double>(6, 0.0));  // holds where it is
}

TEST(SnapshotBody, WhatThePersonSaidIsHeardOnce) {
  SnapshotBody body(model(), {});
  SensorSnapshot s = sized_snapshot(model());
  s.heard = {"touch the red block"};
  body.feed(s);
  s.heard.clear();
  body.feed(s);
  EXPECT_EQ(body.robot().speech.heard(), std::vector<std::string>{"touch the red block"});
  EXPECT_TRUE(body.robot().speech.heard().empty());
}

}  // namespace
}  // namespace osm::hal
