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

}  // namespace osm::hal
