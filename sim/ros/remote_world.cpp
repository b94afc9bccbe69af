// A scenario's world in the simulator node — see remote_world.hpp.
#include "sim/ros/remote_world.hpp"

#include <cstdio>
#include <filesystem>

namespace osm::sim::ros {

using hal::ros::RosError;

SimulatorLink::SimulatorLink(hal::ros::RosTopics topics, hal::ros::Wait wait)
    : topics_(std::move(topics)), wait_(wait), control_(topics_.control, topics_.world) {}

MakeWorld SimulatorLink::worlds() {
  return [this](const Scenario& scenario, const hal::RobotModel& model, std::uint32_t seed) {
    return std::make_unique<RemoteWorld>(*this, scenario, model, seed);
  };
}

hal::ros::RobotEnd& SimulatorLink::end(const hal::RobotModel& model, SimTime tick) {
  const hal::JointNames names = hal::joint_names(model);
  std::vector<std::string> all = names.arm;
  all.insert(all.end(), names.hand.begin(), names.hand.end());
  all.insert(all.end(), names.neck.begin(), names.neck.end());
  if (!end_) {
    end_ = std::make_unique<hal::ros::RobotEnd>(topics_, names, tick);
    joints_ = all;
  } else if (all != joints_) {
    throw RosError(
        "the runs of a scenario chain over ROS need one robot; this one's joints differ");
  }
  end_->restart();
  return *end_;
}

RemoteWorld::RemoteWorld(SimulatorLink& link, const Scenario& scenario,
                         const hal::RobotModel& model, std::uint32_t seed)
    : link_(link) {
  const SimTime tick = trisk_config(scenario, seed).tick;
  hal::ros::RobotEnd& end = link.end(model, tick);
  link.control_.send(begin_message(std::filesystem::absolute(scenario.file).string(), seed),
                     link.wait_);
  receive_world(0);
  body_ = std::make_unique<hal::ros::RosBody>(model, end, end.camera(link.wait_),
                                              hal::ros::Pace::Lockstep, tick, link.wait_);
}

RemoteWorld::~RemoteWorld() {
  try {
    link_.control_.send(end_message(), link_.wait_);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "osm: the simulator node did not hear the run end: %s\n", e.what());
  }
}

void RemoteWorld::fire(std::size_t index, const std::string& heard, double /*now_s*/) {
  fired_.push_back({index, heard});  // the node has the same clock
}

void RemoteWorld::sense(Tick now) {
  link_.control_.send(tick_message(now, fired_), link_.wait_);
  fired_.clear();
  body_->sense(now);
}

void RemoteWorld::actuate(Tick now) {
  body_->actuate(now);
  receive_world(now + 1);
}

void RemoteWorld::receive_world(Tick tick) {
  const std::optional<std::string> text = link_.control_.receive(link_.wait_);
  if (!text) {
    throw RosError("the simulator node sent no world for tick " + std::to_string(tick) +
                   " within " + std::to_string(link_.wait_.count()) +
                   " ms (is osm sim-node running, on the same master?)");
  }
  read_world(*text, tick, truth_);
}

}  // namespace osm::sim::ros
