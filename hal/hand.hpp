// thesis §4.4.2: the hand's host process — open the fingers, close them until the fingertips
// feel the object and then hold a commanded grip force (an integral loop on each finger's effort
// cap, driven by the fingertip force reading, its error per tick bounded by the force wanted so
// that a spike in the reading cannot throw the grip away) until every finger feels it, and then
// clamp (the fingers held still where they are, as a non-backdrivable hand's are); set the spread
// for a grasp (fingers 1 and 2 opposing finger 3), and point: fingers 1 and 2 curled in, finger 3
// bent until its tip lies on the approach axis, so that one fingertip, well below the rest of the
// hand, touches what the hand comes down on (a token among others 2 cm away), or finger 3 at
// another angle (held straight, it pushes). Joint order on the device: finger 1, finger 2, finger
// 3, spread. A finger joint reading NaN keeps its last good value (joint_reading.hpp).
#pragma once
#include <array>
#include <span>

#include "hal/command.hpp"
#include "hal/device_interfaces.hpp"
#include "hal/joint_reading.hpp"

namespace osm::hal {

struct HandConfig {
  double open_angle = -0.3;        // rad
  double closed_angle = 1.6;       // as far as a finger goes
  double point_angle = 0.524;      // finger 3 pointing: its tip on the approach axis (asin(3.5/7))
  double free_effort = 0.5;        // N·m while moving freely
  double contact_force = 0.3;      // N: a fingertip reading above this is contact
  double lever = 0.05;             // m: hinge to contact, for the first effort guess
  double gain = 0.005;             // N·m per N per tick: the grip loop
  double settle_share = 0.05;      // a grip whose fingers all feel at least the force less this
  int settle_ticks = 3;            // share this long has settled: done, and clamped
  double clamp_effort = 2.0;       // a clamped grip's fingers bear this times its effort
  int timeout_ticks = 500;         // a close that finds nothing fails
  int reading_timeout_ticks = 10;  // a finger reading NaN this long fails the command
};

class Hand {
 public:
  Hand(JointDevice& joints, TouchDevice& touch, HandConfig config = {});
  void sense();
  void actuate();

  const CommandState& open();
  // The fingers opened to `angle` only (between the open and the closed angle): just wide enough
  // for an object among others.
  const CommandState& open_to(double angle);
  const CommandState& close(double grip_force);  // N per fingertip
  const CommandState& spread_for_grasp();
  const CommandState& point();
  // Fingers 1 and 2 curled in, finger 3 at `angle` (point() bends it to `point_angle`; 0 holds it
  // straight, beside the approach axis: a paddle to push with).
  const CommandState& point(double angle);
  const CommandState& command() const { return state_; }
  const HandConfig& config() const { return config_; }

  double finger(int i) const { return q_[static_cast<std::size_t>(i)]; }
  // The three fingers and the spread, as read this tick.
  const std::array<double, 4>& positions() const { return q_; }
  const std::array<double, 4>& velocities() const { return qd_; }
  const std::array<double, 4>& torques() const { return tau_; }
  double spread_angle() const { return q_[3]; }
  const FingertipReading& fingertip(int i) const { return tips_[static_cast<std::size_t>(i)]; }
  bool gripping() const { return mode_ == Mode::Grip; }
  // What the last actuate() sent the joints (none before the first full reading: empty).
  std::span<const double> targets() const {
    return holding_ ? std::span<const double>(target_) : std::span<const double>();
  }
  std::span<const double> efforts() const {
    return holding_ ? std::span<const double>(effort_) : std::span<const double>();
  }

 private:
  enum class Mode { Hold, Open, Grip, Spread, Point };
  const CommandState& start(Mode m);

  JointDevice& joints_;
  TouchDevice& touch_;
  HandConfig config_;
  std::array<double, 4> q_{}, qd_{}, tau_{};
  std::array<double, 4> target_{}, effort_{};
  std::array<FingertipReading, 3> tips_{};
  JointReading reading_;
  bool holding_ = false;  // commanding, from the first full reading on
  bool clamped_ = false;  // a grip's fingers held where it settled
  Mode mode_ = Mode::Hold;
  double grip_ = 0;
  int ticks_ = 0, settled_ = 0;
  CommandState state_;
};

}  // namespace osm::hal
