// Thesis §4.4 (the host processes over the hardware modules): a joint device's reading
// checked before the host processes use it. A value that is not a number — a dropped encoder
// packet, a driver fault — keeps that joint's last good reading, so nothing downstream (the
// kinematics, the trajectory, the body schemas) ever sees a NaN; a joint that has read nothing
// good for `timeout_ticks` is reported, so the command in progress fails with a reason instead
// of steering on stale data. Until every joint has read a number once, there is no position to
// hold, and the host processes command nothing.
#pragma once
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "hal/device_interfaces.hpp"

namespace osm::hal {

class JointReading {
 public:
  JointReading(std::size_t joints, int timeout_ticks)
      : q_(joints),
        qd_(joints),
        tau_(joints),
        bad_(joints, 0),
        seen_(joints, false),
        timeout_(timeout_ticks) {}

  // Reads `device` into q, qd and tau, joint by joint keeping the last good values where the
  // reading is not finite. Returns a joint that has been bad for `timeout_ticks` or more.
  std::optional<std::size_t> read(const JointDevice& device, std::span<double> q,
                                  std::span<double> qd, std::span<double> tau) {
    device.read(q_, qd_, tau_);
    std::optional<std::size_t> lost;
    for (std::size_t i = 0; i < q_.size(); ++i) {
      if (std::isfinite(q_[i]) && std::isfinite(qd_[i]) && std::isfinite(tau_[i])) {
        q[i] = q_[i], qd[i] = qd_[i], tau[i] = tau_[i];
        bad_[i] = 0;
        seen_[i] = true;
      } else if (++bad_[i] >= timeout_ && !lost) {
        lost = i;
      }
    }
    return lost;
  }
  // Whether every joint has read a number at least once (before that there is nothing to hold).
  bool complete() const {
    for (bool s : seen_)
      if (!s) return false;
    return true;
  }
  // Whether every joint's latest reading was good.
  bool all_good() const {
    for (int b : bad_)
      if (b > 0) return false;
    return true;
  }

 private:
  std::vector<double> q_, qd_, tau_;  // the device's raw reading
  std::vector<int> bad_;              // consecutive bad readings per joint
  std::vector<bool> seen_;            // whether it ever read a number
  int timeout_;
};

}  // namespace osm::hal
