// The HAL over ROS 1 topics — see bridge.hpp. Compiled as C++17.
#include "hal/ros/bridge.hpp"

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/String.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <sstream>
#include <tuple>

namespace osm::hal::ros {
namespace {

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

}  // namespace

// ——— Graph ———

Graph::Graph(const std::string& node, Wait wait, const std::vector<std::string>& remappings) {
  ::ros::M_string names;
  for (const std::string& r : remappings) {
    const std::size_t at = r.find(":=");
    if (at == std::string::npos || at == 0 || at + 2 == r.size()) {
      throw RosError("'" + r + "' is no ROS remapping (FROM:=TO)");
    }
    names[r.substr(0, at)] = r.substr(at + 2);
  }
  ::ros::init(names, node, ::ros::init_options::NoSigintHandler);
  const ::ros::WallTime deadline =
      ::ros::WallTime::now() + ::ros::WallDuration(static_cast<double>(wait.count()) / 1e3);
  while (!::ros::master::check()) {
    if (::ros::WallTime::now() >= deadline) {
      throw RosError("no ROS master answers at " + ::ros::master::getURI() +
                     " (start one with roscore, or set ROS_MASTER_URI)");
    }
    ::ros::WallDuration(0.05).sleep();
  }
  ::ros::start();
}

Graph::~Graph() { ::ros::shutdown(); }

bool Graph::running() { return ::ros::ok(); }

// ——— RobotEnd ———

struct RobotEnd::Impl : End {
  struct Joints {
    JointOrder order;
    JointState state;
    Tick at = -1;
  };
  struct Tip {
    FingertipReading reading;
    Tick wrench_at = -1, contact_at = -1;
  };

  Impl(const RosTopics& t, const JointNames& j, SimTime tick)
      : End(t, tick),
        arm{JointOrder(j.arm), {}, -1},
        hand{JointOrder(j.hand), {}, -1},
        neck{JointOrder(j.neck), {}, -1} {
    for (Joints* j : {&arm, &hand, &neck}) unread(*j);
    for (auto [topic, joints] :
         {std::pair{&t.arm.state, &arm}, {&t.hand.state, &hand}, {&t.neck.state, &neck}}) {
      subs.push_back(listen<sensor_msgs::JointState>(
          nh, *topic, kQueue,
          [this, topic = *topic, joints = joints](const auto& m) { on_state(topic, m, *joints); }));
    }
    for (std::size_t i = 0; i < 3; ++i) {
      subs.push_back(listen<geometry_msgs::WrenchStamped>(
          nh, t.fingertips[i].wrench, kQueue, [this, i](const auto& m) {
            tips[i].reading.force = {m.wrench.force.x, m.wrench.force.y, m.wrench.force.z};
            tips[i].reading.contact = tips[i].reading.force != Eigen::Vector3d::Zero();
            tips[i].wrench_at = clock.tick(m.header.stamp);
          }));
      subs.push_back(listen<geometry_msgs::PointStamped>(
          nh, t.fingertips[i].contact, kQueue, [this, i](const auto& m) {
            tips[i].reading.point = {m.point.x, m.point.y, m.point.z};
            tips[i].contact_at = clock.tick(m.header.stamp);
          }));
    }
    subs.push_back(
        listen<sensor_msgs::Image>(nh, t.image, 4, [this](const auto& m) { on_image(m); }));
    subs.push_back(listen<sensor_msgs::CameraInfo>(nh, t.camera_info, 4,
                                                   [this](const auto& m) { on_camera(m); }));
    subs.push_back(listen<std_msgs::String>(nh, t.heard, kQueue,
                                            [this](const auto& m) { heard.push_back(m.data); }));
    subs.push_back(listen<std_msgs::String>(nh, t.sensed, kQueue,
                                            [this](const auto& m) { mark = decode(m.data); }));
    arm_pub = nh.advertise<trajectory_msgs::JointTrajectory>(t.arm.command, kQueue);
    hand_pub = nh.advertise<trajectory_msgs::JointTrajectory>(t.hand.command, kQueue);
    neck_pub = nh.advertise<trajectory_msgs::JointTrajectory>(t.neck.command, kQueue);
    said_pub = nh.advertise<std_msgs::String>(t.said, kQueue);
    commanded_pub = nh.advertise<std_msgs::String>(t.commanded, kQueue);
  }

