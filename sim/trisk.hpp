// The simulated Trisk as the engine's body (Body): the simulated hardware (hardware.hpp)
// under the host processes (hal/trisk_body.hpp). sense() samples the devices and lets the host
// processes read them; actuate() sends the tick's commands and then advances the physics by one
// tick.
#pragma once
#include <string>

#include "engine/core/body.hpp"
#include "hal/robot.hpp"
#include "hal/trisk_body.hpp"
#include "sim/hardware.hpp"

namespace osm::sim {

class SimulatedTrisk : public Body {
 public:
  SimulatedTrisk(const hal::RobotModel& model, TriskConfig config = {});

  void sense(Tick now) override;
  void actuate(Tick now) override;

  TriskHardware& hardware() { return hardware_; }
  Scene& scene() { return hardware_.scene(); }
  const Scene& scene() const { return hardware_.scene(); }
  hal::Arm& arm() { return body_.arm(); }
  hal::Hand& hand() { return body_.hand(); }
  // The neck's host process parallels the arm's (§4.4.3): the same trajectory logic over the
  // pan/tilt chain, whose tool frame is the camera.
  hal::Arm& neck() { return body_.neck(); }
  SimCamera& camera() { return hardware_.camera(); }
  SimSpeech& speech() { return hardware_.speech(); }
  SimTime tick() const { return tick_; }
  // What the behaviors get: the host processes and devices, nothing of the scene.
  hal::Robot robot() { return body_.robot(); }

  void inject(const Fault& fault) { hardware_.inject(fault); }
  bool senses_joint(const std::string& joint) const { return hardware_.senses_joint(joint); }

 private:
  SimTime tick_;
  TriskHardware hardware_;
  hal::TriskBody body_;
};

}  // namespace osm::sim
