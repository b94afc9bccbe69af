// Running a scenario (thesis chapter 1's interactions as reproducible tests) over a world: the
// scenario runner (scenario_run.hpp) fires the scenario's events into the world and checks its
// expectations against the world's ground truth, while the engine sees it through the body
// alone. The simulator runs in the runner's process (SimulatedWorld), or in another one over
// ROS (sim/ros: the scene in `osm sim-node`); both apply events and take the ground truth with
// the functions here, so a run gives the same trace either way.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/body.hpp"
#include "hal/kinematics.hpp"
#include "hal/robot.hpp"
#include "sim/hardware.hpp"
#include "sim/scenario.hpp"
#include "sim/trisk.hpp"

namespace osm::sim {

// What the scenario's checks read of the world after a tick (never the robot's behaviors).
struct GroundTruth {
  struct Object {
    std::string id;
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    double yaw = 0;     // its turn about the vertical (rad, counterclockwise seen from above)
    double bottom = 0;  // its lowest point above the table top (m)
  };
  std::vector<Object> objects;
  std::vector<std::string> hand_contacts;          // the objects the hand touches
  Eigen::Vector3d tool = Eigen::Vector3d::Zero();  // where the hand's tool frame is
  std::vector<std::string> spoken;                 // everything the robot has said
  std::uint64_t physics = 0;                       // Scene::state_hash

  const Object* object(const std::string& id) const;
};

class ScenarioWorld {
 public:
  virtual ~ScenarioWorld() = default;
  virtual Body& body() = 0;        // what the engine attaches
  virtual hal::Robot robot() = 0;  // what the behaviors get
  // The scenario's event `index` at `now_s`, before the tick; a say_audio event with the words
  // the recognizer heard.
  virtual void fire(std::size_t index, const std::string& heard, double now_s) = 0;
  // Before the first tick, and after each.
  const GroundTruth& truth() const { return truth_; }

 protected:
  GroundTruth truth_;
};

// The world a run of `scenario` with `seed` takes place in (RunOptions::world).
using MakeWorld = std::function<std::unique_ptr<ScenarioWorld>(
    const Scenario& scenario, const hal::RobotModel& model, std::uint32_t seed)>;

// The simulated Trisk for a scenario: its seed, its camera and the camera's rate.
TriskConfig trisk_config(const Scenario& scenario, std::uint32_t seed);
// The scenario's objects (with `seed`: a board's layout) placed in `scene`; a ScenarioError if
// one lies off the table top or two overlap where they are placed (the physics would throw them
// apart).
void place_objects(const Scenario& scenario, std::uint32_t seed, Scene& scene);
// An event (not say_audio's decoding: `heard` is what it heard) done to the simulated hardware;
// what it adds or moves goes through place_objects' checks where it lands, a ScenarioError
// naming the scenario `file`, the event's line and the time.
void apply(const Event& event, const std::string& file, const std::string& heard,
           TriskHardware& hardware, double now_s);
// The ground truth of the simulated hardware, into `truth` (keeping its storage).
void observe(const TriskHardware& hardware, GroundTruth& truth);

// The simulator in the runner's process, the scenario's objects placed.
class SimulatedWorld : public ScenarioWorld, private Body {
 public:
  SimulatedWorld(const Scenario& scenario, const hal::RobotModel& model, std::uint32_t seed);
  Body& body() override { return *this; }
  hal::Robot robot() override { return trisk_.robot(); }
  void fire(std::size_t index, const std::string& heard, double now_s) override;

 private:
  void sense(Tick now) override { trisk_.sense(now); }
  void actuate(Tick now) override;

  const Scenario& scenario_;
  SimulatedTrisk trisk_;
};

}  // namespace osm::sim