  // Until its first message a joint reads "no number" (the host processes command nothing).
  static void unread(Joints& j) {
    for (std::vector<double>* v : {&j.state.q, &j.state.qd, &j.state.tau}) {
      v->assign(j.order.size(), std::nan(""));
    }
    j.at = -1;
  }
  void on_state(const std::string& topic, const sensor_msgs::JointState& m, Joints& j) {
    std::string wrong = j.order.map(m.name);
    if (wrong.empty()) wrong = j.order.take(m.position, j.state.q);
    if (wrong.empty()) wrong = j.order.take(m.velocity, j.state.qd);
    if (wrong.empty()) wrong = j.order.take(m.effort, j.state.tau);
    problems.note(topic, wrong);
    if (m.position.empty()) problems.note(topic, "no positions");
    j.at = clock.tick(m.header.stamp);
  }
  void on_image(const sensor_msgs::Image& m) {
    const bool bgr = m.encoding == "bgr8";
    if (!bgr && m.encoding != "rgb8") {
      return problems.note(topics.image, "encoding " + m.encoding + ", not rgb8 or bgr8");
    }
    if (m.step < m.width * 3 || m.data.size() < std::size_t{m.step} * m.height) {
      return problems.note(topics.image, "fewer bytes than " + std::to_string(m.width) + "×" +
                                             std::to_string(m.height) + " pixels");
    }
    frame.width = static_cast<int>(m.width);
    frame.height = static_cast<int>(m.height);
    frame.rgb.resize(std::size_t{m.width} * m.height * 3);
    for (std::uint32_t y = 0; y < m.height; ++y) {
      const std::uint8_t* row = &m.data[std::size_t{y} * m.step];
      std::uint8_t* out = &frame.rgb[std::size_t{y} * m.width * 3];
      std::copy(row, row + std::size_t{m.width} * 3, out);
      if (bgr) {
        for (std::uint32_t x = 0; x < m.width; ++x) std::swap(out[3 * x], out[3 * x + 2]);
      }
    }
    frame.taken = clock.tick(m.header.stamp);
    fresh_frame = true;
  }
  void on_camera(const sensor_msgs::CameraInfo& m) {
    Intrinsics k;
    k.fx = m.K[0];
    k.cx = m.K[2];
    k.fy = m.K[4];
    k.cy = m.K[5];
    k.width = static_cast<int>(m.width);
    k.height = static_cast<int>(m.height);
    k.k1 = m.D.size() > 0 ? m.D[0] : 0.0;
    k.k2 = m.D.size() > 1 ? m.D[1] : 0.0;
    camera = k;
  }

  void copy_readings(SensorSnapshot& into) const {
    into.arm = arm.state;
    into.hand = hand.state;
    into.neck = neck.state;
    for (std::size_t i = 0; i < 3; ++i) into.fingertips[i] = tips[i].reading;
  }
  // What tick `now` still waits for, for the error that says so.
  Missing missing(Tick now) const {
    Missing m;
    const auto add = [&](bool came, const std::string& topic) { m.need(came, topic); };
    add(mark.tick == now, topics.sensed);
    add(arm.at == now, topics.arm.state);
    add(hand.at == now, topics.hand.state);
    add(neck.at == now, topics.neck.state);
    for (std::size_t i = 0; i < 3; ++i) {
      add(tips[i].wrench_at == now, topics.fingertips[i].wrench);
      add(tips[i].contact_at == now, topics.fingertips[i].contact);
    }
    if (mark.tick == now) {
      add(count(mark, 0) == 0 || frame.taken == now, topics.image);
      add(static_cast<long long>(heard.size()) >= count(mark, 1), topics.heard);
    }
    return m;
  }

