// Thesis §4.2–4.3 (Trisk's hardware modules ran on networked computers): the HAL over
// ROS 1 topics, as the two ends of the link between the engine's process and the robot's (its
// drivers, or the simulator node, sim/ros). One cycle's readings and commands
// (hal/snapshot.hpp) travel as sensor_msgs/JointState (arm, hand, neck), sensor_msgs/Image and
// CameraInfo, geometry_msgs/WrenchStamped and PointStamped per fingertip (a contact is a
// nonzero force; the torque is the contact point × the force), trajectory_msgs/JointTrajectory
// (the tick's targets and effort caps one tick on, and where the running move ends when it
// will; stamped zero, "now", when free-running), std_msgs/String (speech in and out), and
// tf2_msgs/TFMessage on /tf and rosgraph_msgs/Clock on /clock from the robot's end.
//
// Two paces. Free-running (a real robot): each end takes the newest message on each topic.
// Lockstep (reproducible runs): the robot's end marks which readings make up tick t
// (lockstep.sensed), the engine's end waits for exactly those, ticks, and marks which commands
// answer it (lockstep.commanded); the robot's end waits for them before it steps. Message
// stamps carry the tick (t × the tick period, the simulated time /clock publishes, for nodes
// with use_sim_time). The wall clock bounds the waiting only — it
// decides whether a run fails (a RosError says what did not come), never what a tick computes.
//
// Compiled as C++17 (ROS's generated headers need it); this header is plain C++ for both sides.
#pragma once
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/base/time.hpp"
#include "hal/link_transform.hpp"
#include "hal/ros/schema_marker.hpp"
#include "hal/ros/topics.hpp"
#include "hal/snapshot.hpp"

namespace osm::hal::ros {

using Wait = std::chrono::milliseconds;

// Free-running: the newest message of each topic; lockstep: exactly tick t's (above).
enum class Pace { FreeRunning, Lockstep };

// This process in the ROS graph, as `node` (the master from ROS_MASTER_URI, this host's address
// from ROS_IP or ROS_HOSTNAME, as ROS has them). One a process; the ends below need it to live.
class Graph {
 public:
  // RosError if no master answers within `wait`. `remappings` are ROS's own command-line
  // arguments ("FROM:=TO", "__name:=NAME", "__ns:=NS"), as every ROS node takes them.
  Graph(const std::string& node, Wait wait, const std::vector<std::string>& remappings = {});
  ~Graph();
  // Until ROS shuts down (a node of the same name joins, the master or `rosnode kill` says so,
  // or a signal of shut_down_on_signals came).
  static bool running();
  // SIGINT, SIGTERM and SIGHUP ask ROS to shut down (as roscpp's own SIGINT handler does), so
  // a node's loop ends and it leaves the graph cleanly.
  static void shut_down_on_signals();
  // A parameter on the master (a name without a leading / is in the node's namespace).
  static void set_param(const std::string& name, const std::string& value);
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;
};

// The engine's end: subscribes to the readings, publishes the commands.
class RobotEnd {
 public:
  RobotEnd(const RosTopics& topics, const JointNames& joints, SimTime tick);
  ~RobotEnd();
  RobotEnd(const RobotEnd&) = delete;
  RobotEnd& operator=(const RobotEnd&) = delete;

  // Forgets what was received: a new run starts at tick 0.
  void restart();
  // The camera's intrinsics from the first camera_info since restart(); RosError after `wait`.
  Intrinsics camera(Wait wait);
  // Lockstep: the readings that make up tick `now` (heard: just this tick's); RosError naming
  // what did not come within `wait`, or a reading that does not fit the robot.
  void sensed(Tick now, SensorSnapshot& into, Wait wait);
  // Free-running: the newest reading of each topic; a frame (stamped `now`) if one came since.
  void latest(Tick now, SensorSnapshot& into);
  // Tick `now`'s commands; in lockstep, first waits until the robot's end listens, and then
  // marks them complete.
  void command(Tick now, const Commands& commands, bool lockstep, Wait wait);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What a command may ask of one joint (the robot model's, ros_body.hpp's joint_limits): a
// position within [lower, upper] unless it turns without end; `effort`, the joint's own most
// torque, is what a command that gives no effort means.
struct JointLimit {
  double lower = 0, upper = 0, effort = 0;
  bool continuous = false;
};
struct JointLimits {
  std::vector<JointLimit> arm, hand, neck;  // in JointNames order
};

// The robot's end: publishes the readings, subscribes to the commands. A driver's topics are
// published whether or not anything listens, with what robot_state_publisher would give beside
// them (in the node's namespace): tf (the moving links, hal/link_tree.hpp), tf_static (the fixed
// ones, latched) and joint_states (every joint in one message). Stamps: in lockstep, and
// free-running when the parameter /use_sim_time is true, the simulated time (tick × the tick
// period), which /clock then carries each tick; else ROS time.
//
// A command means what it means to a ROS joint trajectory controller: the joints it names (a
// few or all, in any order) go to its first point's positions, with its efforts as the most
// torque each may use — none given: the joint's own limit; the joints it does not name hold their
// last target (none yet: where they are). A command naming a joint the device lacks, a position
// that is not a number or outside the joint's limits, or an effort below zero is refused — a
// warning on /rosout, the device keeps its last command — and the node goes on.
class HardwareEnd {
 public:
  HardwareEnd(const RosTopics& topics, const JointNames& joints, const JointLimits& limits,
              SimTime tick, Pace pace);
  ~HardwareEnd();
  HardwareEnd(const HardwareEnd&) = delete;
  HardwareEnd& operator=(const HardwareEnd&) = delete;

  // A new run: the camera's intrinsics (latched, and again with every frame), nothing received.
  void restart(const Intrinsics& camera);
  // Tick `now`'s readings and the links' transforms, with the frame if it is newer than the
  // last published; in lockstep, first waits until the engine's end listens, and then marks
  // them complete.
  void publish(Tick now, const SensorSnapshot& snapshot, const std::vector<LinkTransform>& links,
               Wait wait);
  // Whether stamps are the simulated time (and /clock is published).
  bool sim_time() const;
  // Lockstep: the commands that answer tick `now` (a device not commanded: empty).
  void commanded(Tick now, Commands& into, Wait wait);
  // Free-running: the newest command of each device (none yet: empty), what was said since.
  void latest(Commands& into);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The engine's belief, live: its object schemas as a visualization_msgs/MarkerArray on
// osm/belief (in the node's namespace), for rviz — a marker each and a DELETE for each schema
// gone, as in a bag (bag.hpp). Stamped with the tick's simulated time (lockstep) or ROS time.
class BeliefPublisher {
 public:
  BeliefPublisher(const std::string& frame, SimTime tick, Pace pace);
  ~BeliefPublisher();
  BeliefPublisher(const BeliefPublisher&) = delete;
  BeliefPublisher& operator=(const BeliefPublisher&) = delete;
  void publish(Tick now, const std::vector<SchemaMarker>& schemas);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Text each way on a topic of its own (the scenario harness's control and world, sim/ros).
class TextLink {
 public:
  TextLink(const std::string& send_topic, const std::string& receive_topic);
  ~TextLink();
  TextLink(const TextLink&) = delete;
  TextLink& operator=(const TextLink&) = delete;

  // Waits until the other side listens; RosError after `wait`.
  void send(const std::string& text, Wait wait);
  // The next text received, in order; nothing within `wait`.
  std::optional<std::string> receive(Wait wait);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace osm::hal::ros
