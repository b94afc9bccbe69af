// Running a scenario (thesis chapter 1's interactions as reproducible tests): the engine with
// the simulated Trisk as its body, the scenario's objects in the scene, its events fired at
// their time or when their condition first holds, and its expectations checked every tick
// against ground truth (what the hand touched, where objects are) and the robot's belief. Only
// this layer reads both.
#pragma once
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/base/errors.hpp"
#include "engine/planning/planning.hpp"
#include "hal/kinematics.hpp"
#include "sim/judgement.hpp"
#include "sim/run_observer.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_world.hpp"

namespace osm::sim {

// Puts the robot's behaviors on the engine (the runner knows none itself); what it returns is
// kept alive until the engine and its processes are gone.
using InstallBehaviors =
    std::function<std::shared_ptr<void>(Engine&, Planning&, ScenarioWorld&, const Scenario&)>;

struct RunOptions {
  std::optional<std::uint32_t> seed;  // overrides the scenario's
  std::FILE* trace = nullptr;         // JSON Lines trace
  // Who watches the run (run_observer.hpp), called in this order. The earlier runs of an
  // `after:` chain are narrated only.
  std::vector<RunObserver*> observers;
  std::string frames;  // a folder: every camera frame is written there as PNG (frame-TICK.png)
  InstallBehaviors install;  // none: the body and the world alone
  // The world each run takes place in; none: the simulator in this process
  // (SimulatedWorld). sim/ros's puts it in the simulator node's process, over ROS.
  MakeWorld world;
  // Speech from audio: the words a recognizer hears in a say_audio event's WAV file
  // (hal/speech; tools/cli sets it when built with speech). Without it such a scenario is
  // refused before it runs.
  std::function<std::string(const std::string& wav)> listen;
  // A run whose trace grows past this ends with a RunLimitError (before it fills a disk).
  std::uint64_t max_trace_bytes = std::uint64_t{512} << 20;
  // The scenario's outcome store (`history:`) read from a private copy, the file itself never
  // written (osm replay: looking at a run again changes nothing of the user's).
  bool private_store = false;
};

// A run stopped at a limit of RunOptions; says which, at what simulated time.
class RunLimitError : public osm::RuntimeError {
 public:
  using osm::RuntimeError::RuntimeError;
};

struct RunReport {
  std::vector<ExpectationResult> results;
  std::uint64_t trace_hash = 0;
  std::uint64_t trace_events = 0;
  std::vector<std::string> said;  // the robot's speech output
  using Touch = sim::Touch;
  std::vector<Touch> touched;  // what the hand touched first, in order, and when
  std::vector<Fall> fell;      // what fell off the table, in order, and when
  // Where each object is at the end: ground truth, for the checks and benchmarks only.
  std::vector<GroundTruth::Object> rest;
  bool all_met() const;
};

// The narrative line for an event a reader should see — plan changes, outcomes, new, merged,
// deleted and resolved schemas — stamped with its sim time (`tick` µs a tick); nothing for the
// rest.
std::optional<std::string> narrative(Tick at, const TraceEvent& event, SimTime tick);

RunReport run_scenario(const Scenario& scenario, const hal::RobotModel& model,
                       const RunOptions& options = {});

}  // namespace osm::sim
