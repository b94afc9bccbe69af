// A scenario's world in another process — the simulator node (sim_node.hpp) — over
// ROS. The engine sees it through the HAL's topics alone (hal/ros/ros_body.hpp, in lockstep),
// the runner fires events into it and reads its ground truth over the harness's two topics
// (protocol.hpp). A run gives the trace it gives with the simulator in the runner's process.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "hal/ros/bridge.hpp"
#include "hal/ros/ros_body.hpp"
#include "sim/ros/protocol.hpp"
#include "sim/scenario_world.hpp"

namespace osm::sim::ros {

// The link to a simulator node: its topics, one a process, for all the runs of a scenario
// chain (and the Graph must be joined first).
class SimulatorLink {
 public:
  SimulatorLink(hal::ros::RosTopics topics, hal::ros::Wait wait);
  // RunOptions::world: each run in the node.
  MakeWorld worlds();

 private:
  friend class RemoteWorld;
  hal::ros::RobotEnd& end(const hal::RobotModel& model, SimTime tick);

  hal::ros::RosTopics topics_;
  hal::ros::Wait wait_;
  hal::ros::TextLink control_;
  std::unique_ptr<hal::ros::RobotEnd> end_;  // made for the first run's robot
  std::vector<std::string> joints_;          // its joints, which every run's robot must have
};

class RemoteWorld : public ScenarioWorld, private Body {
 public:
  // Starts the run in the node; a RosError names what went wrong (the node's own errors too).
  RemoteWorld(SimulatorLink& link, const Scenario& scenario, const hal::RobotModel& model,
              std::uint32_t seed);
  ~RemoteWorld() override;
  RemoteWorld(const RemoteWorld&) = delete;
  RemoteWorld& operator=(const RemoteWorld&) = delete;

  Body& body() override { return *this; }
  hal::Robot robot() override { return body_->robot(); }
  void fire(std::size_t index, const std::string& heard, double now_s) override;

 private:
  void sense(Tick now) override;
  void actuate(Tick now) override;
  void receive_world(Tick tick);

  SimulatorLink& link_;
  std::vector<Fired> fired_;  // this tick's, until it begins
  std::unique_ptr<hal::ros::RosBody> body_;
};

}  // namespace osm::sim::ros
