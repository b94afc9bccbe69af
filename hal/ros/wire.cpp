// The wire between the HAL's two ROS ends — see wire.hpp. Compiled as C++17.
#include "hal/ros/wire.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace osm::hal::ros::wire {

sensor_msgs::JointState joint_state(const ::ros::Time& stamp, const std::vector<std::string>& names,
                                    const JointState& state) {
  sensor_msgs::JointState m;
  m.header.stamp = stamp;
  m.name = names;
  m.position = state.q;
  m.velocity = state.qd;
  m.effort = state.tau;
  return m;
}

geometry_msgs::WrenchStamped wrench(const ::ros::Time& stamp, const std::string& frame,
                                    const FingertipReading& r) {
  const Eigen::Vector3d force = r.contact ? r.force : Eigen::Vector3d::Zero();
  geometry_msgs::WrenchStamped w;
  w.header.stamp = stamp;
  w.header.frame_id = frame;
  put(w.wrench.force, force);
  put(w.wrench.torque, r.point.cross(force));
  return w;
}

geometry_msgs::PointStamped contact(const ::ros::Time& stamp, const std::string& frame,
                                    const FingertipReading& r) {
  geometry_msgs::PointStamped p;
  p.header.stamp = stamp;
  p.header.frame_id = frame;
  put(p.point, r.point);
  return p;
}

namespace {

// A camera message's header, in the optical frame, and its size.
template <class M>
M camera_message(const ::ros::Time& stamp, int width, int height) {
  M m;
  m.header.stamp = stamp;
  m.header.frame_id = kCameraOpticalFrame;
  m.width = static_cast<std::uint32_t>(width);
  m.height = static_cast<std::uint32_t>(height);
  return m;
}

}  // namespace

sensor_msgs::Image image(const ::ros::Time& stamp, const Frame& frame) {
  auto m = camera_message<sensor_msgs::Image>(stamp, frame.width, frame.height);
  m.encoding = "rgb8";
  m.step = m.width * 3;
  m.data = frame.rgb;
  return m;
}

sensor_msgs::CompressedImage compressed_image(const ::ros::Time& stamp, const Frame& frame,
                                              int quality) {
  sensor_msgs::CompressedImage m;
  m.header.stamp = stamp;
  m.header.frame_id = kCameraOpticalFrame;
  m.format = "rgb8; jpeg compressed bgr8";  // what compressed_image_transport writes
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3,
                    const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::imencode(".jpg", bgr, m.data, {cv::IMWRITE_JPEG_QUALITY, quality});
  return m;
}

