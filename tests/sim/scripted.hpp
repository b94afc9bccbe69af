// A scripted controller for the body tests (tests only, until behaviors exist): it drives the
// scene's joints directly through IK and smooth joint-space moves, the way the HAL's host
// process will.
#pragma once
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "hal/arm.hpp"
#include "hal/kinematics.hpp"
#include "sim/scene.hpp"

namespace osm::test {

inline const std::string& model_path() {
  static const std::string path = std::string(OSM_SOURCE_DIR) + "/sim/models/trisk.urdf";
  return path;
}

struct Scripted {
  hal::RobotModel model = hal::RobotModel::load(model_path());
  hal::Chain arm = model.chain("torso", "tool");
  sim::Scene scene;
  std::vector<std::string> joints = arm.movable_names();

  explicit Scripted(sim::SceneConfig config = {}) : scene(model, config) {}

  std::vector<double> q() const {
    std::vector<double> out;
    for (const std::string& j : joints) out.push_back(scene.angle(j));
    return out;
  }

  void run(double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / scene.config().step_s));
    for (int i = 0; i < steps; ++i) scene.step();
  }

  // Tool pointing down at (x, y, z), tool x away from the robot.
  static hal::Pose down_at(double x, double y, double z) { return hal::from_above({x, y, z}); }

  // The IK solution for `target` nearest the current joints (continuous joints the short way).
  std::optional<std::vector<double>> solve(const hal::Pose& target) const {
    const std::vector<double> from = q();
    hal::IkResult ik = arm.inverse(target, from);
    if (!ik.converged) return std::nullopt;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (arm.joints()[j].continuous)
        ik.q[j] = from[j] + std::remainder(ik.q[j] - from[j], 2 * M_PI);
    }
    return ik.q;
  }

  // One step of a smooth (cosine) joint-space move from `from` to `to`, at fraction i / n.
  void move_step(const std::vector<double>& from, const std::vector<double>& to, int i, int n) {
    const double s = 0.5 - 0.5 * std::cos(M_PI * i / n);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      scene.actuator(joints[j]).target = from[j] + s * (to[j] - from[j]);
    }
    scene.step();
  }

  // A smooth move to `target` over `seconds`, then `settle` seconds.
  bool move_to(const hal::Pose& target, double seconds, double settle = 0.3) {
    const std::vector<double> from = q();
    const auto to = solve(target);
    if (!to) return false;
    const int steps = static_cast<int>(std::lround(seconds / scene.config().step_s));
    for (int i = 1; i <= steps; ++i) move_step(from, *to, i, steps);
    run(settle);
    return true;
  }

  void open_hand(double angle = -0.3) {
    for (const char* f : {"finger_1", "finger_2", "finger_3"}) {
      sim::Actuator& a = scene.actuator(f);
      a.target = angle;
      a.max_effort = 2.0;
      a.max_velocity = 1.5;
    }
  }

  // Close the fingers until each of fingers 1 and 2 pushes with `torque` N·m and finger 3,
  // which opposes both, with twice that.
  void close_hand(double torque) {
    for (const char* f : {"finger_1", "finger_2", "finger_3"}) {
      sim::Actuator& a = scene.actuator(f);
      a.target = 1.6;
      a.max_effort = std::string(f) == "finger_3" ? 2 * torque : torque;
      a.max_velocity = 0.4;
    }
  }
};

}  // namespace osm::test
