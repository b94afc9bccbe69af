// The robot's end of the HAL over ROS — see bridge.hpp. Compiled as C++17.
#include "hal/ros/wire.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <tuple>

namespace osm::hal::ros {

using namespace wire;  // what both ends share (wire.hpp)

// ——— HardwareEnd ———

struct HardwareEnd::Impl : End {
  struct Joints {
    JointOrder order;
    JointCommand command;
    Tick at = -1;
    ::ros::Publisher pub;
  };

  Impl(const RosTopics& t, const JointNames& j, SimTime tick, Pace p)
      : End(t, tick),
        pace(p),
        arm{JointOrder(j.arm), {}, -1, {}},
        hand{JointOrder(j.hand), {}, -1, {}},
        neck{JointOrder(j.neck), {}, -1, {}} {
    bool use_sim_time = false;
    ::ros::param::get("/use_sim_time", use_sim_time);
    sim_time = pace == Pace::Lockstep || use_sim_time;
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
    tf_pub = nh.advertise<tf2_msgs::TFMessage>("/tf", kQueue);
    if (sim_time) clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", kQueue);
  }

  // Tick `t`'s stamp: the simulated time, or ROS's.
  ::ros::Time stamp(Tick t) const { return sim_time ? clock.stamp(t) : ::ros::Time::now(); }
  void on_command(const std::string& topic, const trajectory_msgs::JointTrajectory& m, Joints& j) {
    std::string wrong = j.order.map(m.joint_names);
    if (wrong.empty() && m.points.empty()) wrong = "no trajectory point";
    if (wrong.empty()) wrong = j.order.take(m.points.front().positions, j.command.target);
    if (wrong.empty()) wrong = j.order.take(m.points.front().effort, j.command.max_effort);
    problems.note(topic, wrong);
    j.at = clock.tick(m.header.stamp);
  }
  void publish_camera(const ::ros::Time& stamp) { info_pub.publish(camera_info(stamp, camera)); }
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

  Pace pace;
  bool sim_time = false;
  Joints arm, hand, neck;
  std::array<::ros::Publisher, 3> wrench_pubs, contact_pubs;
  ::ros::Publisher image_pub, info_pub, heard_pub, sensed_pub, tf_pub, clock_pub;
  Intrinsics camera;
  Tick last_frame = -1;
  std::deque<std::string> said;
};

HardwareEnd::HardwareEnd(const RosTopics& topics, const JointNames& joints, SimTime tick, Pace pace)
    : impl_(std::make_unique<Impl>(topics, joints, tick, pace)) {}

bool HardwareEnd::sim_time() const { return impl_->sim_time; }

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
  i.publish_camera(i.stamp(0));
}

void HardwareEnd::publish(Tick now, const SensorSnapshot& s,
                          const std::vector<LinkTransform>& links, Wait wait) {
  Impl& i = *impl_;
  const bool lockstep = i.pace == Pace::Lockstep;
  if (lockstep) wait_for_listeners(i.queue, i.publishers(), wait);
  const ::ros::Time stamp = i.stamp(now);
  if (i.sim_time) {
    rosgraph_msgs::Clock c;
    c.clock = stamp;
    i.clock_pub.publish(c);
  }
  i.tf_pub.publish(transforms(stamp, links));
  for (auto [state, joints] : {std::pair{&s.arm, &i.arm}, {&s.hand, &i.hand}, {&s.neck, &i.neck}}) {
    joints->pub.publish(joint_state(stamp, joints->order.ours(), *state));
  }
  for (std::size_t f = 0; f < 3; ++f) {
    i.wrench_pubs[f].publish(wrench(stamp, i.topics.frame, s.fingertips[f]));
    i.contact_pubs[f].publish(contact(stamp, i.topics.frame, s.fingertips[f]));
  }
  const bool frame = s.frame.taken > i.last_frame;
  if (frame) {
    const ::ros::Time taken = i.sim_time ? i.clock.stamp(s.frame.taken) : stamp;
    i.image_pub.publish(image(taken, s.frame));
    i.publish_camera(taken);
    i.last_frame = s.frame.taken;
  }
  for (const std::string& words : s.heard) i.heard_pub.publish(text(words));
  if (lockstep) {
    i.sensed_pub.publish(
        text(encode(now, {frame ? 1 : 0, static_cast<long long>(s.heard.size())})));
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

}  // namespace osm::hal::ros
