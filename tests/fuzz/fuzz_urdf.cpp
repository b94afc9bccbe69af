// libFuzzer target: any bytes as the robot's URDF model (hal/kinematics.hpp): the arm
// and neck chains the simulated Trisk builds, or a ModelError, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hal/kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const osm::hal::RobotModel m =
        osm::hal::RobotModel::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.urdf");
    m.chain("torso", "tool");
    m.chain("torso", "camera");
  } catch (const osm::hal::ModelError&) {
  }
  return 0;
}
