// The HAL's ROS bridge free-running, as over a real robot's drivers (hal/ros/bridge.hpp):
// the engine's end takes whatever other nodes publish — joints named in their own order, BGR
// images, wrenches — and publishes trajectories a driver can take. The drivers here are plain
// roscpp publishers, so this test is C++17, like the bridge.
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/String.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <optional>

#include "hal/ros/bridge.hpp"
#include "tests/hal/ros_master.hpp"

namespace {

using namespace osm::hal;
using namespace osm::hal::ros;

class RosBridge : public ros_test::WithMaster {};

// Spins the global queue (the test's own subscribers) until `done`, at most 10 s.
template <class F>
bool until(F done) {
  for (int i = 0; i < 1000 && !done(); ++i) {
    ::ros::getGlobalCallbackQueue()->callAvailable(::ros::WallDuration(0.01));
  }
  return done();
}

TEST_F(RosBridge, TheEnginesEndTakesWhatDriversPublishAndCommandsByName) {
  const Graph graph("osm_bridge_test", Wait(5000));
  const RosTopics t = load_topics(OSM_SOURCE_DIR "/hal/ros/topics.yaml");
  const JointNames joints{{"a1", "a2", "a3"}, {"h1"}, {"n1", "n2"}};
  RobotEnd robot(t, joints, osm::milliseconds(10));

  ::ros::NodeHandle nh;
  ::ros::Publisher arm = nh.advertise<sensor_msgs::JointState>(t.arm.state, 10);
  ::ros::Publisher image = nh.advertise<sensor_msgs::Image>(t.image, 10);
  ::ros::Publisher wrench = nh.advertise<geometry_msgs::WrenchStamped>(t.fingertips[1].wrench, 10);
  ::ros::Publisher contact = nh.advertise<geometry_msgs::PointStamped>(t.fingertips[1].contact, 10);
  ::ros::Publisher heard = nh.advertise<std_msgs::String>(t.heard, 10);
  std::optional<trajectory_msgs::JointTrajectory> commanded;
  ::ros::Subscriber command = nh.subscribe<trajectory_msgs::JointTrajectory>(
      t.arm.command, 10,
      boost::function<void(const trajectory_msgs::JointTrajectory::ConstPtr&)>(
          [&](const trajectory_msgs::JointTrajectory::ConstPtr& m) { commanded = *m; }));
  ASSERT_TRUE(until([&] {
    return arm.getNumSubscribers() > 0 && image.getNumSubscribers() > 0 &&
           wrench.getNumSubscribers() > 0 && contact.getNumSubscribers() > 0 &&
           heard.getNumSubscribers() > 0 && command.getNumPublishers() > 0;
  }));

  sensor_msgs::JointState state;  // a driver's own order, with a joint the robot does not use
  state.name = {"a3", "other", "a1", "a2"};
  state.position = {3.0, 99.0, 1.0, 2.0};
  arm.publish(state);
  sensor_msgs::Image frame;
  frame.width = 2;
  frame.height = 1;
  frame.encoding = "bgr8";
  frame.step = 8;  // rows padded to 8 bytes
  frame.data = {10, 20, 30, 40, 50, 60, 0, 0};
  image.publish(frame);
  geometry_msgs::WrenchStamped w;
  w.wrench.force.z = 2.0;
  wrench.publish(w);
  geometry_msgs::PointStamped p;
  p.point.x = 0.4;
  contact.publish(p);
  std_msgs::String words;
  words.data = "touch the red block";
  heard.publish(words);

  SensorSnapshot s;
  std::vector<std::string> said_to_it;  // each call gives what was heard since the last
  for (int i = 0; i < 1000; ++i) {
    ::ros::WallDuration(0.01).sleep();
    robot.latest(7, s);
    said_to_it.insert(said_to_it.end(), s.heard.begin(), s.heard.end());
    if (!said_to_it.empty() && s.frame.taken == 7 && s.arm.q[0] == 1.0 &&
        s.fingertips[1].point.x() == 0.4 && s.fingertips[1].contact) {
      break;
    }
  }
  EXPECT_EQ(s.arm.q, (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(s.arm.tau, (std::vector<double>{0.0, 0.0, 0.0}));  // the driver gave no torques
  EXPECT_EQ(s.frame.rgb, (std::vector<std::uint8_t>{30, 20, 10, 60, 50, 40}));
  EXPECT_EQ(s.frame.taken, 7);  // new to the engine at the tick it came
  EXPECT_TRUE(s.fingertips[1].contact);
  EXPECT_EQ(s.fingertips[1].force.z(), 2.0);
  EXPECT_EQ(s.fingertips[1].point.x(), 0.4);
  EXPECT_FALSE(s.fingertips[0].contact);
  EXPECT_EQ(said_to_it, std::vector<std::string>{"touch the red block"});
  robot.latest(8, s);
  EXPECT_TRUE(s.heard.empty());
  EXPECT_EQ(s.frame.taken, 7) << "no new frame came";

  Commands c;
  c.arm.target = {0.1, 0.2, 0.3};
  c.arm.max_effort = {5.0, 6.0, 7.0};
  robot.command(8, c, /*lockstep=*/false, Wait(5000));
  ASSERT_TRUE(until([&] { return commanded.has_value(); }));
  EXPECT_EQ(commanded->joint_names, joints.arm);
  ASSERT_EQ(commanded->points.size(), 1u);  // no move running: the target, one tick on
  EXPECT_EQ(commanded->points[0].positions, c.arm.target);
  EXPECT_EQ(commanded->points[0].effort, c.arm.max_effort);
  EXPECT_EQ(commanded->points[0].time_from_start.toNSec(), 10'000'000u);
  EXPECT_EQ(commanded->header.stamp.toNSec(), 0u);  // "now", as a trajectory controller takes it

  // A move running: the tick's target one tick on, and where the move ends when it will.
  commanded.reset();
  c.arm.goal = {1.1, 1.2, 1.3};
  c.arm.goal_in = osm::milliseconds(1250);
  robot.command(9, c, /*lockstep=*/false, Wait(5000));
  ASSERT_TRUE(until([&] { return commanded.has_value(); }));
  ASSERT_EQ(commanded->points.size(), 2u);
  EXPECT_EQ(commanded->points[0].positions, c.arm.target);
  EXPECT_EQ(commanded->points[0].time_from_start.toNSec(), 10'000'000u);
  EXPECT_EQ(commanded->points[1].positions, c.arm.goal);
  EXPECT_EQ(commanded->points[1].effort, c.arm.max_effort);
  EXPECT_EQ(commanded->points[1].time_from_start.toNSec(), 1'250'000'000u);

  state.name = {"a1", "a2"};  // a3 missing: named, where the engine takes its readings
  state.position = {1.0, 2.0};
  arm.publish(state);
  bool refused = false;
  for (int i = 0; i < 1000 && !refused; ++i) {
    ::ros::WallDuration(0.01).sleep();
    try {
      robot.latest(9, s);
    } catch (const RosError& e) {
      refused = true;
      EXPECT_EQ(std::string(e.what()), t.arm.state + ": no joint 'a3' in the message");
    }
  }
  EXPECT_TRUE(refused);
}

}  // namespace
