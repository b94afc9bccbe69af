// The engine's end of the HAL over ROS — see bridge.hpp. Compiled as C++17.
#include "hal/ros/wire.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <tuple>

namespace osm::hal::ros {

using namespace wire;  // what both ends share (wire.hpp)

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
      // Lockstep: the tick's simulated time (what /clock says now); free-running: zero, which a
      // joint trajectory controller takes as "start now".
      const trajectory_msgs::JointTrajectory m = trajectory(
          lockstep ? i.clock.stamp(now) : ::ros::Time(0), joints->order.ours(), *command, i.clock);
      pub->publish(m);
      sent[n] = 1;
    }
    ++n;
  }
  for (const std::string& words : commands.said) i.said_pub.publish(text(words));
  if (lockstep) {
    const auto said = static_cast<long long>(commands.said.size());
    i.commanded_pub.publish(text(encode(now, {sent[0], sent[1], sent[2], said})));
  }
}

}  // namespace osm::hal::ros
