// The simulator node — see sim_node.hpp.
#include "sim/ros/sim_node.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "engine/base/input_file.hpp"
#include "hal/link_tree.hpp"
#include "hal/ros/ros_body.hpp"
#include "hal/snapshot_body.hpp"
#include "sim/hardware.hpp"
#include "sim/ros/protocol.hpp"
#include "sim/scenario_world.hpp"

namespace osm::sim::ros {
namespace {

using hal::ros::RosError;

// One run: the scenario's simulated hardware, and what crosses the link each tick.
struct Run {
  Run(const std::string& file, std::uint32_t seed, const ModelOf& model_of)
      : scenario(load_scenario(file)),
        model(model_of(scenario)),
        config(trisk_config(scenario, seed)),
        hardware(model, config),
        links(model, hal::joint_names(model)),
        snapshot(hal::sized_snapshot(model)) {
    place_objects(scenario, seed, hardware.scene());
    observe(hardware, truth);
  }

  const Scenario scenario;
  const hal::RobotModel model;
  const TriskConfig config;
  TriskHardware hardware;
  hal::LinkTree links;
  GroundTruth truth;
  std::size_t said = 0;  // of truth.spoken, sent
  hal::SensorSnapshot snapshot;
  hal::Commands commands;
};

class Node {
 public:
  Node(const hal::ros::RosTopics& topics, const ModelOf& model_of, hal::ros::Wait wait,
       std::FILE* log)
      : topics_(topics),
        model_of_(model_of),
        wait_(wait),
        log_(log),
        control_(topics.world, topics.control) {}

  void answer(const std::string& text) {
    try {
      const Control c = read_control(text);
      switch (c.kind) {
        case Control::Kind::Begin: begin(c); break;
        case Control::Kind::Tick: tick(c); break;
        case Control::Kind::End:
          if (run_) std::fprintf(log_, "osm sim-node: %s ended\n", run_->scenario.name.c_str());
          run_.reset();
          break;
      }
    } catch (const std::exception& e) {
      std::fprintf(log_, "osm sim-node: %s\n", e.what());
      run_.reset();
      try {
        control_.send(error_message(e.what()), wait_);
      } catch (const std::exception& lost) {
        std::fprintf(log_, "osm sim-node: %s\n", lost.what());
      }
    }
    std::fflush(log_);
  }
  std::optional<std::string> receive() { return control_.receive(hal::ros::Wait(500)); }

 private:
  void begin(const Control& c) {
    run_.reset();
    run_ = std::make_unique<Run>(c.file, c.seed, model_of_);
    describe(run_->model);
    if (!end_) {
      end_ = std::make_unique<hal::ros::HardwareEnd>(topics_, hal::joint_names(run_->model),
                                                     hal::ros::joint_limits(run_->model),
                                                     run_->config.tick, hal::ros::Pace::Lockstep);
    }
    end_->restart(run_->hardware.camera().intrinsics());
    std::fprintf(log_, "osm sim-node: %s (seed %u)\n", run_->scenario.name.c_str(), c.seed);
    send_world(0);
  }

  void tick(const Control& c) {
    if (!run_) throw RosError("scenario control: a tick before any run began");
    Run& r = *run_;
    const double now_s = static_cast<double>(c.tick * r.config.tick) / 1e6;
    for (const Fired& f : c.fired) {
      if (f.event >= r.scenario.events.size()) {
        throw RosError("scenario control: no event " + std::to_string(f.event) + " in " +
                       r.scenario.file);
      }
      apply(r.scenario.events[f.event], r.scenario.file, f.heard, r.hardware, now_s);
    }
    r.hardware.sense(c.tick);
    hal::read(r.hardware.devices(), r.snapshot.frame.taken, r.snapshot);
    end_->publish(c.tick, r.snapshot, r.links.pose(r.snapshot), wait_);
    end_->commanded(c.tick, r.commands, wait_);
    hal::send(r.commands, r.hardware.devices());
    r.hardware.step();
    observe(r.hardware, r.truth);
    send_world(c.tick + 1);
  }

  void send_world(Tick tick) {
    control_.send(world_message(tick, run_->truth, run_->said), wait_);
    run_->said = run_->truth.spoken.size();
  }