  ::ros::Publisher arm_pub, hand_pub, neck_pub, said_pub, commanded_pub;
  Joints arm, hand, neck;
  std::array<Tip, 3> tips;
  Frame frame;
  bool fresh_frame = false;
  std::optional<Intrinsics> camera;
  std::deque<std::string> heard;
};

RobotEnd::RobotEnd(const RosTopics& topics, const JointNames& joints, SimTime tick)
    : impl_(std::make_unique<Impl>(topics, joints, tick)) {}

RobotEnd::~RobotEnd() = default;

void RobotEnd::restart() {
  Impl& i = *impl_;
  i.End::restart();
  for (Impl::Joints* j : {&i.arm, &i.hand, &i.neck}) Impl::unread(*j);
  for (Impl::Tip& t : i.tips) t = {};
  i.frame = {};
  i.fresh_frame = false;
  i.camera.reset();
  i.heard.clear();
}

Intrinsics RobotEnd::camera(Wait wait) {
  Impl& i = *impl_;
  if (!spin_until(
          i.queue, [&] { return i.camera.has_value(); }, wait)) {
    throw RosError("no camera intrinsics on " + i.topics.camera_info + " within " +
                   std::to_string(wait.count()) + " ms");
  }
  return *i.camera;
}

void RobotEnd::sensed(Tick now, SensorSnapshot& into, Wait wait) {
  Impl& i = *impl_;
  i.await(
      now, [&i](Tick t) { return i.missing(t); }, wait,
      "the simulator node, or the robot's driver,");
  i.copy_readings(into);
  if (count(i.mark, 0) > 0) into.frame = i.frame;
  into.heard.clear();
  for (long long n = count(i.mark, 1); n > 0; --n) {
    into.heard.push_back(std::move(i.heard.front()));
    i.heard.pop_front();
  }
}

void RobotEnd::latest(Tick now, SensorSnapshot& into) {
  Impl& i = *impl_;
  i.queue.callAvailable();
  i.problems.raise();
  i.copy_readings(into);
  if (i.fresh_frame) {
    into.frame = i.frame;
    into.frame.taken = now;
    i.fresh_frame = false;
  }
  into.heard.assign(i.heard.begin(), i.heard.end());
  i.heard.clear();
}

void RobotEnd::command(Tick now, const Commands& commands, bool lockstep, Wait wait) {
  Impl& i = *impl_;
  if (lockstep) {
    wait_for_listeners(i.queue,
                       {&i.arm_pub, &i.hand_pub, &i.neck_pub, &i.said_pub, &i.commanded_pub}, wait);
  }
  long long sent[3] = {0, 0, 0};
  int n = 0;
  for (auto [command, pub, joints] : {std::tuple{&commands.arm, &i.arm_pub, &i.arm},
                                      {&commands.hand, &i.hand_pub, &i.hand},
                                      {&commands.neck, &i.neck_pub, &i.neck}}) {
    if (!command->target.empty()) {
      trajectory_msgs::JointTrajectory m;
      m.header.stamp = i.clock.stamp(now);
      m.joint_names = joints->order.ours();
      m.points.resize(1);
      m.points[0].positions = command->target;
      m.points[0].effort = command->max_effort;
      m.points[0].time_from_start = i.clock.stamp(1) - ::ros::Time(0);
      pub->publish(m);
      sent[n] = 1;
    }
    ++n;
  }
  for (const std::string& text : commands.said) {
    std_msgs::String m;
    m.data = text;
    i.said_pub.publish(m);
  }
  if (lockstep) {
    std_msgs::String m;
    m.data = encode(now, {sent[0], sent[1], sent[2], static_cast<long long>(commands.said.size())});
    i.commanded_pub.publish(m);
  }
}

// ——— HardwareEnd ———

struct HardwareEnd::Impl : End {
  struct Joints {
    JointOrder order;
    JointCommand command;
    Tick at = -1;
    ::ros::Publisher pub;
  };

  Impl(const RosTopics& t, const JointNames& j, SimTime tick)
      : End(t, tick),
        arm{JointOrder(j.arm), {}, -1, {}},
        hand{JointOrder(j.hand), {}, -1, {}},
        neck{JointOrder(j.neck), {}, -1, {}} {
    for (auto [device, joints] : {std::pair{&t.arm, &arm}, {&t.hand, &hand}, {&t.neck, &neck}}) {
      joints->pub = nh.advertise<sensor_msgs::JointState>(device->state, kQueue);
      subs.push_back(listen<trajectory_msgs::JointTrajectory>(
          nh, device->command, kQueue,
          [this, topic = device->command, joints = joints](const auto& m) {
            on_command(topic, m, *joints);
          }));
    }
    for (std::size_t i = 0; i < 3; ++i) {
      wrench_pubs[i] = nh.advertise<geometry_msgs::WrenchStamped>(t.fingertips[i].wrench, kQueue);
      contact_pubs[i] = nh.advertise<geometry_msgs::PointStamped>(t.fingertips[i].contact, kQueue);
    }
    image_pub = nh.advertise<sensor_msgs::Image>(t.image, 4);
    info_pub = nh.advertise<sensor_msgs::CameraInfo>(t.camera_info, 4, /*latch=*/true);
    heard_pub = nh.advertise<std_msgs::String>(t.heard, kQueue);
    sensed_pub = nh.advertise<std_msgs::String>(t.sensed, kQueue);
    subs.push_back(listen<std_msgs::String>(nh, t.said, kQueue,
                                            [this](const auto& m) { said.push_back(m.data); }));
    subs.push_back(listen<std_msgs::String>(nh, t.commanded, kQueue,
                                            [this](const auto& m) { mark = decode(m.data); }));
  }

