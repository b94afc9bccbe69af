// The HAL backend over ROS 1 — see ros_body.hpp.
#include "hal/ros/ros_body.hpp"

#include <urdf_model/model.h>

#include "hal/trisk_body.hpp"

namespace osm::hal::ros {

JointLimits joint_limits(const RobotModel& model) {
  const JointNames names = joint_names(model);
  JointLimits limits;
  for (auto [device, into] : {std::pair{&names.arm, &limits.arm},
                              {&names.hand, &limits.hand},
                              {&names.neck, &limits.neck}}) {
    for (const std::string& name : *device) {
      const urdf::JointConstSharedPtr joint = model.urdf().getJoint(name);
      JointLimit l;
      l.continuous = !joint || !joint->limits || joint->type == urdf::Joint::CONTINUOUS;
      if (joint && joint->limits) {
        l.lower = joint->limits->lower;
        l.upper = joint->limits->upper;
        l.effort = joint->limits->effort;
      }
      into->push_back(l);
    }
  }
  return limits;
}

RosBody::RosBody(const RobotModel& model, RobotEnd& end, Intrinsics camera, Pace pace, SimTime tick,
                 Wait wait)
    : end_(end),
      pace_(pace),
      wait_(wait),
      snapshot_(sized_snapshot(model)),
      body_(model, camera, tick) {}

void RosBody::sense(Tick now) {
  if (pace_ == Pace::Lockstep) {
    end_.sensed(now, snapshot_, wait_);
  } else {
    end_.latest(now, snapshot_);
  }
  body_.feed(snapshot_);
  body_.sense(now);
}

void RosBody::actuate(Tick now) {
  body_.actuate(now);
  end_.command(now, body_.commands(), pace_ == Pace::Lockstep, wait_);
}

}  // namespace osm::hal::ros
