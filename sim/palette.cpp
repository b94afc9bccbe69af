// The simulated camera's palette — see palette.hpp.
#include "sim/palette.hpp"

#include <algorithm>
#include <map>

namespace osm::sim {

const std::vector<std::string>& pixel_labels() {
  static const std::vector<std::string> names = {"none",  "floor",  "table",  "robot", "red",
                                                 "green", "blue",   "yellow", "white", "black",
                                                 "gray",  "orange", "purple", "brown"};
  return names;
}

std::uint8_t pixel_label(const std::string& name) {
  const auto& names = pixel_labels();
  return static_cast<std::uint8_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

Eigen::Vector3d color_rgb(const std::string& name) {
  static const std::map<std::string, Eigen::Vector3d> colors = {
      {"red", {200, 30, 30}},     {"green", {40, 160, 50}},   {"blue", {35, 60, 190}},
      {"yellow", {220, 200, 40}}, {"white", {235, 235, 235}}, {"black", {25, 25, 25}},
      {"gray", {128, 128, 128}},  {"orange", {230, 120, 30}}, {"purple", {120, 50, 150}},
      {"brown", {110, 70, 40}},
  };
  auto it = colors.find(name);
  return it == colors.end() ? Eigen::Vector3d(128, 128, 128) : it->second;
}

}  // namespace osm::sim
