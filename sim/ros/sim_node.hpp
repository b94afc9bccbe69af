// Thesis §4.2–4.3: the simulator node — the ODE scene and the simulated devices of
// a scenario run (sim/hardware.hpp) in a process of their own, exposed over the same ROS topics
// as a real Trisk's drivers would be (hal/ros/bridge.hpp, in lockstep), with the scenario
// harness's control and ground truth (protocol.hpp). `osm sim-node` runs it; `osm run FILE
// --hal ros` starts one. Free-running, it runs one scenario's scene on the wall clock.
#pragma once
#include <cstdio>
#include <functional>

#include "hal/kinematics.hpp"
#include "hal/ros/bridge.hpp"
#include "sim/scenario.hpp"

namespace osm::sim::ros {

// The robot model a scenario names (tools/cli's scenario_model).
using ModelOf = std::function<hal::RobotModel(const Scenario&)>;

// The robot model as robot_state_publisher and rviz read it: the URDF's text as the parameter
// robot_description, in the node's namespace. Done for every run, and by `osm sim-node` for
// its default model when it starts. The Graph must be joined first.
void describe(const hal::RobotModel& model);

// Answers one run after another (a run's failure ends that run, not the node) until ROS shuts
// down; a line per run and per failure to `log`. The Graph must be joined first.
void serve(const hal::ros::RosTopics& topics, const ModelOf& model_of, hal::ros::Wait wait,
           std::FILE* log);

// Free-running: the scenario's scene and its timed (`at:`) events on the wall clock at the tick
// rate for `seconds`, over the HAL's topics, for an engine on a clock of its own (a controller
// over hal::ros::RosBody: tools/embedding/ros_controller.cpp). It publishes from the start,
// whether or not anything listens; a tick that runs late puts the simulated time behind the wall
// clock (no burst of ticks to catch up). Logs what the robot says and, at the end, how many ticks
// ran late and what the hand touched.
void run_free(const hal::ros::RosTopics& topics, const Scenario& scenario,
              const hal::RobotModel& model, double seconds, hal::ros::Wait wait, std::FILE* log);

}  // namespace osm::sim::ros
