// `osm run --bag` — see bag.hpp.
#include "tools/cli/bag.hpp"

#include <cstdio>
#include <exception>

#include "engine/core/engine.hpp"

#include "tools/cli/data.hpp"
#include "tools/cli/ros.hpp"
#ifdef OSM_ROS
#include "tools/report/bag.hpp"
#endif

namespace osm::cli {

#ifdef OSM_ROS

namespace {

class Recording : public RunBag {
 public:
  Recording(const std::string& path, const hal::RobotModel& model, const std::string& topics,
            const hal::ros::BagOptions& options)
      : bag_(path, model, hal::ros::load_topics(topics), EngineConfig{}.tick_period,
             behaviors_dir() + "/vision/colors.train", options) {}
  sim::RunObserver* observer() override { return &bag_; }
  bool finish() override {
    try {
      bag_.finish();
      return true;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "osm run: --bag: %s\n", e.what());
      return false;
    }
  }

 private:
  report::BagRecording bag_;
};

}  // namespace

std::unique_ptr<RunBag> record_bag(const std::string& path, const hal::RobotModel& model,
                                   const std::string& topics_file, const BagImages& images) {
  hal::ros::BagOptions options;
  options.images = images.kind == "raw"    ? hal::ros::BagOptions::Images::Raw
                   : images.kind == "none" ? hal::ros::BagOptions::Images::None
                                           : hal::ros::BagOptions::Images::Compressed;
  options.image_rate_hz = images.rate_hz;
  try {
    return std::make_unique<Recording>(
        path, model, topics_file.empty() ? default_topics_file() : topics_file, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "osm run: --bag: %s\n", e.what());
    return nullptr;
  }
}

#else

std::unique_ptr<RunBag> record_bag(const std::string&, const hal::RobotModel&, const std::string&,
                                   const BagImages&) {
  std::fputs(
      "osm run: --bag: this osm was built without ROS (meson option ros; tools/setup.sh "
      "installs roscpp and rosbag)\n",
      stderr);
  return nullptr;
}

#endif

}  // namespace osm::cli
