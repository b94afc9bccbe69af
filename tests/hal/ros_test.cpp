// The HAL over ROS 1 (hal/ros, sim/ros). The test starts its own rosmaster on
// 127.0.0.1 at a free port with a private ROS_HOME, runs `osm run FILE --hal ros` (the engine
// here, the simulator in an osm sim-node it starts) and stops exactly the processes it started.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hal/ros/topics.hpp"
#include "tests/hal/ros_master.hpp"
#include "tests/tools/osm_process.hpp"

namespace {

using osm_tools_test::slurp;
using osm_tools_test::write_temp;

const std::string kRoot = OSM_SOURCE_DIR;
// Sets a parameter on the master (ROS's XML-RPC API; rosparam is not needed).
const char* const kSetParam =
    "python3 -c \"import os, xmlrpc.client as x; "
    "x.ServerProxy(os.environ['ROS_MASTER_URI']).setParam('/osm_test', ";

// A name of this process's own for a file in the temporary folder (the debug and the ASan
// builds' tests may run at once), and its path.
std::string unique(const std::string& name) {
  return "osm-ros-" + std::to_string(::getpid()) + "-" + name;
}
std::string scratch(const std::string& name) { return ::testing::TempDir() + unique(name); }

struct Outcome {
  int status = -1;
  std::string out;
  bool group_left = true;  // a process of its group outlived it
};

// `osm ARGS...` to its end; whether it left a process of its own behind.
Outcome osm(std::vector<std::string> args, const std::string& name) {
  const char* bin = std::getenv("OSM_BIN");
  EXPECT_NE(bin, nullptr) << "OSM_BIN names the osm binary under test";
  args.insert(args.begin(), bin ? bin : "osm");
  const std::string log = scratch(name + ".log");
  const pid_t pid = ros_test::start(args, log);
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(log);
  r.group_left = ::kill(-pid, 0) == 0 || errno != ESRCH;
  if (r.group_left) ::kill(-pid, SIGKILL);
  return r;
}

// A scene for the node alone, free-running: the arm and one block.
std::string alone_scenario() {
  return write_temp(
      unique("ros-alone.yaml"),
      "name: alone\nduration: 60\nscene:\n  objects:\n"
      "    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, at: [0.45, 0.1]}\n");
}

class RosBackend : public ros_test::WithMaster {};

// Done when: the engine and the simulator in two processes run a thesis scenario to the same
// trace, byte for byte, as the two in one process (lockstep: the same readings each tick).
TEST_F(RosBackend, AScenarioOverRosGivesTheInProcessTraceByteForByte) {
  const std::string scenario = kRoot + "/scenarios/token_test/touch_two.yaml";
  const std::string here = scratch("ros-here.jsonl");
  const std::string over = scratch("ros-over.jsonl");
  const Outcome local = osm({"run", scenario, "--quiet", "--trace", here}, "ros-here");
  const Outcome ros =
      osm({"run", scenario, "--quiet", "--trace", over, "--hal", "ros"}, "ros-over");
  ASSERT_EQ(local.status, 0) << local.out;
  EXPECT_EQ(ros.status, 0) << ros.out;
  EXPECT_NE(ros.out.find("4 of 4 expectations met"), std::string::npos) << ros.out;
  EXPECT_NE(ros.out.find("osm sim-node: token-touch-two (seed 5)"), std::string::npos) << ros.out;
  const std::string a = slurp(here), b = slurp(over);
  EXPECT_GT(a.size(), 100'000u);
  EXPECT_TRUE(a == b) << "the traces differ (" << a.size() << " and " << b.size() << " bytes)";
  EXPECT_FALSE(ros.group_left) << "osm run left its simulator node running";
  const auto nodes = osm_tools_test::shell("timeout 60 rosnode list");
  EXPECT_EQ(nodes.out.find("/osm_"), std::string::npos) << "a stale node\n" << nodes.out;
}

// A scenario chain (`after:`) is runs one after another — the robot remembering the earlier
// ones' outcomes — each in the same node.
TEST_F(RosBackend, AScenarioChainRunsInTheSameNodeRunAfterRun) {
  const std::string chained = kRoot + "/scenarios/token_test/questions.yaml";
  const Outcome local = osm({"run", chained, "--quiet"}, "ros-chain-here");
  const Outcome ros = osm({"run", chained, "--quiet", "--hal", "ros"}, "ros-chain-over");
  ASSERT_EQ(local.status, 0) << local.out;
  EXPECT_EQ(ros.status, 0) << ros.out;
  const auto hash = [](const std::string& out) { return out.substr(out.rfind("trace hash")); };
  EXPECT_EQ(hash(ros.out), hash(local.out)) << ros.out;
  EXPECT_NE(ros.out.find("osm sim-node: cannot-lift"), std::string::npos) << ros.out;
  EXPECT_NE(ros.out.find("osm sim-node: token-questions"), std::string::npos) << ros.out;
}

// Free-running, as over a real robot: a controller on its own 100 Hz clock over the topics
// (tools/embedding/ros_controller) and the simulator node free-running on the wall clock as a
// robot's drivers would; asked by voice, the robot taps the block it was asked to, and no other.
// Both on the wall clock: the assertion holds only where both keep their 100 Hz.
TEST_F(RosBackend, FreeRunningAControllerOverTheTopicsDoesWhatItIsAsked) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "a sanitizer build's controller cannot keep 100 Hz on the wall clock (its "
                  "vision runs several times slower); the lockstep tests cover these paths";
#endif
  const std::string scenario = write_temp(
      unique("ros-free.yaml"),
      "name: free-running\nseed: 3\nduration: 30\nscene:\n  objects:\n"
      "    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.1, "
      "at: [0.45, 0.1]}\n"
      "    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, "
      "at: [0.45, -0.1]}\n"
      "events:\n  - {at: 3.0, say: \"Touch the green block.\"}\n");
  const char* bin = std::getenv("OSM_BIN");
  const char* controller = std::getenv("OSM_ROS_CONTROLLER");
  ASSERT_TRUE(bin && controller) << "tests/hal/meson.build sets OSM_BIN and OSM_ROS_CONTROLLER";
  const std::string node_log = scratch("ros-free-node.log");
  const std::string engine_log = scratch("ros-free-engine.log");
  // The controller first: the node publishes from its first tick, listened to or not.
  const pid_t engine = ros_test::start({controller, "30"}, engine_log);
  const pid_t node = ros_test::start({bin, "sim-node", "--free-running", scenario}, node_log);
  int node_status = 0, engine_status = 0;
  ::waitpid(engine, &engine_status, 0);
  ::waitpid(node, &node_status, 0);
  const std::string robot = slurp(engine_log), world = slurp(node_log);
  EXPECT_TRUE(WIFEXITED(engine_status) && WEXITSTATUS(engine_status) == 0) << robot;
  EXPECT_TRUE(WIFEXITED(node_status) && WEXITSTATUS(node_status) == 0) << world;
  EXPECT_NE(robot.find("3000 ticks at 100 Hz"), std::string::npos) << robot;
  EXPECT_NE(robot.find("the green block;"), std::string::npos) << robot;
  EXPECT_NE(world.find("the robot says \"okay\""), std::string::npos) << world;
  EXPECT_NE(world.find("the hand touched [green_block]"), std::string::npos) << world;
}

// The simulator node alone is an ordinary ROS driver: it publishes whether or not anyone listens,
// takes ROS's own remappings and node name, and ROS's command-line tools see it.
TEST_F(RosBackend, TheNodeAloneIsSeenByRostopicAndRosnodeUnderItsRemappedNames) {
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  const std::string scenario = alone_scenario();
  const std::string log = scratch("ros-alone-node.log");
  const pid_t node = ros_test::start({bin, "sim-node", "--free-running", scenario, "__name:=sim2",
                                      "/trisk/arm/joint_states:=/sim2/arm_joints"},
                                     log);
  const auto echo = osm_tools_test::shell("timeout 60 rostopic echo -n 1 /sim2/arm_joints");
  const auto info = osm_tools_test::shell("timeout 60 rosnode info /sim2");
  const auto hand = osm_tools_test::shell("timeout 60 rostopic echo -n 1 /trisk/hand/joint_states");
  const auto hz = osm_tools_test::shell(
      "PYTHONUNBUFFERED=1 timeout -s INT 6 rostopic hz /trisk/neck/joint_states");
  const auto tf = osm_tools_test::shell("timeout 60 rostopic echo -n 1 /tf");
  const auto tf_static = osm_tools_test::shell("timeout 60 rostopic echo -n 1 /tf_static");
  const auto joints = osm_tools_test::shell("timeout 60 rostopic echo -n 1 /joint_states");
  const auto described = osm_tools_test::shell(
      "python3 -c \"import os, xmlrpc.client as x; print(x.ServerProxy(os.environ["
      "'ROS_MASTER_URI']).getParam('/osm_test', '/robot_description')[2])\"");
  const auto image =
      osm_tools_test::shell("timeout 60 rostopic echo -n 1 --noarr /trisk/camera/camera_info");
  ::kill(-node, SIGKILL);
  int raw = 0;
  ::waitpid(node, &raw, 0);
  // As robot_state_publisher gives them: /tf the moving links, /tf_static (latched) the fixed
  // ones — the tool frame and the camera's optical frame that its images name; stamps in ROS
  // time; /joint_states every joint in one message; the URDF as /robot_description.
  EXPECT_EQ(tf.status, 0) << tf.out;
  for (const char* link : {"shoulder", "forearm", "palm", "finger_2_link", "head"}) {
    EXPECT_NE(tf.out.find("child_frame_id: \"" + std::string(link) + "\""), std::string::npos)
        << link << "\n"
        << tf.out;
  }
  EXPECT_EQ(tf_static.status, 0) << tf_static.out;
  for (const char* link : {"tool", "camera", "camera_optical"}) {
    const std::string child = "child_frame_id: \"" + std::string(link) + "\"";
    EXPECT_NE(tf_static.out.find(child), std::string::npos) << link << "\n" << tf_static.out;
    EXPECT_EQ(tf.out.find(child), std::string::npos) << link << " is fixed\n" << tf.out;
  }
  EXPECT_EQ(joints.status, 0) << joints.out;
  EXPECT_NE(joints.out.find("  - shoulder_yaw\n"), std::string::npos) << joints.out;
  EXPECT_NE(joints.out.find("  - finger_3\n"), std::string::npos) << joints.out;
  EXPECT_NE(joints.out.find("  - neck_tilt\n"), std::string::npos) << joints.out;
  EXPECT_NE(described.out.find("<robot name=\"trisk\">"), std::string::npos) << described.out;
  EXPECT_NE(described.out.find("<visual>"), std::string::npos) << described.out;
  EXPECT_NE(image.out.find("frame_id: \"camera_optical\""), std::string::npos) << image.out;
  const auto secs = [](const std::string& out) {
    const std::size_t at = out.find("secs: ");
    return at == std::string::npos ? -1L : std::atol(out.c_str() + at + 6);
  };
  EXPECT_GT(secs(tf.out), 1'000'000'000L) << "ROS time, not the tick clock from 0\n" << tf.out;
  EXPECT_EQ(echo.status, 0) << echo.out << slurp(log);
  EXPECT_NE(echo.out.find("position: ["), std::string::npos) << echo.out;
  EXPECT_NE(echo.out.find("name: \n  - shoulder_yaw"), std::string::npos) << echo.out;
  EXPECT_EQ(info.status, 0) << info.out;
  EXPECT_NE(info.out.find("Node [/sim2]"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("/sim2/arm_joints"), std::string::npos) << info.out;
  EXPECT_EQ(hand.status, 0) << hand.out;
  EXPECT_NE(hand.out.find("position: ["), std::string::npos) << hand.out;
  EXPECT_NE(hz.out.find("average rate: "), std::string::npos) << hz.out;  // its own clock's
  // With /use_sim_time, the simulated time: on /clock, and in the stamps.
  ASSERT_EQ(osm_tools_test::shell(std::string(kSetParam) + "'/use_sim_time', True)\"").status, 0);
  const pid_t timed = ros_test::start({bin, "sim-node", "--free-running", scenario}, log);
  const auto clock = osm_tools_test::shell("timeout 60 rostopic echo -n 1 /clock");
  const auto timed_tf = osm_tools_test::shell("timeout 60 rostopic echo -n 1 /tf");
  ::kill(-timed, SIGKILL);
  ::waitpid(timed, &raw, 0);
  osm_tools_test::shell(std::string(kSetParam) + "'/use_sim_time', False)\"");
  EXPECT_EQ(clock.status, 0) << clock.out << slurp(log);
  EXPECT_GE(secs(clock.out), 0L) << clock.out;
  EXPECT_LT(secs(clock.out), 60L) << clock.out;
  EXPECT_LT(secs(timed_tf.out), 60L) << timed_tf.out;
  EXPECT_NE(slurp(log).find("stamps: simulated time, on /clock"), std::string::npos) << slurp(log);
  // A remapping that is none is bad usage.
  const Outcome bad = osm({"sim-node", "--free-running", scenario, ":=x"}, "ros-bad-remap");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("':=x' is no ROS remapping (FROM:=TO)"), std::string::npos) << bad.out;
}

// A client's arm joint before and after its command (tests/hal/ros_client.py's "joint" lines).
struct Moved {
  double before = 0, after = 0;
};
std::map<std::string, Moved> arm_of(const std::string& out, const std::string& ns) {
  std::map<std::string, Moved> joints;
  std::istringstream lines(out);
  for (std::string word, name, robot; lines >> word;) {
    if (word != "joint") continue;
    Moved m;
    lines >> robot >> name >> m.before >> m.after;
    if (robot == ns) joints[name] = m;
  }
  return joints;
}

// The client in Debian's Python, as a ROS user's own script (tools/setup.sh installs rospy's
// message packages).
osm_tools_test::Result client(const std::string& args) {
  return osm_tools_test::shell("timeout 120 /usr/bin/python3 " + kRoot +
                               "/tests/hal/ros_client.py " + args);
}

// Done when: a trajectory as rqt_joint_trajectory_controller, MoveIt and most scripts send it —
// no efforts, only some joints — moves those joints where told and the others hold; a malformed
// command is refused with a warning on /rosout, and the node stays up.
TEST_F(RosBackend, AClientsTrajectoryMovesTheJointsItNamesAndTheRestHold) {
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  const std::string log = scratch("ros-client-node.log");
  const pid_t node = ros_test::start({bin, "sim-node", "--free-running", alone_scenario()}, log);
  const auto r = client("':shoulder_yaw=-1.0,elbow=1.2' --bad ''");
  ::kill(node, SIGTERM);
  int raw = 0;
  ::waitpid(node, &raw, 0);
  ASSERT_EQ(r.status, 0) << r.out << slurp(log);
  const std::map<std::string, Moved> arm = arm_of(r.out, "/");
  ASSERT_EQ(arm.size(), 6u) << r.out;
  EXPECT_NEAR(arm.at("shoulder_yaw").after, -1.0, 0.02) << r.out;
  EXPECT_NEAR(arm.at("elbow").after, 1.2, 0.02) << r.out;
  for (const char* held : {"shoulder_pitch", "wrist_roll", "wrist_pitch", "tool_roll"}) {
    EXPECT_NEAR(arm.at(held).after, arm.at(held).before, 0.02) << held << "\n" << r.out;
  }
  for (const char* refused :
       {"no joint 'wrist_bogus' on this device", "the position of 'elbow' is not a number",
        "'elbow' to 9 rad is outside its limits [-2.8, 2.8]"}) {
    EXPECT_NE(r.out.find("warning /trisk/arm/command: command refused: " + std::string(refused)),
              std::string::npos)
        << refused << "\n"
        << r.out;
  }
  EXPECT_NE(r.out.find("alive /"), std::string::npos) << r.out;
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << slurp(log);
}

// Two simulated robots on one master, under __ns:=robot1 and __ns:=robot2: every topic is in its
// node's namespace, and each robot's commands move only it.
TEST_F(RosBackend, TwoNamespacedRobotsShareAMasterAndEachMovesOnlyByItsOwnCommands) {
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  const std::string scenario = alone_scenario();
  const pid_t one = ros_test::start({bin, "sim-node", "--free-running", scenario, "__ns:=robot1"},
                                    scratch("ros-robot1.log"));
  const pid_t two = ros_test::start({bin, "sim-node", "--free-running", scenario, "__ns:=robot2"},
                                    scratch("ros-robot2.log"));
  // Two controllers at once, each commanding its own robot.
  auto other =
      std::async(std::launch::async, [] { return client("'robot2:shoulder_yaw=-2.0,elbow=1.0'"); });
  const auto first = client("'robot1:shoulder_yaw=-1.0'");
  const auto second = other.get();
  osm_tools_test::Result r{first.status != 0 ? first.status : second.status,
                           first.out + second.out};
  const auto nodes = osm_tools_test::shell("timeout 60 rosnode list");
  for (const pid_t p : {one, two}) {
    ::kill(p, SIGTERM);
    int raw = 0;
    ::waitpid(p, &raw, 0);
  }
  ASSERT_EQ(r.status, 0) << r.out;
  const std::map<std::string, Moved> a = arm_of(r.out, "robot1"), b = arm_of(r.out, "robot2");
  ASSERT_EQ(a.size(), 6u) << r.out;
  ASSERT_EQ(b.size(), 6u) << r.out;
  EXPECT_NEAR(a.at("shoulder_yaw").after, -1.0, 0.02) << r.out;
  EXPECT_NEAR(a.at("elbow").after, a.at("elbow").before, 0.02) << "robot2's elbow moved robot1's\n"
                                                               << r.out;
  EXPECT_NEAR(b.at("shoulder_yaw").after, -2.0, 0.02) << r.out;
  EXPECT_NEAR(b.at("elbow").after, 1.0, 0.02) << r.out;
  EXPECT_NE(nodes.out.find("/robot1/osm_sim"), std::string::npos) << nodes.out;
  EXPECT_NE(nodes.out.find("/robot2/osm_sim"), std::string::npos) << nodes.out;
}

// `rosnode kill`, SIGINT and SIGTERM end the free-running node cleanly: its summary, exit 0
// within a second, and the master no longer lists it.
TEST_F(RosBackend, RosnodeKillAndSignalsEndTheNodeCleanlyAndItLeavesTheGraph) {
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  const std::string scenario = alone_scenario();
  for (const std::string how : {"rosnode kill", "SIGINT", "SIGTERM"}) {
    const std::string log = scratch("ros-kill.log");
    const pid_t node = ros_test::start({bin, "sim-node", "--free-running", scenario}, log);
    ASSERT_EQ(
        osm_tools_test::shell("timeout 60 rostopic echo -n 1 /trisk/neck/joint_states").status, 0)
        << slurp(log);
    const auto asked = std::chrono::steady_clock::now();
    if (how == "rosnode kill") {
      EXPECT_EQ(osm_tools_test::shell("timeout 60 rosnode kill /osm_sim").status, 0) << how;
    } else {
      ::kill(node, how == "SIGINT" ? SIGINT : SIGTERM);
    }
    int raw = 0;
    pid_t ended = 0;
    while ((ended = ::waitpid(node, &raw, WNOHANG)) == 0 &&
           std::chrono::steady_clock::now() - asked < std::chrono::seconds(10)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const auto took = std::chrono::steady_clock::now() - asked;
    if (ended == 0) {
      ::kill(-node, SIGKILL);
      ::waitpid(node, &raw, 0);
    }
    const std::string out = slurp(log);
    EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << how << "\n" << out;
    EXPECT_LT(took, std::chrono::seconds(1)) << how;
    EXPECT_NE(out.find("osm sim-node: shut down at "), std::string::npos) << how << "\n" << out;
    EXPECT_NE(out.find("the hand touched ["), std::string::npos) << how << "\n" << out;
    const auto nodes = osm_tools_test::shell("timeout 60 rosnode list");
    EXPECT_EQ(nodes.out.find("/osm_sim"), std::string::npos) << how << "\n" << nodes.out;
  }
}

// roslaunch starts the node from the shipped launch file (tools/ros: a ROS package named osm)
// with its parameters: the namespace, the scenario, how long; it ends by itself, cleanly.
TEST_F(RosBackend, RoslaunchStartsTheNodeFromTheShippedLaunchFile) {
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  if (osm_tools_test::shell("command -v roslaunch").status != 0) {
    GTEST_SKIP() << "no roslaunch (tools/setup.sh installs python3-roslaunch)";
  }
  const std::string log = scratch("ros-launch.log");
  const pid_t launch =
      ros_test::start({"env", "ROS_PACKAGE_PATH=" + kRoot + "/tools/ros:/usr/share", "roslaunch",
                       kRoot + "/tools/ros/trisk.launch", "scenario:=" + alone_scenario(),
                       "ns:=robot3", "seconds:=12", "rviz:=false", std::string("osm:=") + bin},
                      log);
  const auto joints = osm_tools_test::shell("timeout 60 rostopic echo -n 1 /robot3/joint_states");
  const auto nodes = osm_tools_test::shell("timeout 60 rosnode list");
  const auto described = osm_tools_test::shell(
      "python3 -c \"import os, xmlrpc.client as x; print(x.ServerProxy(os.environ["
      "'ROS_MASTER_URI']).getParam('/osm_test', '/robot3/robot_description')[2])\"");
  int raw = 0;
  ::waitpid(launch, &raw, 0);
  const std::string out = slurp(log);
  EXPECT_EQ(joints.status, 0) << joints.out << out;
  EXPECT_NE(joints.out.find("  - neck_pan\n"), std::string::npos) << joints.out;
  EXPECT_NE(nodes.out.find("/robot3/osm_sim"), std::string::npos) << nodes.out;
  EXPECT_NE(described.out.find("<robot name=\"trisk\">"), std::string::npos) << described.out;
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << out;
  EXPECT_NE(out.find("osm sim-node: alone, free-running for 12.0 s"), std::string::npos) << out;
  EXPECT_NE(out.find("process has finished cleanly"), std::string::npos) << out;
}

// rviz, with the shipped view (tools/ros/trisk.rviz), on a virtual display (Xvfb) against the
// node and `osm run --hal ros`: it shows the robot model (its visual geometry, from
// robot_description and tf) and the object schemas' markers (osm/belief), without an error.
// The screenshot is kept in the temporary folder (docs/ros.md shows one).
TEST_F(RosBackend, RvizShowsTheRobotModelAndTheObjectSchemas) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "rviz is the same in every build; the debug build runs this (the sanitizers "
                  "check osm run --hal ros in the lockstep tests)";
#endif
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  if (osm_tools_test::shell("command -v rviz && command -v Xvfb").status != 0) {
    GTEST_SKIP() << "no rviz or Xvfb to make a display with (tools/setup.sh installs both)";
  }
  int display = 90 + ::getpid() % 100;  // a display number nobody uses
  while (std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(display))) ++display;
  const std::string screen = scratch("xvfb");
  std::filesystem::create_directories(screen);
  const pid_t xvfb = ros_test::start({"Xvfb", ":" + std::to_string(display), "-screen", "0",
                                      "1024x768x24", "-fbdir", screen, "-nolisten", "tcp"},
                                     scratch("xvfb.log"));
  const std::string socket = "/tmp/.X11-unix/X" + std::to_string(display);
  for (int i = 0; i < 400 && !std::filesystem::exists(socket); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // until it listens, ≤ 20 s
  }
  if (!std::filesystem::exists(socket)) {
    ::kill(-xvfb, SIGKILL);
    int raw = 0;
    ::waitpid(xvfb, &raw, 0);
    GTEST_SKIP() << "Xvfb could make no display here: " << slurp(scratch("xvfb.log"));
  }
  ASSERT_EQ(osm_tools_test::shell(std::string(kSetParam) + "'/use_sim_time', True)\"").status, 0);
  const pid_t node = ros_test::start({bin, "sim-node"}, scratch("rviz-node.log"));
  const std::string rviz_log = scratch("rviz.log");
  const pid_t rviz = ros_test::start(
      {"env", "DISPLAY=:" + std::to_string(display), "rviz", "-d", kRoot + "/tools/ros/trisk.rviz"},
      rviz_log);
  bool listening = false;  // rviz subscribed to the markers, ≤ 120 s
  for (int i = 0; i < 240 && !listening; ++i) {
    listening = osm_tools_test::shell("timeout 20 rostopic info /osm/belief").out.find("/rviz") !=
                std::string::npos;
    if (!listening) std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  const Outcome run = osm({"run", kRoot + "/scenarios/token_test/touch_two.yaml", "--quiet",
                           "--hal", "ros", "--sim-node", "external"},
                          "rviz-run");
  std::this_thread::sleep_for(std::chrono::seconds(3));  // rviz draws what came last
  const std::string png = scratch("rviz.png");
  const auto shot = osm_tools_test::shell(
      "/usr/bin/python3 " + kRoot + "/tests/hal/screenshot.py " + screen + "/Xvfb_screen0 " + png);
  for (const pid_t p : {rviz, node, xvfb}) {
    ::kill(-p, SIGTERM);
    int raw = 0;
    ::waitpid(p, &raw, 0);
  }
  osm_tools_test::shell(std::string(kSetParam) + "'/use_sim_time', False)\"");
  EXPECT_TRUE(listening) << slurp(rviz_log);
  EXPECT_EQ(run.status, 0) << run.out;
  ASSERT_EQ(shot.status, 0) << shot.out;
  long paint = 0, markers = 0, colours = 0;
  std::sscanf(shot.out.c_str() + shot.out.find("paint"), "paint %ld", &paint);
  std::sscanf(shot.out.c_str() + shot.out.find("markers"), "markers %ld", &markers);
  std::sscanf(shot.out.c_str() + shot.out.find("colours"), "colours %ld", &colours);
  EXPECT_GT(colours, 1000) << "a blank screen\n" << shot.out << png;
  EXPECT_GT(paint, 5000) << "the robot model is not shown\n" << shot.out << png;
  EXPECT_GT(markers, 500) << "the object schemas are not shown\n" << shot.out << png;
  const std::string log = slurp(rviz_log);
  EXPECT_EQ(log.find("[ERROR]"), std::string::npos) << log;
  std::printf("the screenshot: %s\n%s", png.c_str(), shot.out.c_str());
}

// Never hang: with no simulator node, the run fails within its wait and says what is missing.
TEST_F(RosBackend, NoSimulatorNodeFailsTheRunWithAClearError) {
  const Outcome r = osm({"run", kRoot + "/scenarios/token_test/touch_two.yaml", "--hal", "ros",
                         "--sim-node", "external", "--ros-wait-ms", "1500"},
                        "ros-no-node");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("nobody listens on /osm/scenario/control"), std::string::npos) << r.out;
}

// Never hang: a node that dies mid-run fails the run within its wait, saying what stayed silent.
TEST_F(RosBackend, ANodeThatDiesMidRunFailsTheRunWithinItsWait) {
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  const std::string node_log = scratch("ros-dying-node.log");
  const std::string run_log = scratch("ros-dying-run.log");
  const pid_t node = ros_test::start({bin, "sim-node"}, node_log);
  const pid_t run =
      ros_test::start({bin, "run", kRoot + "/scenarios/token_test/touch_two.yaml", "--hal", "ros",
                       "--sim-node", "external", "--ros-wait-ms", "5000", "--progress", "--quiet"},
                      run_log);
  for (int i = 0; i < 1200 && slurp(run_log).find("@progress 2 ") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // until 2 s are run, ≤ 60 s
  }
  ::kill(-node, SIGKILL);
  int raw = 0;
  ::waitpid(node, &raw, 0);
  ::waitpid(run, &raw, 0);
  const std::string out = slurp(run_log);
  EXPECT_NE(out.find("@progress 2 "), std::string::npos) << out << slurp(node_log);
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 2) << out;
  EXPECT_NE(out.find("within 5000 ms"), std::string::npos) << out;
  EXPECT_EQ(out.find("expectations met"), std::string::npos) << out;
}

