// What a scenario run shows while it runs (thesis §1's interactions, watched): the command
// line's narrative and progress, the HTML report, the video, the ROS bag, the tests' digests.
// Each is a RunObserver given in RunOptions::observers; the runner calls them in that order.
// Every call defaults to nothing. Calls made inside the tick (record) should be quick.
#pragma once
#include <string>
#include <string_view>

#include "engine/core/engine.hpp"
#include "engine/trace/events.hpp"
#include "hal/robot.hpp"
#include "sim/judgement.hpp"

namespace osm::sim {

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Every event of the run as it happens (engine/trace/events.hpp), with its trace record.
  virtual void record(const Traced& /*event*/) {}
  // A readable line per happening (sim/scenario_run.hpp's narrative()), the results last.
  virtual void narrate(const std::string& /*line*/) {}
  // Each expectation's result when the run ends, with the line narrate() was given for it.
  virtual void expectation(const ExpectationResult& /*result*/, const std::string& /*line*/) {}
  // After every tick: the engine (its belief context) and the robot as the behaviors reach it.
  virtual void ticked(const Engine& /*engine*/, const hal::Robot& /*robot*/) {}
  // Every new camera frame, after the tick that took it.
  virtual void frame(const Engine& /*engine*/, const hal::Frame& /*frame*/,
                     const hal::Intrinsics& /*camera*/) {}
  // Once per simulated second: how far the run is (sim seconds) of how long it is.
  virtual void progress(double /*now_s*/, double /*duration_s*/) {}
  // Each of the robot's utterances as it is said, with the simulated time.
  virtual void said(const std::string& /*text*/, double /*now_s*/) {}
};

}  // namespace osm::sim
