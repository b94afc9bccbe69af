// thesis §4.7.2 "Coordinate Transformation": the camera's geometry — the pinhole model with
// radial lens distortion that maps a point in the robot's frame to a pixel, and back from a
// pixel to the ray it saw, with the distortion corrected. The camera link frame looks along its
// x axis with z up (the URDF's convention); pixels count from the image's upper left.
// The simulator's camera produces images by this model; the vision behaviors invert it.
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <optional>

#include "hal/device_interfaces.hpp"

namespace osm::hal {

// From the camera link's frame to the optical frame (z forward, x right, y down).
inline Eigen::Matrix3d optical_from_link() {
  Eigen::Matrix3d m;
  m << 0, -1, 0,  //
      0, 0, -1,   //
      1, 0, 0;
  return m;
}

// The radial factor at normalised radius² r2. The polynomial is held at its value for r2 = 1
// (45° off axis, well outside the image) so that far points never fold back into view.
inline double radial_factor(const Intrinsics& k, double r2) {
  r2 = std::min(r2, 1.0);
  return 1 + k.k1 * r2 + k.k2 * r2 * r2;
}

// Normalised image coordinates (x/z, y/z) → distorted, and back (fixed-point iteration).
inline Eigen::Vector2d distort(const Intrinsics& k, const Eigen::Vector2d& n) {
  return n * radial_factor(k, n.squaredNorm());
}
inline Eigen::Vector2d undistort(const Intrinsics& k, const Eigen::Vector2d& d) {
  Eigen::Vector2d n = d;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector2d next = d / radial_factor(k, n.squaredNorm());
    const bool settled = (next - n).squaredNorm() < 1e-24;
    n = next;
    if (settled) break;
  }
  return n;
}

// A point in the optical frame (z > 0) → its pixel.
inline Eigen::Vector2d pixel_of(const Intrinsics& k, const Eigen::Vector3d& optical) {
  const Eigen::Vector2d d = distort(k, optical.head<2>() / optical.z());
  return {k.fx * d.x() + k.cx, k.fy * d.y() + k.cy};
}

// A point in the robot's frame → its pixel, seen from the camera link pose; nothing if it is
// behind the camera.
inline std::optional<Eigen::Vector2d> project(const Intrinsics& k, const Eigen::Isometry3d& camera,
                                              const Eigen::Vector3d& point) {
  const Eigen::Vector3d c = optical_from_link() * (camera.inverse() * point);
  if (c.z() <= 1e-6) return std::nullopt;
  return pixel_of(k, c);
}

// The pixel's ray in the robot's frame: unit direction from the camera's centre.
inline Eigen::Vector3d ray_of(const Intrinsics& k, const Eigen::Isometry3d& camera,
                              const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d n = undistort(k, {(pixel.x() - k.cx) / k.fx, (pixel.y() - k.cy) / k.fy});
  return (camera.linear() * (optical_from_link().transpose() * Eigen::Vector3d(n.x(), n.y(), 1)))
      .normalized();
}

// Where the pixel's ray meets the horizontal plane z = height; nothing if it never does.
inline std::optional<Eigen::Vector3d> on_plane(const Intrinsics& k, const Eigen::Isometry3d& camera,
                                               const Eigen::Vector2d& pixel, double height) {
  const Eigen::Vector3d d = ray_of(k, camera, pixel);
  const Eigen::Vector3d o = camera.translation();
  if (d.z() > -1e-6) return std::nullopt;
  const double t = (height - o.z()) / d.z();
  return o + t * d;
}

}  // namespace osm::hal
