// The simulated Trisk — see trisk.hpp.
#include "sim/trisk.hpp"

#include <algorithm>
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
      touch_(scene_, config.scene.seed ^ 0x70c4u),
      camera_(config.camera, config.camera_period_ticks, config.scene.seed),
      arm_(arm_joints_, model.chain("torso", "tool"), hal::ArmConfig{.tick = config.tick}),
      hand_(hand_joints_, touch_),
      neck_(neck_joints_, model.chain("torso", "camera"), hal::ArmConfig{.tick = config.tick}),
      substeps_(static_cast<int>(
          std::lround(static_cast<double>(config.tick) / 1e6 / config.scene.step_s))) {}

bool SimulatedTrisk::senses_joint(const std::string& joint) const {
  for (const SimJoints* g : {&arm_joints_, &hand_joints_, &neck_joints_}) {
    if (std::find(g->names().begin(), g->names().end(), joint) != g->names().end()) return true;
  }
  return false;
}

void SimulatedTrisk::sense(Tick now) {
  const double t = static_cast<double>(now * config_.tick) / 1e6;
  bool dropout = false, spikes = false;
  double noise = 1.0;
  for (const Fault& f : faults_) {
    if (!f.active(t)) continue;
    dropout |= f.kind == FaultKind::CameraDropout;
    spikes |= f.kind == FaultKind::ForceSpikes;
    if (f.kind == FaultKind::NoiseBurst) noise = 20.0;
  }
  for (SimJoints* group : {&arm_joints_, &hand_joints_, &neck_joints_}) {
    for (std::size_t i = 0; i < group->names().size(); ++i) {
      SimJoints::Reading r = SimJoints::Reading::Good;
      for (const Fault& f : faults_) {
        if (!f.active(t) || f.joint != group->names()[i]) continue;
        r = f.kind == FaultKind::JointNaN ? SimJoints::Reading::NaN : SimJoints::Reading::Frozen;
      }
      group->set_reading(i, r);
    }
  }
  touch_.spikes(spikes);
  arm_.sense();
  hand_.sense();
  neck_.sense();
  if (!dropout) camera_.capture(scene_, now, noise);  // no frame while the camera is out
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
