// The simulated Trisk's robot model (sim/models/trisk.urdf), loaded once, for the tests that run
// scenarios.
#pragma once
#include <string>

#include "hal/kinematics.hpp"

namespace osm::test {

inline const hal::RobotModel& trisk_model() {
  static const hal::RobotModel m =
      hal::RobotModel::load(std::string(OSM_SOURCE_DIR) + "/sim/models/trisk.urdf");
  return m;
}

}  // namespace osm::test
