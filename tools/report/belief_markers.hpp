// The belief context's object schemas (thesis §3) as ROS markers (hal/ros/schema_marker.hpp) —
// for a run's bag (bag.hpp) and for rviz live (`osm run --hal ros`): each object schema with a
// location, of its seen size and turn, in its colour category's colour (the mean of the
// category's training examples), labelled with its categories. Due at 10 Hz and whenever a
// schema is made, merged or deleted. Built with the ROS option only.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/trace/events.hpp"
#include "hal/ros/schema_marker.hpp"

namespace osm::report {

class BeliefMarkers {
 public:
  // `colors`: the colour categories' training file.
  explicit BeliefMarkers(const std::string& colors);
  // Every event of the run: a schema made, merged or deleted makes the markers due.
  void noticed(const Traced& event);
  // Whether the markers are due at `now` (then they are taken as sent).
  bool due(Tick now);
  std::vector<hal::ros::SchemaMarker> of(const Engine& engine) const;

 private:
  std::map<std::string, std::array<float, 3>, std::less<>> colors_;  // category → RGB 0…1
  bool changed_ = true;
};

}  // namespace osm::report
