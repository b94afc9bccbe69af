// thesis §4.4.1 — the arm's host process; see arm.hpp.
#include "hal/arm.hpp"

#include <algorithm>
#include <cmath>

namespace osm::hal {

Pose from_above(const Eigen::Vector3d& at) { return from_above(at, std::atan2(at.y(), at.x())); }

Pose from_above(const Eigen::Vector3d& at, double yaw) {
  Pose p = Pose::Identity();
  const Eigen::Vector3d out(std::cos(yaw), std::sin(yaw), 0);
  p.linear().col(0) = out;
  p.linear().col(2) = -Eigen::Vector3d::UnitZ();
  p.linear().col(1) = p.linear().col(2).cross(out);
  p.translation() = at;
  return p;
}

Arm::Arm(JointDevice& joints, Chain chain, ArmConfig config)
    : joints_(joints),
      chain_(std::move(chain)),
      config_(config),
      reading_(chain_.dof(), config.reading_timeout_ticks) {
  const std::size_t n = chain_.dof();
  q_.assign(n, 0);
  qd_.assign(n, 0);
  tau_.assign(n, 0);
  for (const ChainJoint& j : chain_.joints()) {
    if (!j.movable) continue;
    effort_.push_back(j.max_effort);
    continuous_.push_back(j.continuous);
    names_.push_back(j.name);
  }
  target_ = q_;
  accel_.assign(n, 0);
}

void Arm::sense() {
  const std::optional<std::size_t> lost = reading_.read(joints_, q_, qd_, tau_);
  if (lost && state_.running()) stop("no reading from joint " + names_[*lost]);
  if (!holding_ && reading_.complete()) {
    target_ = q_;  // the first full reading: hold there
    holding_ = true;
  }
}

ChainVector Arm::torque_residuals() const {
  ChainVector r = chain_.joint_torques(q_, accel_);
  for (Eigen::Index i = 0; i < r.size(); ++i) r[i] = tau_[static_cast<std::size_t>(i)] - r[i];
  return r;
}

const CommandState& Arm::move_to(const Pose& target, SimTime duration) {
  IkResult ik = chain_.inverse(target, q_);
  if (!ik.converged) {
    stop("out of reach");
    state_ = {
        state_.id + 1, CommandStatus::Failed,
        "out of reach (" + std::to_string(ik.position_error * 1000).substr(0, 5) + " mm short)"};
    return state_;
  }
  return move_joints(std::move(ik.q), duration);
}

const CommandState& Arm::move_joints(std::vector<double> target, SimTime duration) {
  target = chain_.clamp(target);
  // Continuous joints go the short way round from where the trajectory starts (the last
  // target: a measured angle is wrapped to ±π, and one a hair past π would send the wrist the
  // long way round, turning whatever the hand holds).
  std::size_t i = 0;
  for (const ChainJoint& j : chain_.joints()) {
    if (!j.movable) continue;
    if (j.continuous) target[i] = target_[i] + std::remainder(target[i] - target_[i], 2 * M_PI);
    ++i;
  }
  if (state_.running()) state_.status = CommandStatus::Failed, state_.reason = "superseded";
  from_ = target_;
  to_ = std::move(target);
  step_ = 0;
  // A cosine profile peaks at π/2 · Δq / T: stretch T so that no joint passes 90 % of its
  // velocity limit (a motor at its limit lags its trajectory, which reads as a collision).
  double period = static_cast<double>(duration) / 1e6;
  std::size_t k = 0;
  for (const ChainJoint& j : chain_.joints()) {
    if (!j.movable) continue;
    if (j.max_velocity > 0) {
      period = std::max(period, M_PI / 2 * std::abs(to_[k] - from_[k]) / (0.9 * j.max_velocity));
    }
    ++k;
  }
  steps_ = std::max<long>(1, std::lround(period * 1e6 / static_cast<double>(config_.tick)));
  overtime_ = 0;
  state_ = {state_.id + 1, CommandStatus::Running, {}};
  return state_;
}

void Arm::stop(const std::string& reason) {
  if (state_.running()) {
    state_.status = CommandStatus::Failed;
    state_.reason = reason;
  }
  target_ = q_;
  from_.clear();
  std::fill(accel_.begin(), accel_.end(), 0.0);
}

void Arm::actuate() {
  if (!holding_) return;  // nothing read yet, so nothing to command
  if (state_.running() && !from_.empty()) {
    if (step_ < steps_) {
      ++step_;
      const double phase = M_PI * static_cast<double>(step_) / steps_;
      const double s = 0.5 - 0.5 * std::cos(phase);
      const double period = static_cast<double>(steps_ * config_.tick) / 1e6;
      const double sdd = 0.5 * (M_PI / period) * (M_PI / period) * std::cos(phase);
      for (std::size_t i = 0; i < target_.size(); ++i) {
        target_[i] = from_[i] + s * (to_[i] - from_[i]);
        accel_[i] = sdd * (to_[i] - from_[i]);
      }
    } else {
      std::fill(accel_.begin(), accel_.end(), 0.0);
      double worst = 0;  // (a continuous joint's error the short way round)
      for (std::size_t i = 0; i < q_.size(); ++i) {
        const double e = q_[i] - to_[i];
        worst = std::max(worst, std::abs(continuous_[i] ? std::remainder(e, 2 * M_PI) : e));
      }
      if (worst < config_.arrival_tolerance) {
        state_.status = CommandStatus::Succeeded;
      } else if (++overtime_ * config_.tick > config_.settle_time) {
        state_.status = CommandStatus::Failed;
        state_.reason = "did not arrive: blocked";
      }
    }
  }
  joints_.command(target_, effort_);
  const bool moving = state_.running() && !from_.empty() && step_ < steps_;
  joints_.heading(moving ? std::span<const double>(to_) : std::span<const double>(),
                  moving ? (steps_ - step_) * config_.tick : 0);
}

}  // namespace osm::hal
