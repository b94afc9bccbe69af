// The simulated Trisk as the engine's body (hal::Body): the ODE scene, the simulated devices,
// and the host-side arm and hand over them. sense() reads every device; actuate() sends the
// tick's commands and then advances the physics by one tick.
#pragma once
#include <array>
#include <memory>

#include "hal/arm.hpp"
#include "hal/body.hpp"
#include "hal/hand.hpp"
#include "hal/kinematics.hpp"
#include "hal/robot.hpp"
#include "sim/devices.hpp"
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

class SimulatedTrisk : public hal::Body {
 public:
  SimulatedTrisk(const hal::RobotModel& model, TriskConfig config = {});

  void sense(Tick now) override;
  void actuate(Tick now) override;

  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }
  hal::Arm& arm() { return arm_; }
  hal::Hand& hand() { return hand_; }
  // The neck's host process parallels the arm's (§4.4.3): the same trajectory logic over the
  // pan/tilt chain, whose tool frame is the camera.
  hal::Arm& neck() { return neck_; }
  SimCamera& camera() { return camera_; }
  SimSpeech& speech() { return speech_; }
  SimTime tick() const { return config_.tick; }
  // What the behaviors get: the host processes and devices, nothing of the scene.
  hal::Robot robot() { return {arm_, hand_, neck_, camera_, touch_, speech_, model_}; }

  // A fault in a device for a while (sim/fault.hpp); a joint fault's joint must be sensed.
  void inject(const Fault& fault) { faults_.push_back(fault); }
  // Whether `joint` is one of the arm's, the hand's or the neck's.
  bool senses_joint(const std::string& joint) const;

 private:
  TriskConfig config_;
  const hal::RobotModel& model_;
  Scene scene_;
  int parking_steps_;  // the arm was driven to its rest pose before anything else
  SimJoints arm_joints_, hand_joints_, neck_joints_;
  SimTouch touch_;
  SimSpeech speech_;
  SimCamera camera_;
  hal::Arm arm_;
  hal::Hand hand_;
  hal::Arm neck_;
  int substeps_;
  std::vector<Fault> faults_;
};

}  // namespace osm::sim