TEST_F(RosBackend, NoMasterIsAClearError) {
  const std::string uri = std::getenv("ROS_MASTER_URI");
  ::setenv("ROS_MASTER_URI", ("http://127.0.0.1:" + std::to_string(ros_test::free_port())).c_str(),
           1);
  const Outcome r = osm({"run", kRoot + "/scenarios/token_test/touch_two.yaml", "--hal", "ros",
                         "--ros-wait-ms", "500"},
                        "ros-no-master");
  ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("no ROS master answers at http://127.0.0.1:"), std::string::npos) << r.out;
  EXPECT_FALSE(r.group_left) << "osm run left its simulator node running";
}

TEST(RosController, TheDocsShowTheRosControllerWhichIsUnderFiftyLines) {
  const std::string controller = slurp(kRoot + "/tools/embedding/ros_controller.cpp");
  ASSERT_FALSE(controller.empty());
  EXPECT_LT(std::count(controller.begin(), controller.end(), '\n'), 50);
  EXPECT_NE(slurp(kRoot + "/docs/ros.md").find("```cpp\n" + controller + "```"), std::string::npos)
      << "docs/ros.md shows tools/embedding/ros_controller.cpp verbatim";
}

// The topics' names come from one file; a wrong one is named with its line and field.
TEST(RosTopics, TheFileNamesEveryTopicAndAWrongOneIsNamedWithItsLineAndField) {
  const osm::hal::ros::RosTopics t = osm::hal::ros::load_topics(kRoot + "/hal/ros/topics.yaml");
  EXPECT_EQ(t.arm.state, "trisk/arm/joint_states");  // in the node's namespace
  EXPECT_EQ(t.fingertips[2].contact, "trisk/hand/finger_3/contact");
  EXPECT_EQ(t.world, "osm/scenario/world");
  std::string text = slurp(kRoot + "/hal/ros/topics.yaml");
  text.replace(text.find("  command: trisk/neck/command"), 29, "  command: ");
  const std::string bad = write_temp(unique("bad-topics.yaml"), text);
  try {
    osm::hal::ros::load_topics(bad);
    FAIL() << "a missing name was taken";
  } catch (const osm::hal::ros::RosError& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":15: field 'neck.command'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
