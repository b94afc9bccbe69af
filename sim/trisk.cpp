// The simulated Trisk — see trisk.hpp.
#include "sim/trisk.hpp"

#include <cmath>

namespace osm::sim {
namespace {

// Drives the arm to its rest pose and lets it settle; returns the steps taken.
int park(Scene& scene, const hal::Chain& arm) {
  const std::vector<std::string> joints = arm.movable_names();
  for (std::size_t j = 0; j < joints.size(); ++j)
    scene.actuator(joints[j]).target = hal::kArmHome[j];
  const int steps = static_cast<int>(std::lround(2.5 / scene.config().step_s));
  for (int i = 0; i < steps; ++i) scene.step();
  return steps;
}

}  // namespace

SimulatedTrisk::SimulatedTrisk(const hal::RobotModel& model, TriskConfig config)
    : config_(config),
      model_(model),
      scene_(model, config.scene),
      parking_steps_(park(scene_, model.chain("torso", "tool"))),
      arm_joints_(scene_, model.chain("torso", "tool").movable_names()),
      hand_joints_(scene_, {"finger_1", "finger_2", "finger_3", "spread_1"}),
      neck_joints_(scene_, {"neck_pan", "neck_tilt"}),
      touch_(scene_),
      camera_(config.camera, config.camera_period_ticks, config.scene.seed),
      arm_(arm_joints_, model.chain("torso", "tool"), hal::ArmConfig{.tick = config.tick}),
      hand_(hand_joints_, touch_),
      neck_(neck_joints_, model.chain("torso", "camera"), hal::ArmConfig{.tick = config.tick}),
      substeps_(static_cast<int>(
          std::lround(static_cast<double>(config.tick) / 1e6 / config.scene.step_s))) {}

void SimulatedTrisk::fault_camera(double from_s, double until_s, bool dropout) {
  camera_faults_.push_back({from_s, until_s, dropout});
}

void SimulatedTrisk::sense(Tick now) {
  arm_.sense();
  hand_.sense();
  neck_.sense();
  const double t = static_cast<double>(now * config_.tick) / 1e6;
  double noise = 1.0;
  for (const CameraFault& f : camera_faults_) {
    if (t < f.from_s || t >= f.until_s) continue;
    if (f.dropout) return;  // no frame while the camera is out
    noise = 20.0;
  }
  camera_.capture(scene_, now, noise);
}

void SimulatedTrisk::actuate(Tick) {
  arm_.actuate();
  hand_.actuate();
  neck_.actuate();
  touch_.reset();
  for (int i = 0; i < substeps_; ++i) {
    scene_.step();
    touch_.sample();
  }
}

}  // namespace osm::sim
