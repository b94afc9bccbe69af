// The scenario harness's messages between the runner (remote_world.hpp) and the
// simulator node (sim_node.hpp), as text on two std_msgs/String topics (scenario.control and
// scenario.world in hal/ros/topics.yaml). Only the harness reads them — the robot's readings
// and commands go over the HAL's own topics (hal/ros/bridge.hpp).
//
//   control (runner → node): "begin SEED FILE" | "tick T" + a line "event I" or "hear I WORDS"
//                            per event fired before tick T | "end"
//   world (node → runner):   "world T" + "physics HASH", "tool X Y Z", "object X Y Z YAW
//                            BOTTOM ID",
//                            "contact ID", "said TEXT" (new since the last) lines | "error WHAT"
// Numbers are written with 17 digits, so the ground truth arrives to the last bit.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "engine/base/time.hpp"
#include "sim/scenario_world.hpp"

namespace osm::sim::ros {

struct Fired {
  std::size_t event = 0;
  std::string heard;  // a say_audio event's words
};

struct Control {
  enum class Kind { Begin, Tick, End } kind = Kind::End;
  std::uint32_t seed = 0;
  std::string file;  // Begin: the scenario, as a path the node can open
  Tick tick = 0;
  std::vector<Fired> fired;  // Tick
};

std::string begin_message(const std::string& file, std::uint32_t seed);
std::string tick_message(Tick tick, const std::vector<Fired>& fired);
std::string end_message();
// hal::ros::RosError if it is none of them.
Control read_control(const std::string& text);

// The ground truth after tick - 1 (before tick `tick`), with what was said since `said_before`.
std::string world_message(Tick tick, const GroundTruth& truth, std::size_t said_before);
std::string error_message(const std::string& what);
// Into `truth` (said lines appended); hal::ros::RosError for an error message, or another tick.
void read_world(const std::string& text, Tick tick, GroundTruth& truth);

}  // namespace osm::sim::ros
