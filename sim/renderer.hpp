// thesis §4.4.4, §4.5.2: the camera's pixels. A pinhole projection of the table, the objects and
// the robot's links into an RGB image, drawn far to near (painter's algorithm, correct for these
// convex, separated primitives), with Lambert shading from a light above, soft shadows of the
// objects on the table, and seeded noise: per-pixel Gaussian noise, spurious blobs, and heavy
// noise during a fault. These are the pixels the vision behaviors segment; nothing else about
// the scene reaches the robot's eyes.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "hal/device_interfaces.hpp"
#include "sim/scene.hpp"

namespace osm::sim {

struct RenderConfig {
  int width = 640, height = 480;
  double fov_deg = 60;       // horizontal
  double pixel_noise = 3.0;  // standard deviation, in 0..255 units
  double blob_rate = 0.0;    // expected spurious blobs per frame
  bool shadows = true;
  double k1 = -0.06, k2 = 0.0;  // radial lens distortion (barrel)
};

class Renderer {
 public:
  explicit Renderer(RenderConfig config = {});
  hal::Intrinsics intrinsics() const { return intrinsics_; }
  // The view from `camera` (the URDF camera link: looking along its x axis, z up) at `taken`.
  // `noise_scale` multiplies the pixel noise (a noise-burst fault).
  // With `labels`, also each pixel's index into pixel_labels(), row-major.
  hal::Frame render(const Scene& scene, const Eigen::Isometry3d& camera, Tick taken,
                    std::mt19937_64& rng, double noise_scale = 1.0,
                    std::vector<std::uint8_t>* labels = nullptr) const;
  const RenderConfig& config() const { return config_; }

 private:
  RenderConfig config_;
  hal::Intrinsics intrinsics_;
  // Unit Gaussian samples, made once; each frame's pixel noise is a window of them at an offset
  // drawn from the seeded generator (drawing 230 400 fresh samples a frame cost 2.5 ms).
  std::vector<float> noise_;
};

// Writes a frame as PNG (OpenCV's imwrite); false if it could not.
bool write_png(const hal::Frame& frame, const std::string& path);

}  // namespace osm::sim
