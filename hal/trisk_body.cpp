// The Trisk body over any devices — see trisk_body.hpp.
#include "hal/trisk_body.hpp"

namespace osm::hal {

JointNames joint_names(const RobotModel& model) {
  return {model.chain("torso", "tool").movable_names(),
          {"finger_1", "finger_2", "finger_3", "spread_1"},
          model.chain("torso", "camera").movable_names()};
}

TriskBody::TriskBody(const RobotModel& model, TriskDevices devices, SimTime tick)
    : model_(model),
      devices_(devices),
      arm_(devices.arm, model.chain("torso", "tool"), ArmConfig{.tick = tick}),
      hand_(devices.hand, devices.touch),
      neck_(devices.neck, model.chain("torso", "camera"), ArmConfig{.tick = tick}) {}

void TriskBody::sense(Tick) {
  arm_.sense();
  hand_.sense();
  neck_.sense();
}

void TriskBody::actuate(Tick) {
  arm_.actuate();
  hand_.actuate();
  neck_.actuate();
}

}  // namespace osm::hal
