// thesis §4.4: the simulated Trisk's hardware — the ODE scene and the devices over it (the
// joints of the arm, the hand and the neck, the fingertip sensors, the camera, speech), with
// the faults a scenario injects into them, and nothing of the host processes. It is what a real
// robot's drivers are to a controller: sense() samples the devices for a tick, the tick's
// commands go to the devices, step() advances the physics by one tick. SimulatedTrisk
// (trisk.hpp) puts the host processes over it; the embedding example drives it through
// snapshots (tools/embedding).
#pragma once
#include <string>
#include <vector>

#include "hal/kinematics.hpp"
#include "hal/trisk_body.hpp"
#include "sim/simulated_devices.hpp"
#include "sim/fault.hpp"
#include "sim/scene.hpp"

namespace osm::sim {

// A robot starts with its arm at rest (hal::kArmHome), moved there before the scene's time 0.
struct TriskConfig {
  SceneConfig scene;
  SimTime tick = milliseconds(10);
  RenderConfig camera;
  int camera_period_ticks = 10;  // 10 frames a second at 10 ms ticks
};

class TriskHardware {
 public:
  TriskHardware(const hal::RobotModel& model, const TriskConfig& config = {});
  TriskHardware(const TriskHardware&) = delete;
  TriskHardware& operator=(const TriskHardware&) = delete;

  // The devices' readings for tick `now`, with the faults active then; a camera frame when one
  // is due.
  void sense(Tick now);
  // One tick of physics (the scene's steps), the fingertips sampled after each.
  void step();
  hal::TriskDevices devices() {
    return {arm_joints_, hand_joints_, neck_joints_, touch_, camera_, speech_};
  }

  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }
  SimCamera& camera() { return camera_; }
  SimSpeech& speech() { return speech_; }
  const SimSpeech& speech() const { return speech_; }
  // A fault in a device for a while (sim/fault.hpp); a joint fault's joint must be sensed.
  void inject(const Fault& fault) { faults_.push_back(fault); }
  // Whether `joint` is one of the arm's, the hand's or the neck's.
  bool senses_joint(const std::string& joint) const;

 private:
  SimTime tick_;
  Scene scene_;
  int parking_steps_;  // the arm was driven to its rest pose before anything else
  SimJoints arm_joints_, hand_joints_, neck_joints_;
  SimTouch touch_;
  SimSpeech speech_;
  SimCamera camera_;
  int substeps_;
  std::vector<Fault> faults_;
};

}  // namespace osm::sim
