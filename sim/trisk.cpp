// The simulated Trisk — see trisk.hpp.
#include "sim/trisk.hpp"

#include <cmath>

namespace osm::sim {

SimulatedTrisk::SimulatedTrisk(const hal::RobotModel& model, TriskConfig config)
    : config_(config),
      scene_(model, config.scene),
      arm_joints_(scene_, model.chain("torso", "tool").movable_names()),
      hand_joints_(scene_, {"finger_1", "finger_2", "finger_3", "spread_1"}),
      touch_(scene_),
      arm_(arm_joints_, model.chain("torso", "tool"), hal::ArmConfig{.tick = config.tick}),
      hand_(hand_joints_, touch_),
      substeps_(static_cast<int>(
          std::lround(static_cast<double>(config.tick) / 1e6 / config.scene.step_s))) {}

void SimulatedTrisk::fault_camera(double from_s, double until_s, bool dropout) {
  camera_faults_.push_back({from_s, until_s, dropout});
}

void SimulatedTrisk::sense(Tick) {
  arm_.sense();
  hand_.sense();
}

void SimulatedTrisk::actuate(Tick) {
  arm_.actuate();
  hand_.actuate();
  touch_.reset();
  for (int i = 0; i < substeps_; ++i) {
    scene_.step();
    touch_.sample();
  }
}

}  // namespace osm::sim
