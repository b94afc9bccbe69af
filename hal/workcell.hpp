// thesis §4.7.1: the fixed surroundings the robot knows without looking — the table and the
// nearby equipment — as boxes in the robot's frame (x forward, z up, the table top at z = 0).
// The location-based collision check (collision_volumes.hpp) tests the arm against them; the
// simulator builds the same boxes into its physics scene, as the URDF serves both for the robot.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace osm::hal {

struct Fixture {
  std::string name;
  Eigen::Vector3d size;  // box edges, m
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// Trisk's workcell: the table in front of it, and an equipment cabinet behind its left shoulder
// (out of the camera's view, within the arm's reach when the shoulder turns back).
inline std::vector<Fixture> trisk_workcell() {
  const auto at = [](double x, double y, double z) {
    return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
  };
  return {
      {"table", {0.7, 1.0, 0.05}, at(0.5, 0.0, -0.025)},
      {"cabinet", {0.2, 0.3, 1.1}, at(-0.2, 0.55, -0.2)},
  };
}

// Whether (x, y) lies over the table's top, at most `margin` beyond its edge: what the camera
// sees beyond it is not on the table (on the floor, or further off).
inline bool over_table(const Eigen::Vector2d& at, double margin = 0.0) {
  for (const Fixture& f : trisk_workcell()) {
    if (f.name != "table") continue;
    const Eigen::Vector2d d = (at - f.pose.translation().head<2>()).cwiseAbs();
    return d.x() <= f.size.x() / 2 + margin && d.y() <= f.size.y() / 2 + margin;
  }
  return false;
}

}  // namespace osm::hal
