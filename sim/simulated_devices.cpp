// The simulated HAL devices — see devices.hpp.
#include "sim/simulated_devices.hpp"

#include <cmath>
#include <limits>

namespace osm::sim {

void SimJoints::read(std::span<double> q, std::span<double> qd, std::span<double> tau) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    switch (reading_[i]) {
      case Reading::Good:
        q[i] = scene_.angle(names_[i]);
        qd[i] = scene_.rate(names_[i]);
        tau[i] = scene_.torque(names_[i]);
        break;
      case Reading::NaN: q[i] = qd[i] = tau[i] = std::numeric_limits<double>::quiet_NaN(); break;
      case Reading::Frozen: q[i] = frozen_[i][0], qd[i] = frozen_[i][1], tau[i] = frozen_[i][2];
    }
  }
}

void SimJoints::set_reading(std::size_t i, Reading r) {
  if (r == reading_[i]) return;
  if (r == Reading::Frozen) {
    frozen_[i] = {scene_.angle(names_[i]), scene_.rate(names_[i]), scene_.torque(names_[i])};
  }
  reading_[i] = r;
}

void SimJoints::command(std::span<const double> target, std::span<const double> max_effort) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    Actuator& a = scene_.actuator(names_[i]);
    a.target = target[i];
    a.max_effort = max_effort[i];
  }
}

void SimTouch::reset() {
  touching_.fill(0);
  samples_ = 0;
}

void SimTouch::sample() {
  ++samples_;
  const double a = 1.0 - std::exp(-scene_.config().step_s / filter_s_);
  for (std::size_t i = 0; i < 3; ++i) {
    const FingerContact& c = scene_.finger_contact(static_cast<int>(i));
    force_[i] += a * ((c.touching ? c.force : Eigen::Vector3d::Zero()) - force_[i]);
    const bool anew = !touched_last_step_[i];
    touched_last_step_[i] = c.touching;
    if (!c.touching) continue;
    ++touching_[i];
    point_[i] = anew ? c.point : Eigen::Vector3d(point_[i] + a * (c.point - point_[i]));
  }
}

void SimTouch::spikes(bool on) {
  for (Eigen::Vector3d& s : spike_) {
    s.setZero();
    if (!on || std::uniform_int_distribution<int>(0, 3)(rng_) != 0) continue;
    std::normal_distribution<double> axis;
    Eigen::Vector3d d(axis(rng_), axis(rng_), axis(rng_));
    s = d.normalized() * std::uniform_real_distribution<double>(5.0, 30.0)(rng_);
  }
}

hal::FingertipReading SimTouch::fingertip(int finger) const {
  const std::size_t i = static_cast<std::size_t>(finger);
  const bool contact = samples_ > 0 && 2 * touching_[i] >= samples_;
  const Eigen::Vector3d force = contact ? force_[i] : Eigen::Vector3d::Zero();
  if (!spike_[i].isZero()) return {true, point_[i], force + spike_[i]};
  return {contact, point_[i], force};
}

const hal::Frame* SimCamera::frame(Tick after) const {
  return latest_ && latest_->taken > after ? &*latest_ : nullptr;
}

void SimCamera::capture(const Scene& scene, Tick now, double noise_scale) {
  if (now % period_ != 0) return;
  latest_ = renderer_.render(scene, scene.link_pose("camera"), now, rng_, noise_scale);
}

std::vector<std::string> SimSpeech::heard() {
  std::vector<std::string> out(pending_.begin(), pending_.end());
  pending_.clear();
  return out;
}

}  // namespace osm::sim
