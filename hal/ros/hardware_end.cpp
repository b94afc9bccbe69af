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

namespace {

// A command's positions may lie this far outside a joint's limits (a hold at where a joint
// stands, pressed a little past its stop, is no bad command).
constexpr double kLimitSlack = 0.02;  // rad

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

}  // namespace

struct HardwareEnd::Impl : End {
  struct Joints {
    std::vector<std::string> names;  // ours, in our order
    std::vector<JointLimit> limits;
    JointCommand command;          // the last one taken; empty until one is
    std::vector<double> measured;  // the newest reading's positions
    Tick at = -1;
    ::ros::Publisher pub;
  };

  Impl(const RosTopics& t, const JointNames& j, const JointLimits& l, SimTime tick, Pace p)
      : End(t, tick),
        pace(p),
        names(j),
        arm{j.arm, l.arm, {}, {}, -1, {}},
        hand{j.hand, l.hand, {}, {}, -1, {}},
        neck{j.neck, l.neck, {}, {}, -1, {}} {
    bool use_sim_time = false;
    ::ros::param::get("/use_sim_time", use_sim_time);
    sim_time = pace == Pace::Lockstep || use_sim_time;
    for (auto [device, joints] : {std::pair{&t.arm, &arm}, {&t.hand, &hand}, {&t.neck, &neck}}) {
      joints->pub = nh.advertise<sensor_msgs::JointState>(device->state, kQueue);
      subs.push_back(listen<trajectory_msgs::JointTrajectory>(
          nh, device->command, kQueue,
          [this, topic = nh.resolveName(device->command), joints = joints](const auto& m) {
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
    // In the node's namespace, as robot_state_publisher and rviz name them.
    tf_pub = nh.advertise<tf2_msgs::TFMessage>("tf", kQueue);
    tf_static_pub = nh.advertise<tf2_msgs::TFMessage>("tf_static", 1, /*latch=*/true);
    joint_states_pub = nh.advertise<sensor_msgs::JointState>("joint_states", kQueue);
    if (sim_time) clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", kQueue);
  }

  // Tick `t`'s stamp: the simulated time, or ROS's.
  ::ros::Time stamp(Tick t) const { return sim_time ? clock.stamp(t) : ::ros::Time::now(); }
  void on_command(const std::string& topic, const trajectory_msgs::JointTrajectory& m, Joints& j) {
    const std::string refused = take(m, j);
    if (!refused.empty()) {
      ROS_WARN_STREAM_THROTTLE(1.0, topic << ": command refused: " << refused);
    }
    j.at = clock.tick(m.header.stamp);
  }
  // The command as a joint trajectory controller reads it (bridge.hpp); empty if taken, else
  // why it was refused (and nothing changed).
  static std::string take(const trajectory_msgs::JointTrajectory& m, Joints& j) {
    if (m.points.empty()) return "no trajectory point";
    const trajectory_msgs::JointTrajectoryPoint& p = m.points.front();
    const std::size_t n = m.joint_names.size();
    if (p.positions.size() != n) {
      return std::to_string(p.positions.size()) + " positions for " + std::to_string(n) + " joints";
    }
    if (!p.effort.empty() && p.effort.size() != n) {
      return std::to_string(p.effort.size()) + " efforts for " + std::to_string(n) + " joints";
    }
    JointCommand next = j.command;
    if (next.target.empty()) {  // the joints not named hold where they are
      if (j.measured.size() != j.names.size()) return "no joint reading yet to hold the others at";
      next.target = j.measured;
      next.max_effort.clear();
      for (const JointLimit& l : j.limits) next.max_effort.push_back(l.effort);
    }
    std::vector<bool> named(j.names.size(), false);
    for (std::size_t k = 0; k < n; ++k) {
      const std::string& name = m.joint_names[k];
      const auto at = std::find(j.names.begin(), j.names.end(), name);
      if (at == j.names.end()) {
        std::string ours;
        for (const std::string& o : j.names) ours += (ours.empty() ? "" : ", ") + o;
        return "no joint '" + name + "' on this device (its joints: " + ours + ")";
      }
      const auto i = static_cast<std::size_t>(at - j.names.begin());
      if (named[i]) return "joint '" + name + "' named twice";
      named[i] = true;
      const JointLimit& l = j.limits[i];
      const double q = p.positions[k];
      if (!std::isfinite(q)) return "the position of '" + name + "' is not a number";
      if (!l.continuous && (q < l.lower - kLimitSlack || q > l.upper + kLimitSlack)) {
        return "'" + name + "' to " + number(q) + " rad is outside its limits [" + number(l.lower) +
               ", " + number(l.upper) + "]";
      }
      const double effort = p.effort.empty() ? l.effort : p.effort[k];
      if (!std::isfinite(effort) || effort < 0) {
        return "the effort of '" + name + "' is " + number(effort) + " (a most torque, N·m)";
      }
      next.target[i] = q;
      next.max_effort[i] = effort;
    }
    j.command = std::move(next);
    return {};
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
  JointNames names;
  Joints arm, hand, neck;
  bool fixed_sent = false;  // the fixed links' transforms, since restart()
  std::array<::ros::Publisher, 3> wrench_pubs, contact_pubs;
  ::ros::Publisher image_pub, info_pub, heard_pub, sensed_pub, tf_pub, tf_static_pub,
      joint_states_pub, clock_pub;
  Intrinsics camera;
  Tick last_frame = -1;
  std::deque<std::string> said;
};

HardwareEnd::HardwareEnd(const RosTopics& topics, const JointNames& joints,
                         const JointLimits& limits, SimTime tick, Pace pace)
    : impl_(std::make_unique<Impl>(topics, joints, limits, tick, pace)) {}

bool HardwareEnd::sim_time() const { return impl_->sim_time; }

HardwareEnd::~HardwareEnd() = default;

void HardwareEnd::restart(const Intrinsics& camera) {
  Impl& i = *impl_;
  i.End::restart();
  for (Impl::Joints* j : {&i.arm, &i.hand, &i.neck}) {
    j->at = -1;
    j->command = {};
    j->measured.clear();
  }
  i.last_frame = -1;
  i.fixed_sent = false;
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
  if (!i.fixed_sent) {
    i.tf_static_pub.publish(transforms(stamp, links, /*fixed=*/true));
    i.fixed_sent = true;
  }
  i.joint_states_pub.publish(all_joints(stamp, i.names, s));
  for (auto [state, joints] : {std::pair{&s.arm, &i.arm}, {&s.hand, &i.hand}, {&s.neck, &i.neck}}) {
    joints->pub.publish(joint_state(stamp, joints->names, *state));
    joints->measured = state->q;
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
  for (auto [command, joints] :
       {std::pair{&into.arm, &i.arm}, {&into.hand, &i.hand}, {&into.neck, &i.neck}}) {
    *command = joints->command;
  }
  into.said.assign(i.said.begin(), i.said.end());
  i.said.clear();
}

}  // namespace osm::hal::ros