  const hal::ros::RosTopics& topics_;
  const ModelOf& model_of_;
  hal::ros::Wait wait_;
  std::FILE* log_;
  hal::ros::TextLink control_;
  std::unique_ptr<hal::ros::HardwareEnd> end_;  // made for the first run's robot
  std::unique_ptr<Run> run_;
};

}  // namespace

void describe(const hal::RobotModel& model) {
  hal::ros::Graph::set_param("robot_description",
                             read_input(model.path(), 16u << 20, "the robot model"));
}

void run_free(const hal::ros::RosTopics& topics, const Scenario& scenario,
              const hal::RobotModel& model, double seconds, hal::ros::Wait wait, std::FILE* log) {
  const TriskConfig config = trisk_config(scenario, scenario.seed);
  TriskHardware hardware(model, config);
  place_objects(scenario, scenario.seed, hardware.scene());
  describe(model);
  hal::ros::HardwareEnd end(topics, hal::joint_names(model), hal::ros::joint_limits(model),
                            config.tick, hal::ros::Pace::FreeRunning);
  hal::LinkTree links(model, hal::joint_names(model));
  end.restart(hardware.camera().intrinsics());
  std::fprintf(log, "osm sim-node: %s, free-running for %.1f s (stamps: %s)\n",
               scenario.name.c_str(), seconds,
               end.sim_time() ? "simulated time, on /clock" : "ROS time");
  std::fflush(log);
  hal::SensorSnapshot snapshot = hal::sized_snapshot(model);
  hal::Commands commands;
  GroundTruth truth;
  std::vector<std::string> touched;  // first touches, in order
  std::vector<bool> fired(scenario.events.size(), false);
  const auto period = std::chrono::microseconds(config.tick);
  auto next = std::chrono::steady_clock::now();
  Tick late = 0;
  const auto ticks = static_cast<Tick>(seconds * 1e6 / static_cast<double>(config.tick));
  Tick t = 0;
  for (; t < ticks && hal::ros::Graph::running(); ++t) {
    const double now_s = static_cast<double>(t * config.tick) / 1e6;
    for (std::size_t i = 0; i < scenario.events.size(); ++i) {
      const Event& e = scenario.events[i];
      if (fired[i] || e.when.kind != Trigger::Kind::At || now_s < e.when.at_s ||
          e.kind == Event::Kind::SayAudio) {
        continue;  // (a recording needs the runner's recognizer: not free-running)
      }
      fired[i] = true;
      apply(e, scenario.file, "", hardware, now_s);
    }
    hardware.sense(t);
    hal::read(hardware.devices(), snapshot.frame.taken, snapshot);
    end.publish(t, snapshot, links.pose(snapshot), wait);
    end.latest(commands);
    hal::send(commands, hardware.devices());
    hardware.step();
    observe(hardware, truth);
    for (const std::string& id : truth.hand_contacts) {
      if (std::find(touched.begin(), touched.end(), id) == touched.end()) touched.push_back(id);
    }
    for (const std::string& text : commands.said) {
      std::fprintf(log, "osm sim-node: %.2f s: the robot says \"%s\"\n", now_s, text.c_str());
      std::fflush(log);
    }
    // A tick that ran late is not made up for by a burst of ticks (the robot would move faster
    // than its controller could see): the simulated time falls behind the wall clock instead.
    const auto now = std::chrono::steady_clock::now();
    next += period;
    if (now > next) {
      ++late;
      next = now;
    }
    std::this_thread::sleep_until(next);
  }
  std::string list;
  for (const std::string& id : touched) list += (list.empty() ? "" : ", ") + id;
  if (t < ticks) {
    std::fprintf(log, "osm sim-node: shut down at %.2f s of %.1f\n",
                 static_cast<double>(t * config.tick) / 1e6, seconds);
  }
  std::fprintf(log, "osm sim-node: %lld of %lld ticks late\n", static_cast<long long>(late),
               static_cast<long long>(t));
  std::fprintf(log, "osm sim-node: the hand touched [%s]\n", list.c_str());
}

void serve(const hal::ros::RosTopics& topics, const ModelOf& model_of, hal::ros::Wait wait,
           std::FILE* log) {
  Node node(topics, model_of, wait, log);
  while (hal::ros::Graph::running()) {
    if (const std::optional<std::string> text = node.receive()) node.answer(*text);
  }
}

}  // namespace osm::sim::ros
