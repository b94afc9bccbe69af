// `osm run FILE --bag OUT.bag` (tools/cli/bag.cpp): the run recorded as a ROS 1 bag
// (tools/report/bag.hpp), in a build with ROS.
#pragma once
#include <memory>
#include <string>

#include "hal/kinematics.hpp"
#include "sim/run_observer.hpp"

namespace osm::cli {

// What the bag holds of the camera (hal/ros/bag.hpp's BagOptions).
struct BagImages {
  std::string kind = "compressed";  // compressed, raw or none
  double rate_hz = 0;               // the most images a simulated second; 0: every frame
};

class RunBag {
 public:
  virtual ~RunBag() = default;
  virtual sim::RunObserver* observer() = 0;
  // Closes the bag; false (and a message on stderr) if it could not be written whole.
  virtual bool finish() = 0;
};

// The bag at `path` with the topics of `topics_file` (empty: hal/ros/topics.yaml); nullptr,
// with the reason on stderr, if it cannot be written or this osm was built without ROS.
std::unique_ptr<RunBag> record_bag(const std::string& path, const hal::RobotModel& model,
                                   const std::string& topics_file, const BagImages& images = {});

}  // namespace osm::cli
