// The wire between the HAL's two ROS ends (bridge.hpp; robot_end.cpp, hardware_end.cpp): the
// tick clock of the stamps, joints matched by name, the lockstep marks, waiting on a callback
// queue of one's own, and what both ends share, with the message types they exchange. Private to
// hal/ros, compiled as C++17 (ROS's generated headers need it).
#pragma once
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include "hal/ros/bridge.hpp"
#include "hal/ros/schema_marker.hpp"

namespace osm::hal::ros::wire {

constexpr std::uint32_t kQueue = 1000;  // messages a topic may hold before it is spun

// Message stamps carry ticks: tick × the tick period.
class Clock {
 public:
  explicit Clock(SimTime tick) : tick_ns_(static_cast<std::uint64_t>(tick) * 1000) {}
  ::ros::Time stamp(Tick t) const {
    ::ros::Time s;
    s.fromNSec(static_cast<std::uint64_t>(t) * tick_ns_);
    return s;
  }
  Tick tick(const ::ros::Time& s) const { return static_cast<Tick>(s.toNSec() / tick_ns_); }

 private:
  std::uint64_t tick_ns_;
};

// A vector into a message's x, y and z (a geometry_msgs Point, Vector3, or a marker's scale).
template <class V>
void put(V& into, const Eigen::Vector3d& v) {
  into.x = v.x();
  into.y = v.y();
  into.z = v.z();
}

// The readings as messages, the same from a driver's end and in a bag (bag.hpp).
sensor_msgs::JointState joint_state(const ::ros::Time& stamp, const std::vector<std::string>& names,
                                    const JointState& state);
// The force on a fingertip (zero out of contact) and its torque about the frame's origin.
geometry_msgs::WrenchStamped wrench(const ::ros::Time& stamp, const std::string& frame,
                                    const FingertipReading& r);
geometry_msgs::PointStamped contact(const ::ros::Time& stamp, const std::string& frame,
                                    const FingertipReading& r);
sensor_msgs::Image image(const ::ros::Time& stamp, const Frame& frame);  // rgb8
// The frame as JPEG at `quality` (0…100), as image_transport's compressed transport gives it.
sensor_msgs::CompressedImage compressed_image(const ::ros::Time& stamp, const Frame& frame,
                                              int quality);
sensor_msgs::CameraInfo camera_info(const ::ros::Time& stamp, const Intrinsics& camera);
// The links' transforms: the moving ones (for /tf each tick), or the fixed ones (for
// /tf_static, once).
tf2_msgs::TFMessage transforms(const ::ros::Time& stamp, const std::vector<LinkTransform>& links,
                               bool fixed = false);
// Every joint of the three devices in one message, as robot_state_publisher reads /joint_states.
sensor_msgs::JointState all_joints(const ::ros::Time& stamp, const JointNames& names,
                                   const SensorSnapshot& s);
std_msgs::String text(const std::string& s);
// A device's command as a joint trajectory: the tick's targets one tick on (`tick`), then —
// while a move runs — where it ends, when it will.
trajectory_msgs::JointTrajectory trajectory(const ::ros::Time& stamp,
                                            const std::vector<std::string>& names,
                                            const JointCommand& command, const Clock& clock);

// The object schemas as markers (schema_marker.hpp) in `frame`, and a DELETE for each schema in
// `shown` that is gone; `shown` becomes the schemas given.
visualization_msgs::MarkerArray markers(const ::ros::Time& stamp, const std::string& frame,
                                        const std::vector<SchemaMarker>& schemas,
                                        std::set<int>& shown);

// Calls the queue's callbacks as they come until `done` or `wait` has passed.
bool spin_until(::ros::CallbackQueue& queue, const std::function<bool()>& done, Wait wait);

// Waits until every publisher has a subscriber: a message published before is lost.
void wait_for_listeners(::ros::CallbackQueue& queue, const std::vector<::ros::Publisher*>& pubs,
                        Wait wait);

// A joint device's joints in a message that names them: where each of ours is in it.
class JointOrder {
 public:
  explicit JointOrder(std::vector<std::string> ours) : ours_(std::move(ours)) {}
  std::size_t size() const { return ours_.size(); }
  // Empty if every joint of ours is there; else what is wrong.
  std::string map(const std::vector<std::string>& names) {
    if (names == seen_) return {};
    index_.clear();
    for (const std::string& j : ours_) {
      const auto at = std::find(names.begin(), names.end(), j);
      if (at == names.end()) return "no joint '" + j + "' in the message";
      index_.push_back(static_cast<std::size_t>(at - names.begin()));
    }
    seen_ = names;
    return {};
  }
  // Ours from the message's `values` (as many as its names), or 0 if it gives none.
  std::string take(const std::vector<double>& values, std::vector<double>& into) const {
    into.resize(ours_.size());
    if (values.empty()) {
      std::fill(into.begin(), into.end(), 0.0);
      return {};
    }
    if (values.size() != seen_.size()) {
      return std::to_string(values.size()) + " values for " + std::to_string(seen_.size()) +
             " joints";
    }
    for (std::size_t i = 0; i < ours_.size(); ++i) into[i] = values[index_[i]];
    return {};
  }
  const std::vector<std::string>& ours() const { return ours_; }

