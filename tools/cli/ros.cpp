// `osm sim-node`, and ROS for `osm run --hal ros` — see ros.hpp.
#include "tools/cli/ros.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "engine/base/errors.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/data.hpp"
#include "tools/cli/scenario_setup.hpp"
#ifdef OSM_ROS
#include "hal/ros/bridge.hpp"
#include "sim/ros/remote_world.hpp"
#include "sim/ros/sim_node.hpp"
#include "tools/report/belief_markers.hpp"
#endif

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm sim-node [--topics FILE] [--ros-wait-ms N] [FROM:=TO ...]\n"
    "       osm sim-node --free-running FILE.yaml [--seconds S] [--topics FILE] [FROM:=TO ...]\n"
    "\n"
    "Runs the simulator as a ROS node (docs/ros.md): the ODE scene and the simulated Trisk's\n"
    "devices of each scenario run that `osm run FILE --hal ros --sim-node external` begins,\n"
    "over the HAL's ROS topics, in lockstep with the engine. Runs until stopped. The master is\n"
    "ROS_MASTER_URI's; this host's address ROS_IP's or ROS_HOSTNAME's. Besides the HAL's topics\n"
    "it publishes what robot_state_publisher would: tf (the moving links), tf_static (the fixed\n"
    "ones), joint_states (every joint) and the parameter robot_description — all in its\n"
    "namespace (__ns:=NS). A command names some or all of a device's joints (the rest hold);\n"
    "no effort means the joint's limit; a bad one is refused on /rosout. Its stamps are the\n"
    "simulated time, on /clock, in lockstep and when /use_sim_time is true, else ROS time.\n"
    "  --topics FILE     the topics' names (default: hal/ros/topics.yaml)\n"
    "  --ros-wait-ms N   the longest a tick waits for the engine (default 10000)\n"
    "  --free-running FILE.yaml\n"
    "                    instead, the scenario's scene and its timed events on the wall clock\n"
    "                    for S seconds (default, or 0: its duration), as a robot's drivers would "
    "run,\n"
    "                    for an engine on its own clock (tools/embedding/ros_controller),\n"
    "                    publishing whether or not anything listens; prints what the robot\n"
    "                    says and, at the end, how many ticks ran late and what the hand\n"
    "                    touched\n"
    "  FROM:=TO          ROS's own remappings: a topic's name (/trisk/arm/joint_states:=/arm),\n"
    "                    the node's (__name:=sim2, default osm_sim), its namespace (__ns:=NS)\n"
    "Stopped by `rosnode kill`, SIGINT, SIGTERM or SIGHUP, it leaves the ROS graph, prints its\n"
    "summary and exits 0.\n"
    "Exit status: 0 when ROS shuts it down or a free run ends, 2 no master within the wait,\n"
    "a bad topics file, scenario or remapping, or bad usage.\n";

}  // namespace

std::string default_topics_file() { return data_dir() + "/hal/ros/topics.yaml"; }

#ifdef OSM_ROS

namespace {

// The belief's object schemas, live on osm/belief as the run goes.
class LiveBelief : public sim::RunObserver {
 public:
  explicit LiveBelief(const std::string& frame)
      : markers_(behaviors_dir() + "/vision/colors.train"),
        pub_(frame, EngineConfig{}.tick_period, hal::ros::Pace::Lockstep) {}
  void record(const Traced& event) override { markers_.noticed(event); }
  void ticked(const Engine& engine, const hal::Robot&) override {
    if (markers_.due(engine.now())) pub_.publish(engine.now(), markers_.of(engine));
  }

 private:
  report::BeliefMarkers markers_;
  hal::ros::BeliefPublisher pub_;
};

}  // namespace

struct RosRun::Impl {
  // Also when RosRun's constructor throws: the node it started is stopped and reaped.
  ~Impl() {
    belief.reset();
    link.reset();
    graph.reset();
    if (node > 0) {
      ::kill(node, SIGTERM);
      int status = 0;
      ::waitpid(node, &status, 0);
    }
  }
  pid_t node = -1;
  std::unique_ptr<hal::ros::Graph> graph;
  std::unique_ptr<sim::ros::SimulatorLink> link;
  std::unique_ptr<LiveBelief> belief;
};

