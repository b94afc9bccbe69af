// The simulated Trisk's hardware — see hardware.hpp.
#include "sim/hardware.hpp"

#include <algorithm>
#include <cmath>

#include "hal/robot.hpp"

namespace osm::sim {
namespace {

// Drives the arm to its rest pose and lets it settle; returns the steps taken.
int park(Scene& scene, const std::vector<std::string>& arm) {
  for (std::size_t j = 0; j < arm.size(); ++j) scene.actuator(arm[j]).target = hal::kArmHome[j];
  const int steps = static_cast<int>(std::lround(2.5 / scene.config().step_s));
  for (int i = 0; i < steps; ++i) scene.step();
  return steps;
}

}  // namespace

TriskHardware::TriskHardware(const hal::RobotModel& model, const TriskConfig& config)
    : tick_(config.tick),
      scene_(model, config.scene),
      parking_steps_(park(scene_, hal::joint_names(model).arm)),
      arm_joints_(scene_, hal::joint_names(model).arm),
      hand_joints_(scene_, hal::joint_names(model).hand),
      neck_joints_(scene_, hal::joint_names(model).neck),
      touch_(scene_, config.scene.seed ^ 0x70c4u),
      camera_(config.camera, config.camera_period_ticks, config.scene.seed),
      substeps_(static_cast<int>(
          std::lround(static_cast<double>(config.tick) / 1e6 / config.scene.step_s))) {}

bool TriskHardware::senses_joint(const std::string& joint) const {
  for (const SimJoints* g : {&arm_joints_, &hand_joints_, &neck_joints_}) {
    if (std::find(g->names().begin(), g->names().end(), joint) != g->names().end()) return true;
  }
  return false;
}

void TriskHardware::sense(Tick now) {
  const double t = static_cast<double>(now * tick_) / 1e6;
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
  if (!dropout) camera_.capture(scene_, now, noise);  // no frame while the camera is out
}

void TriskHardware::step() {
  touch_.reset();
  for (int i = 0; i < substeps_; ++i) {
    scene_.step();
    touch_.sample();
  }
}

}  // namespace osm::sim