 private:
  std::vector<std::string> ours_, seen_;
  std::vector<std::size_t> index_;
};

// Subscribes `take` (called with the message) to `topic`, on `nh`'s queue.
template <class M, class F>
::ros::Subscriber listen(::ros::NodeHandle& nh, const std::string& topic, std::uint32_t queue,
                         F take) {
  return nh.subscribe<M>(topic, queue,
                         boost::function<void(const boost::shared_ptr<const M>&)>(
                             [take](const boost::shared_ptr<const M>& m) { take(*m); }));
}

// A lockstep mark: the tick and how many of each kind of message make it up.
struct Mark {
  Tick tick = -1;
  std::vector<long long> counts;
};
std::string encode(Tick t, std::initializer_list<long long> counts);
Mark decode(const std::string& text);
long long count(const Mark& m, std::size_t i);

// Something received that does not fit the robot: kept, and thrown where the tick waits.
struct Problems {
  std::string first;
  void note(const std::string& topic, const std::string& what) {
    if (first.empty() && !what.empty()) first = topic + ": " + what;
  }
  void raise() const {
    if (!first.empty()) throw RosError(first);
  }
};

// The topics a tick still waits for, for the error that says so.
class Missing {
 public:
  void need(bool came, const std::string& topic) {
    if (!came) names_ += (names_.empty() ? "" : ", ") + topic;
  }
  const std::string& names() const { return names_; }

 private:
  std::string names_;
};

// What both ends have: the topics' names, the tick clock, a callback queue of their own (spun
// only while the end waits), the last lockstep mark from the other end, and what did not fit.
struct End {
  End(const RosTopics& t, SimTime tick) : topics(t), clock(tick) { nh.setCallbackQueue(&queue); }

  // Lockstep: spins until `missing(now)` names nothing; a RosError naming what stayed missing
  // within `wait` (`other`: who should have sent it), or what did not fit.
  void await(Tick now, const std::function<Missing(Tick)>& missing, Wait wait, const char* other) {
    const bool came = spin_until(
        queue, [&] { return !problems.first.empty() || missing(now).names().empty(); }, wait);
    problems.raise();
    if (!came) {
      throw RosError("tick " + std::to_string(now) + ": nothing within " +
                     std::to_string(wait.count()) + " ms on " + missing(now).names() + " (is " +
                     other + " running?)");
    }
  }
  // A new run: what was on its way belongs to the run before.
  void restart() {
    queue.callAvailable();
    mark = {};
    problems = {};
  }

  RosTopics topics;
  Clock clock;
  ::ros::CallbackQueue queue;
  ::ros::NodeHandle nh;
  std::vector<::ros::Subscriber> subs;
  Mark mark;
  Problems problems;
};

}  // namespace osm::hal::ros::wire