RosRun::RosRun(const RosOptions& o) : impl_(std::make_unique<Impl>()) {
  const std::string topics = o.topics.empty() ? default_topics_file() : o.topics;
  const hal::ros::RosTopics names = hal::ros::load_topics(topics);  // before a node is started
  if (!o.external_sim) {
    // Before this process joins ROS (and has its threads): the node is this program.
    const std::string wait = std::to_string(o.wait_ms);
    std::vector<const char*> argv = {"osm",           "sim-node",   "--topics", topics.c_str(),
                                     "--ros-wait-ms", wait.c_str(), nullptr};
    impl_->node = ::fork();
    if (impl_->node == 0) {
      ::execv("/proc/self/exe", const_cast<char* const*>(argv.data()));
      std::perror("osm run: cannot start osm sim-node");
      ::_exit(127);
    }
    if (impl_->node < 0) throw RuntimeError("cannot start osm sim-node (fork)");
  }
  impl_->graph = std::make_unique<hal::ros::Graph>("osm_run", hal::ros::Wait(o.wait_ms));
  impl_->link = std::make_unique<sim::ros::SimulatorLink>(names, hal::ros::Wait(o.wait_ms));
  impl_->belief = std::make_unique<LiveBelief>(names.frame);
}

RosRun::~RosRun() = default;

sim::MakeWorld RosRun::worlds() { return impl_->link->worlds(); }

sim::RunObserver* RosRun::observer() { return impl_->belief.get(); }

int sim_node(std::span<const std::string_view> args) {
  std::string topics = default_topics_file(), free_running;
  int wait_ms = RosOptions{}.wait_ms;
  double seconds = -1;
  std::vector<std::string> remappings;  // ROS's own: FROM:=TO, __name:=NAME
  Args command("sim-node", kUsage);
  CLI::App& app = command.app();
  app.add_option("REMAPPINGS", remappings);
  app.add_option("--free-running", free_running);
  app.add_option("--seconds", seconds)->check(within(0, 1e7));  // 0: the scenario's duration
  app.add_option("--topics", topics);
  app.add_option("--ros-wait-ms", wait_ms)->check(at_least(1));
  if (const std::optional<int> done = command.parse(args)) return *done;
  for (const std::string& r : remappings) {
    if (r.find(":=") == std::string::npos) return command.refuse("unexpected argument '" + r + "'");
  }
  try {
    const hal::ros::RosTopics names = hal::ros::load_topics(topics);
    const hal::ros::Graph graph("osm_sim", hal::ros::Wait(wait_ms), remappings);
    hal::ros::Graph::shut_down_on_signals();  // rosnode kill, SIGINT, SIGTERM: a clean end
    if (!free_running.empty()) {
      const sim::Scenario scenario = sim::load_scenario(free_running);
      sim::ros::run_free(names, scenario, scenario_model(scenario),
                         seconds > 0 ? seconds : scenario.duration_s, hal::ros::Wait(wait_ms),
                         stderr);
      return 0;
    }
    sim::ros::describe(hal::RobotModel::load(model_path()));
    std::fprintf(stderr, "osm sim-node: ready\n");
    sim::ros::serve(names, scenario_model, hal::ros::Wait(wait_ms), stderr);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "osm sim-node: %s\n", e.what());
    return 2;
  }
}

#else

struct RosRun::Impl {};

RosRun::RosRun(const RosOptions&) {
  throw RuntimeError(
      "--hal ros: this osm was built without ROS (meson option ros; "
      "tools/setup.sh installs roscpp)");
}
RosRun::~RosRun() = default;
sim::MakeWorld RosRun::worlds() { return {}; }
sim::RunObserver* RosRun::observer() { return nullptr; }

int sim_node(std::span<const std::string_view> args) {
  if (wants_help(args)) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  std::fputs(
      "osm sim-node: this osm was built without ROS (meson option ros; tools/setup.sh "
      "installs roscpp)\n",
      stderr);
  return 2;
}

#endif

}  // namespace osm::cli
