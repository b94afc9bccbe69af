// The simulated Trisk as the engine's body (hal::Body): the ODE scene, the simulated devices,
// and the host-side arm and hand over them. sense() reads every device; actuate() sends the
// tick's commands and then advances the physics by one tick.
#pragma once
#include <memory>

#include "hal/arm.hpp"
#include "hal/body.hpp"
#include "hal/hand.hpp"
#include "hal/kinematics.hpp"
#include "sim/devices.hpp"
#include "sim/scene.hpp"

namespace osm::sim {

struct TriskConfig {
  SceneConfig scene;
  SimTime tick = milliseconds(10);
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
  SimSpeech& speech() { return speech_; }
  SimTime tick() const { return config_.tick; }

  // Camera faults, in sim seconds: a dropout (no frames) or a burst of heavy pixel noise.
  void fault_camera(double from_s, double until_s, bool dropout);
  struct CameraFault {
    double from_s, until_s;
    bool dropout;
  };
  const std::vector<CameraFault>& camera_faults() const { return camera_faults_; }

 private:
  TriskConfig config_;
  Scene scene_;
  SimJoints arm_joints_, hand_joints_;
  SimTouch touch_;
  SimSpeech speech_;
  hal::Arm arm_;
  hal::Hand hand_;
  int substeps_;
  std::vector<CameraFault> camera_faults_;
};

}  // namespace osm::sim
