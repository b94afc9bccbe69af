// `osm run FILE --bag OUT.bag`: the run recorded as a ROS 1 bag (hal/ros/bag.hpp, docs/ros.md)
// — what the robot senses as its behaviors reach it (joint readings, fingertips, camera frames,
// every link on /tf), what its arm, hand and neck were commanded, the belief context's object
// schemas as markers (at 10 Hz and whenever one is made or deleted), what was heard and said, and
// the planner's and the outcomes' events (sim/scenario_run.hpp's narrative lines) on /rosout. Built
// with the ROS option only.
#pragma once
#include <memory>
#include <string>

#include "hal/link_tree.hpp"
#include "hal/ros/bag.hpp"
#include "tools/report/belief_markers.hpp"
#include "sim/run_observer.hpp"

namespace osm::report {

class BagRecording : public sim::RunObserver {
 public:
  // `colors`: the colour categories' training file (their markers take its mean colours).
  // hal::ros::RosError if the bag cannot be written.
  BagRecording(const std::string& path, const hal::RobotModel& model,
               const hal::ros::RosTopics& topics, SimTime tick, const std::string& colors,
               const hal::ros::BagOptions& options = {});

  void record(const Traced& event) override;
  void ticked(const Engine& engine, const hal::Robot& robot) override;
  void said(const std::string& text, double now_s) override;
  // Closes the bag; RosError if it could not be written whole.
  void finish();

 private:
  hal::ros::BagWriter bag_;
  hal::LinkTree links_;
  hal::SensorSnapshot snapshot_;
  hal::Commands commands_;
  SimTime tick_;
  Tick now_ = 0;
  BeliefMarkers markers_;
};

}  // namespace osm::report
