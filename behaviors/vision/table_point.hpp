// thesis §4.7.2 "Coordinate Transformation": objects not in the hand are on the table, so a
// region's centroid and the camera's pose and intrinsics give its physical location. The
// centroid of an object's silhouette is close to the image of its centre, which stands above
// the table by about half the object's width. The region's width in pixels measures a ball's
// diameter but up to 1.4 times a block's side (seen corner on), so the centre is taken at 0.42
// of the measured width: within a fifth of the truth for either.
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>

#include "hal/camera_geometry.hpp"

namespace osm::vision {

inline std::optional<Eigen::Vector3d> table_point(const hal::Intrinsics& k,
                                                  const Eigen::Isometry3d& camera, double u,
                                                  double v, double width_px) {
  std::optional<Eigen::Vector3d> p = hal::on_plane(k, camera, {u, v}, 0.0);
  if (!p) return p;
  for (int i = 0; i < 3; ++i) {  // the height depends on the distance, which depends on it
    const double range = (*p - camera.translation()).norm();
    const double width = width_px * range / k.fx;
    const double centre = std::clamp(0.42 * width, 0.01, 0.08);
    p = hal::on_plane(k, camera, {u, v}, centre);
    if (!p) return p;
  }
  return p;
}

}  // namespace osm::vision
