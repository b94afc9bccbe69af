// The simulator's implementations of the HAL devices (hal/device_interfaces.hpp), over the ODE scene.
#pragma once
#include <array>
#include <deque>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "hal/device_interfaces.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace osm::sim {

// A group of the scene's hinges, by URDF joint name.
// A fault (sim/fault.hpp) makes one of them read NaN, or the values it had when the fault began.
class SimJoints : public hal::JointDevice {
 public:
  enum class Reading { Good, NaN, Frozen };
  SimJoints(Scene& scene, std::vector<std::string> names)
      : scene_(scene),
        names_(std::move(names)),
        reading_(names_.size(), Reading::Good),
        frozen_(names_.size()) {}
  std::size_t size() const override { return names_.size(); }
  void read(std::span<double> q, std::span<double> qd, std::span<double> tau) const override;
  void command(std::span<const double> target, std::span<const double> max_effort) override;
  const std::vector<std::string>& names() const { return names_; }
  // What joint `i` reports from now on; becoming Frozen keeps its present reading.
  void set_reading(std::size_t i, Reading r);

 private:
  Scene& scene_;
  std::vector<std::string> names_;
  std::vector<Reading> reading_;
  std::vector<std::array<double, 3>> frozen_;  // q, qd, tau
};

// Fingertip contact from the scene's contact feedback, in the robot's frame (the torso's frame
// is the world's). Like a six-axis force-torque sensor it low-pass filters its signal: the force
// and contact point are first-order filtered over the physics steps (time constant
// `filter_s`), which also removes the contact solver's step-to-step jitter — a contact point from
// where the finger touches: a new touch (after a step without one) starts the filter anew there,
// not from where the last touch was; the contact flag is whether the finger touched in at least
// half the steps of the last tick.
// During a force-spike fault each fingertip, each tick, reads a spike of 5–30 N in a random
// direction with probability 1/4 (seeded).
class SimTouch : public hal::TouchDevice {
 public:
  SimTouch(const Scene& scene, std::uint64_t seed, double filter_s = 0.1)
      : scene_(scene), filter_s_(filter_s), rng_(seed) {
    force_.fill(Eigen::Vector3d::Zero());  // Eigen leaves fixed-size vectors uninitialised
    point_.fill(Eigen::Vector3d::Zero());
    spike_.fill(Eigen::Vector3d::Zero());
  }
  hal::FingertipReading fingertip(int finger) const override;
  void reset();   // at the start of a tick
  void sample();  // after each physics step
  void spikes(bool on);  // before the tick's reading: draws this tick's spikes, or none

 private:
  const Scene& scene_;
  double filter_s_;
  std::mt19937_64 rng_;
  std::array<Eigen::Vector3d, 3> force_{}, point_{}, spike_{};
  std::array<int, 3> touching_{};
  std::array<bool, 3> touched_last_step_{};
  int samples_ = 0;
};

// Frames rendered from the camera link's pose at the camera's rate (sim/renderer.hpp).
class SimCamera : public hal::CameraDevice {
 public:
  SimCamera(RenderConfig config, int period_ticks, std::uint64_t seed)
      : renderer_(config), period_(period_ticks), rng_(seed) {}
  hal::Intrinsics intrinsics() const override { return renderer_.intrinsics(); }
  const hal::Frame* frame(Tick after) const override;
  // Renders a frame if one is due at `now`; `noise_scale` > 1 during a noise burst.
  void capture(const Scene& scene, Tick now, double noise_scale);
  const Renderer& renderer() const { return renderer_; }

 private:
  Renderer renderer_;
  int period_;
  std::mt19937_64 rng_;
  std::optional<hal::Frame> latest_;
};

// Text in and out: what the scenario says is queued for the robot to hear; what the robot says
// is kept, with the sim time, for the narrative and the `said` expectations.
class SimSpeech : public hal::SpeechDevice {
 public:
  std::vector<std::string> heard() override;
  void say(const std::string& text) override { spoken_.push_back(text); }
  void hear(const std::string& text) { pending_.push_back(text); }
  const std::vector<std::string>& spoken() const { return spoken_; }

 private:
  std::deque<std::string> pending_;
  std::vector<std::string> spoken_;
};

}  // namespace osm::sim
