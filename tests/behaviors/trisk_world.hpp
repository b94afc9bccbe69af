// The behaviors tests' world: the simulated Trisk as the engine's body and the Trisk behaviors
// started on it — without planning (the senses alone), or with planning and the motivations
// named. The arm and hand can also be driven through the HAL directly, as a controller outside
// the planner would.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "behaviors/trisk.hpp"
#include "sim/trisk.hpp"

namespace osm::behaviors {

inline const std::string kSource = OSM_SOURCE_DIR;

struct TriskWorld : ::testing::Test {
  hal::RobotModel model = hal::RobotModel::load(kSource + "/sim/models/trisk.urdf");
  sim::SimulatedTrisk body{model};
  std::shared_ptr<Trisk> trisk;  // outlives the engine: its processes use it to the end
  Engine engine;
  std::unique_ptr<Planning> planning;  // gone before the engine

  // Starts the behaviors; with motivations, on a planning perspective running them.
  void start(const std::vector<std::string>& motivations = {}) {
    engine.attach(&body);
    if (!motivations.empty()) planning = std::make_unique<Planning>(engine);
    trisk = start_trisk(engine, body.robot(), kSource + "/behaviors", planning.get(),
                        motivations);
  }
  void run(double seconds) {
    const int ticks = static_cast<int>(std::lround(seconds * 100));
    for (int i = 0; i < ticks; ++i) engine.tick();
  }
  void until_done(const hal::CommandState& c) {
    for (int i = 0; i < 500 && c.running(); ++i) engine.tick();
  }
  // The open hand over (x, y), fingers along x, then down to a grasp's height above the table.
  void lower_open_hand(double x, double y) {
    until_done(body.robot().hand.open());
    until_done(body.robot().arm.move_to(hal::from_above({x, y, 0.16}, 0.0), seconds(2)));
    until_done(body.robot().arm.move_to(hal::from_above({x, y, 0.03}, 0.0), seconds(1)));
    ASSERT_TRUE(body.robot().arm.command().done()) << body.robot().arm.command().reason;
  }
};

}  // namespace osm::behaviors
