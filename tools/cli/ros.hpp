// What `osm run FILE --hal ros` needs of ROS (tools/cli/ros.cpp): the robot in this
// process, the simulator in an `osm sim-node` it starts (or one already running elsewhere).
#pragma once
#include <memory>
#include <string>
#include <string_view>

#include "sim/run_observer.hpp"
#include "sim/scenario_world.hpp"

namespace osm::cli {

struct RosOptions {
  bool on = false;            // --hal ros (the default: --hal sim)
  std::string topics;         // --topics FILE; empty: hal/ros/topics.yaml
  bool external_sim = false;  // --sim-node external: do not start one
  int wait_ms = 10'000;       // --ros-wait-ms N: the longest a tick waits for the other end
};

// The default topics file.
std::string default_topics_file();

// ROS for one `osm run`: starts the simulator node (a child process, stopped and reaped when
// this ends), joins the ROS graph and links to the node; its observer publishes the belief's
// object schemas live on osm/belief for rviz (hal/ros/bridge.hpp's BeliefPublisher). Throws hal::ros::RosError (no master,
// a bad topics file) or std::runtime_error when this osm was built without ROS.
class RosRun {
 public:
  explicit RosRun(const RosOptions& options);
  ~RosRun();
  RosRun(const RosRun&) = delete;
  RosRun& operator=(const RosRun&) = delete;
  sim::MakeWorld worlds();
  sim::RunObserver* observer();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace osm::cli