  void on_command(const std::string& topic, const trajectory_msgs::JointTrajectory& m, Joints& j) {
    std::string wrong = j.order.map(m.joint_names);
    if (wrong.empty() && m.points.empty()) wrong = "no trajectory point";
    if (wrong.empty()) wrong = j.order.take(m.points.front().positions, j.command.target);
    if (wrong.empty()) wrong = j.order.take(m.points.front().effort, j.command.max_effort);
    problems.note(topic, wrong);
    j.at = clock.tick(m.header.stamp);
  }
  void publish_camera(const ::ros::Time& stamp) {
    sensor_msgs::CameraInfo m;
    m.header.stamp = stamp;
    m.header.frame_id = "camera";
    m.width = static_cast<std::uint32_t>(camera.width);
    m.height = static_cast<std::uint32_t>(camera.height);
    m.distortion_model = "plumb_bob";
    m.D = {camera.k1, camera.k2, 0.0, 0.0, 0.0};
    m.K = {camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0};
    m.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    m.P = {camera.fx, 0.0, camera.cx, 0.0, 0.0, camera.fy, camera.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
    info_pub.publish(m);
  }
  std::vector<::ros::Publisher*> publishers() {
    std::vector<::ros::Publisher*> all = {&arm.pub,  &hand.pub,  &neck.pub,  &image_pub,
                                          &info_pub, &heard_pub, &sensed_pub};
    for (std::size_t i = 0; i < 3; ++i) {
      all.push_back(&wrench_pubs[i]);
      all.push_back(&contact_pubs[i]);
    }
    return all;
  }
  Missing missing(Tick now) const {
    Missing m;
    const auto add = [&](bool came, const std::string& topic) { m.need(came, topic); };
    add(mark.tick == now, topics.commanded);
    if (mark.tick != now) return m;
    add(count(mark, 0) == 0 || arm.at == now, topics.arm.command);
    add(count(mark, 1) == 0 || hand.at == now, topics.hand.command);
    add(count(mark, 2) == 0 || neck.at == now, topics.neck.command);
    add(static_cast<long long>(said.size()) >= count(mark, 3), topics.said);
    return m;
  }

  Joints arm, hand, neck;
  std::array<::ros::Publisher, 3> wrench_pubs, contact_pubs;
  ::ros::Publisher image_pub, info_pub, heard_pub, sensed_pub;
  Intrinsics camera;
  Tick last_frame = -1;
  std::deque<std::string> said;
};

HardwareEnd::HardwareEnd(const RosTopics& topics, const JointNames& joints, SimTime tick)
    : impl_(std::make_unique<Impl>(topics, joints, tick)) {}

HardwareEnd::~HardwareEnd() = default;

void HardwareEnd::restart(const Intrinsics& camera) {
  Impl& i = *impl_;
  i.End::restart();
  for (Impl::Joints* j : {&i.arm, &i.hand, &i.neck}) {
    j->at = -1;
    j->command = {};
  }
  i.last_frame = -1;
  i.said.clear();
  i.camera = camera;
  i.publish_camera(i.clock.stamp(0));
}

void HardwareEnd::publish(Tick now, const SensorSnapshot& s, bool lockstep, Wait wait) {
  Impl& i = *impl_;
  if (lockstep) wait_for_listeners(i.queue, i.publishers(), wait);
  const ::ros::Time stamp = i.clock.stamp(now);
  for (auto [state, joints] : {std::pair{&s.arm, &i.arm}, {&s.hand, &i.hand}, {&s.neck, &i.neck}}) {
    sensor_msgs::JointState m;
    m.header.stamp = stamp;
    m.name = joints->order.ours();
    m.position = state->q;
    m.velocity = state->qd;
    m.effort = state->tau;
    joints->pub.publish(m);
  }
  for (std::size_t f = 0; f < 3; ++f) {
    const FingertipReading& r = s.fingertips[f];
    const Eigen::Vector3d force = r.contact ? r.force : Eigen::Vector3d::Zero();
    const Eigen::Vector3d torque = r.point.cross(force);
    geometry_msgs::WrenchStamped w;
    w.header.stamp = stamp;
    w.header.frame_id = i.topics.frame;
    w.wrench.force.x = force.x();
    w.wrench.force.y = force.y();
    w.wrench.force.z = force.z();
    w.wrench.torque.x = torque.x();
    w.wrench.torque.y = torque.y();
    w.wrench.torque.z = torque.z();
    i.wrench_pubs[f].publish(w);
    geometry_msgs::PointStamped p;
    p.header = w.header;
    p.point.x = r.point.x();
    p.point.y = r.point.y();
    p.point.z = r.point.z();
    i.contact_pubs[f].publish(p);
  }
  const bool frame = s.frame.taken > i.last_frame;
  if (frame) {
    sensor_msgs::Image m;
    m.header.stamp = i.clock.stamp(s.frame.taken);
    m.header.frame_id = "camera";
    m.width = static_cast<std::uint32_t>(s.frame.width);
    m.height = static_cast<std::uint32_t>(s.frame.height);
    m.encoding = "rgb8";
    m.step = m.width * 3;
    m.data = s.frame.rgb;
    i.image_pub.publish(m);
    i.publish_camera(m.header.stamp);
    i.last_frame = s.frame.taken;
  }
  for (const std::string& text : s.heard) {
    std_msgs::String m;
    m.data = text;
    i.heard_pub.publish(m);
  }
  if (lockstep) {
    std_msgs::String m;
    m.data = encode(now, {frame ? 1 : 0, static_cast<long long>(s.heard.size())});
    i.sensed_pub.publish(m);
  }
}

void HardwareEnd::commanded(Tick now, Commands& into, Wait wait) {
  Impl& i = *impl_;
  i.await(
      now, [&i](Tick t) { return i.missing(t); }, wait, "the engine's process");
  int n = 0;
  for (auto [command, joints] :
       {std::pair{&into.arm, &i.arm}, {&into.hand, &i.hand}, {&into.neck, &i.neck}}) {
    if (count(i.mark, static_cast<std::size_t>(n++)) > 0) {
      *command = joints->command;
    } else {
      command->target.clear();
      command->max_effort.clear();
    }
  }
  into.said.clear();
  for (long long k = count(i.mark, 3); k > 0; --k) {
    into.said.push_back(std::move(i.said.front()));
    i.said.pop_front();
  }
}

void HardwareEnd::latest(Commands& into) {
  Impl& i = *impl_;
  i.queue.callAvailable();
  i.problems.raise();
  for (auto [command, joints] :
       {std::pair{&into.arm, &i.arm}, {&into.hand, &i.hand}, {&into.neck, &i.neck}}) {
    *command = joints->command;
  }
  into.said.assign(i.said.begin(), i.said.end());
  i.said.clear();
}

// ——— TextLink ———

struct TextLink::Impl {
  ::ros::CallbackQueue queue;
  ::ros::NodeHandle nh;
  ::ros::Publisher pub;
  ::ros::Subscriber sub;
  std::deque<std::string> received;
};

TextLink::TextLink(const std::string& send_topic, const std::string& receive_topic)
    : impl_(std::make_unique<Impl>()) {
  Impl& i = *impl_;
  i.nh.setCallbackQueue(&i.queue);
  i.pub = i.nh.advertise<std_msgs::String>(send_topic, kQueue);
  i.sub = listen<std_msgs::String>(i.nh, receive_topic, kQueue,
                                   [&i](const auto& m) { i.received.push_back(m.data); });
}

TextLink::~TextLink() = default;

void TextLink::send(const std::string& text, Wait wait) {
  wait_for_listeners(impl_->queue, {&impl_->pub}, wait);
  std_msgs::String m;
  m.data = text;
  impl_->pub.publish(m);
}

std::optional<std::string> TextLink::receive(Wait wait) {
  Impl& i = *impl_;
  if (!spin_until(
          i.queue, [&] { return !i.received.empty(); }, wait))
    return std::nullopt;
  std::string text = std::move(i.received.front());
  i.received.pop_front();
  return text;
}

}  // namespace osm::hal::ros
