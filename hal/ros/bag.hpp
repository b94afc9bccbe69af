// A run recorded as a ROS 1 bag (Debian's rosbag library), for rqt_bag, `rosbag play` and
// Foxglove Studio (docs/ros.md): the readings on the topics a driver would publish them on
// (topics.yaml: joint states, camera images and CameraInfo, fingertip wrenches and contacts,
// speech heard and said), the commands the engine sent on the command topics
// (trajectory_msgs/JointTrajectory, as over ROS), /tf (every link, hal/link_tree.hpp), the robot's
// belief — each object schema a visualization_msgs/Marker on /osm/belief (a cube at its location,
// its size and colour; a text marker with its categories), deleted when the schema is — and the
// planner's and the outcomes' events as rosgraph_msgs/Log on /rosout. Every message is stamped
// and recorded at its simulated time (tick × the tick period), so `rosbag play --clock`
// replays the run on sim time. Like every output, it is written beside the target and renamed
// over it once whole (a failed write leaves the target as it was; a device is written in place).
// Images go as JPEG (sensor_msgs/CompressedImage on IMAGE/compressed, image_transport's
// convention) unless asked raw, and the bag's chunks are LZ4-compressed.
// Compiled as C++17, like the bridge; this header is plain C++.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/base/time.hpp"
#include "hal/link_transform.hpp"
#include "hal/ros/schema_marker.hpp"
#include "hal/ros/topics.hpp"
#include "hal/snapshot.hpp"

namespace osm::hal::ros {

inline const char* const kBeliefTopic = "/osm/belief";
inline const char* const kLogTopic = "/rosout";

// What a bag holds of the camera.
struct BagOptions {
  enum class Images { Raw, Compressed, None };
  Images images = Images::Compressed;
  double image_rate_hz = 0;  // the most images a simulated second; 0: every frame
  int jpeg_quality = 80;     // compressed_image_transport's default
};

class BagWriter {
 public:
  // RosError if `path` cannot be written.
  BagWriter(const std::string& path, const RosTopics& topics, const JointNames& joints,
            SimTime tick, const BagOptions& options = {});
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // Tick `now`'s readings and transforms; the frame (and CameraInfo) when it is newer than the
  // last recorded, at the tick it was taken.
  void readings(Tick now, const SensorSnapshot& s, const std::vector<LinkTransform>& links,
                const Intrinsics& camera);
  // Tick `now`'s commands (a device not commanded: none).
  void commands(Tick now, const Commands& commands);
  void heard(Tick now, const std::string& text);
  void said(Tick now, const std::string& text);
  // The object schemas believed at `now`; a marker deleted for each recorded before and gone.
  void belief(Tick now, const std::vector<SchemaMarker>& schemas);
  // A line on /rosout from `name` (INFO, or WARN when `warn`).
  void log(Tick now, const std::string& name, const std::string& text, bool warn = false);
  // Writes the index; RosError if the bag could not be written whole.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace osm::hal::ros
