// The faults a scenario can inject into the simulated robot's devices, each for a
// while (sim seconds): the camera gives no frames, or very noisy ones; the fingertips report
// force spikes; one joint reads NaN, or stays frozen at what it read when the fault began.
#pragma once
#include <string>

namespace osm::sim {

enum class FaultKind { CameraDropout, NoiseBurst, ForceSpikes, JointNaN, JointFrozen };

struct Fault {
  FaultKind kind = FaultKind::CameraDropout;
  double from_s = 0, until_s = 0;
  std::string joint;  // JointNaN, JointFrozen: the URDF joint's name

  bool active(double t) const { return t >= from_s && t < until_s; }
};

}  // namespace osm::sim
