// thesis §4.4.2 — the hand's host process; see hand.hpp.
#include "hal/hand.hpp"

#include <algorithm>
#include <cmath>

namespace osm::hal {

Hand::Hand(JointDevice& joints, TouchDevice& touch, HandConfig config)
    : joints_(joints),
      touch_(touch),
      config_(config),
      reading_(joints.size(), config.reading_timeout_ticks) {
  effort_.fill(config_.free_effort);
}

void Hand::sense() {
  if (reading_.read(joints_, q_, qd_, tau_) && state_.running()) {
    state_.status = CommandStatus::Failed;
    state_.reason = "no reading from a finger";
  }
  if (!holding_ && reading_.complete()) {
    if (mode_ == Mode::Hold) target_ = q_;  // the first full reading: hold there
    holding_ = true;
  }
  for (int i = 0; i < 3; ++i) tips_[static_cast<std::size_t>(i)] = touch_.fingertip(i);
}

const CommandState& Hand::start(Mode m) {
  if (state_.running()) state_.status = CommandStatus::Failed, state_.reason = "superseded";
  mode_ = m;
  clamped_ = false;
  ticks_ = 0;
  settled_ = 0;
  state_ = {state_.id + 1, CommandStatus::Running, {}};
  return state_;
}

const CommandState& Hand::open() { return open_to(config_.open_angle); }

const CommandState& Hand::open_to(double angle) {
  for (int i = 0; i < 3; ++i) {
    target_[static_cast<std::size_t>(i)] =
        std::clamp(angle, config_.open_angle, config_.closed_angle);
    effort_[static_cast<std::size_t>(i)] = config_.free_effort;
  }
  return start(Mode::Open);
}

const CommandState& Hand::close(double grip_force) {
  grip_ = grip_force;
  for (int i = 0; i < 3; ++i) {
    target_[static_cast<std::size_t>(i)] = config_.closed_angle;
    // Finger 3 opposes both others: it pushes with their sum.
    effort_[static_cast<std::size_t>(i)] = (i == 2 ? 2 : 1) * grip_ * config_.lever;
  }
  return start(Mode::Grip);
}

const CommandState& Hand::spread_for_grasp() {
  target_[3] = 0.0;
  effort_[3] = 2.0;
  return start(Mode::Spread);
}

const CommandState& Hand::point() { return point(config_.point_angle); }

const CommandState& Hand::point(double angle) {
  target_ = {config_.closed_angle, config_.closed_angle,
             std::clamp(angle, config_.open_angle, config_.closed_angle), 0.0};
  effort_ = {config_.free_effort, config_.free_effort, config_.free_effort, 2.0};
  return start(Mode::Point);
}

void Hand::actuate() {
  if (!holding_) return;  // nothing read yet, so nothing to command
  ++ticks_;
  switch (mode_) {
    case Mode::Open:
    case Mode::Spread:
    case Mode::Point: {
      const std::size_t first = mode_ == Mode::Spread ? 3 : 0, last = mode_ == Mode::Open ? 3 : 4;
      bool arrived = true;
      for (std::size_t i = first; i < last; ++i) arrived &= std::abs(q_[i] - target_[i]) < 0.03;
      if (state_.running() && arrived) state_.status = CommandStatus::Succeeded;
      if (state_.running() && ticks_ > config_.timeout_ticks) {
        state_.status = CommandStatus::Failed;
        state_.reason = "the fingers did not get there";
      }
      break;
    }
    case Mode::Grip: {
      if (clamped_) break;
      bool all_touch = true, all_reached = true;
      for (std::size_t i = 0; i < 3; ++i) {
        const FingertipReading& t = tips_[i];
        const double want = (i == 2 ? 2 : 1) * grip_;
        const double felt = t.contact ? t.force.norm() : 0.0;
        if (felt < config_.contact_force) {
          all_touch = false;
          continue;
        }
        // The error is bounded by what the finger should feel, so a spike in the reading (a
        // sensor fault) cannot throw the effort away in one tick.
        const double error = std::clamp(want - felt, -want, want);
        effort_[i] = std::clamp(effort_[i] + config_.gain * error, 0.01, 5.0);
        all_reached &= felt >= (1 - config_.settle_share) * want;
      }
      settled_ = all_touch && all_reached ? settled_ + 1 : 0;
      if (state_.running() && ticks_ > config_.timeout_ticks) {
        state_.status = CommandStatus::Failed;
        state_.reason = all_touch ? "the grip force did not settle" : "closed on nothing";
      }
      // A grip whose forces have built up (or that touches and will not) is done and clamped:
      // the fingers hold still where they are, as a non-backdrivable hand's do, bearing up to
      // `clamp_effort` times the effort that made the grip before they give. A grip left on
      // force control has no position of its own: whatever way the object is pushed, the fingers
      // follow it with the same forces, and it walks out of the hand as the arm moves.
      if (settled_ >= config_.settle_ticks || (all_touch && ticks_ > config_.timeout_ticks)) {
        if (state_.running() && settled_ >= config_.settle_ticks) {
          state_.status = CommandStatus::Succeeded;
        }
        clamped_ = true;
        for (std::size_t i = 0; i < 3; ++i) {
          target_[i] = q_[i];
          effort_[i] *= config_.clamp_effort;
        }
      }
      break;
    }
    case Mode::Hold: break;
  }
  joints_.command(target_, effort_);
}

}  // namespace osm::hal