sensor_msgs::CameraInfo camera_info(const ::ros::Time& stamp, const Intrinsics& camera) {
  auto m = camera_message<sensor_msgs::CameraInfo>(stamp, camera.width, camera.height);
  m.distortion_model = "plumb_bob";
  m.D = {camera.k1, camera.k2, 0.0, 0.0, 0.0};
  m.K = {camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0};
  m.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  m.P = {camera.fx, 0.0, camera.cx, 0.0, 0.0, camera.fy, camera.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return m;
}

tf2_msgs::TFMessage transforms(const ::ros::Time& stamp, const std::vector<LinkTransform>& links,
                               bool fixed) {
  tf2_msgs::TFMessage m;
  for (const LinkTransform& link : links) {
    if (link.fixed != fixed) continue;
    geometry_msgs::TransformStamped& t = m.transforms.emplace_back();
    t.header.stamp = stamp;
    t.header.frame_id = link.parent;
    t.child_frame_id = link.child;
    put(t.transform.translation, link.pose.translation());
    const Eigen::Quaterniond q(link.pose.linear());
    t.transform.rotation.x = q.x();
    t.transform.rotation.y = q.y();
    t.transform.rotation.z = q.z();
    t.transform.rotation.w = q.w();
  }
  return m;
}

sensor_msgs::JointState all_joints(const ::ros::Time& stamp, const JointNames& names,
                                   const SensorSnapshot& s) {
  sensor_msgs::JointState m;
  m.header.stamp = stamp;
  for (auto [device, state] :
       {std::pair{&names.arm, &s.arm}, {&names.hand, &s.hand}, {&names.neck, &s.neck}}) {
    m.name.insert(m.name.end(), device->begin(), device->end());
    m.position.insert(m.position.end(), state->q.begin(), state->q.end());
    m.velocity.insert(m.velocity.end(), state->qd.begin(), state->qd.end());
    m.effort.insert(m.effort.end(), state->tau.begin(), state->tau.end());
  }
  return m;
}

trajectory_msgs::JointTrajectory trajectory(const ::ros::Time& stamp,
                                            const std::vector<std::string>& names,
                                            const JointCommand& command, const Clock& clock) {
  trajectory_msgs::JointTrajectory m;
  m.header.stamp = stamp;
  m.joint_names = names;
  const ::ros::Duration tick = clock.stamp(1) - ::ros::Time(0);
  ::ros::Duration rest;
  rest.fromNSec(command.goal_in * 1000);
  m.points.resize(command.goal.empty() || rest <= tick ? 1 : 2);
  m.points[0].positions = command.target;
  m.points[0].effort = command.max_effort;
  m.points[0].time_from_start = tick;
  if (m.points.size() == 2) {
    m.points[1].positions = command.goal;
    m.points[1].effort = command.max_effort;
    m.points[1].time_from_start = rest;
  }
  return m;
}

visualization_msgs::MarkerArray markers(const ::ros::Time& stamp, const std::string& frame,
                                        const std::vector<SchemaMarker>& schemas,
                                        std::set<int>& shown) {
  visualization_msgs::MarkerArray out;
  std::set<int> seen;
  for (const SchemaMarker& s : schemas) {
    seen.insert(s.id);
    visualization_msgs::Marker box;
    box.header.stamp = stamp;
    box.header.frame_id = frame;
    box.ns = "object schemas";
    box.id = s.id;
    box.type = visualization_msgs::Marker::CUBE;
    box.action = visualization_msgs::Marker::ADD;
    put(box.pose.position, s.at);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()));
    box.pose.orientation.x = q.x();
    box.pose.orientation.y = q.y();
    box.pose.orientation.z = q.z();
    box.pose.orientation.w = q.w();
    put(box.scale, s.size);
    box.color.r = s.rgb[0];
    box.color.g = s.rgb[1];
    box.color.b = s.rgb[2];
    box.color.a = 0.8F;
    visualization_msgs::Marker label = box;
    label.ns = "object schema labels";
    label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    label.text = s.label;
    label.pose.position.z += s.size.z() / 2 + 0.03;
    label.pose.orientation = {};
    label.pose.orientation.w = 1;
    label.scale.x = label.scale.y = 0;
    label.scale.z = 0.025;  // the text's height
    label.color.r = label.color.g = label.color.b = label.color.a = 1.0F;
    out.markers.push_back(box);
    out.markers.push_back(label);
  }
  for (int gone : shown) {
    if (seen.count(gone) > 0) continue;
    for (const char* ns : {"object schemas", "object schema labels"}) {
      visualization_msgs::Marker m;
      m.header.stamp = stamp;
      m.header.frame_id = frame;
      m.ns = ns;
      m.id = gone;
      m.action = visualization_msgs::Marker::DELETE;
      out.markers.push_back(m);
    }
  }
  shown = std::move(seen);
  return out;
}

std_msgs::String text(const std::string& s) {
  std_msgs::String m;
  m.data = s;
  return m;
}

// Calls the queue's callbacks as they come until `done` or `wait` has passed.
bool spin_until(::ros::CallbackQueue& queue, const std::function<bool()>& done, Wait wait) {
  const ::ros::WallTime deadline =
      ::ros::WallTime::now() + ::ros::WallDuration(static_cast<double>(wait.count()) / 1e3);
  while (!done()) {
    const ::ros::WallTime now = ::ros::WallTime::now();
    if (now >= deadline || !::ros::ok()) return false;
    queue.callAvailable(std::min(::ros::WallDuration(0.01), deadline - now));
  }
  return true;
}

// Waits until every publisher has a subscriber: a message published before is lost.
void wait_for_listeners(::ros::CallbackQueue& queue, const std::vector<::ros::Publisher*>& pubs,
                        Wait wait) {
  const auto listened = [&] {
    return std::all_of(pubs.begin(), pubs.end(),
                       [](const ::ros::Publisher* p) { return p->getNumSubscribers() > 0; });
  };
  if (spin_until(queue, listened, wait)) return;
  std::string silent;
  for (const ::ros::Publisher* p : pubs) {
    if (p->getNumSubscribers() == 0) silent += (silent.empty() ? "" : ", ") + p->getTopic();
  }
  throw RosError("nobody listens on " + silent + " within " + std::to_string(wait.count()) +
                 " ms (is the other end running, on the same master?)");
}

std::string encode(Tick t, std::initializer_list<long long> counts) {
  std::string s = std::to_string(t);
  for (long long c : counts) s += " " + std::to_string(c);
  return s;
}
Mark decode(const std::string& text) {
  std::istringstream in(text);
  Mark m;
  long long t = -1, c = 0;
  in >> t;
  m.tick = t;
  while (in >> c) m.counts.push_back(c);
  return m;
}
long long count(const Mark& m, std::size_t i) { return i < m.counts.size() ? m.counts[i] : 0; }

}  // namespace osm::hal::ros::wire
