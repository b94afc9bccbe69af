// thesis §4.7.2 "Coordinate Transformation": objects not in the hand are on the table, so a
// region's centroid and the camera's pose and intrinsics give its physical location. The
// centroid of an object's silhouette is close to the image of its centre, which stands above
// the table by about half the object's width. The region's width in pixels measures a ball's
// diameter but up to 1.4 times a block's side (seen corner on), so the centre is taken at 0.42
// of the measured width: within a fifth of the truth for either. The same plane gives the yaw of
// a block's faces (for turning the hand to them before a grasp) and the object's width. An object
// the robot put on another stands on that one's top (`support` above the table, §4.9).
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "hal/camera_geometry.hpp"

namespace osm::vision {

inline std::optional<Eigen::Vector3d> table_point(const hal::Intrinsics& k,
                                                  const Eigen::Isometry3d& camera, double u,
                                                  double v, double width_px,
                                                  double support = 0.0) {
  std::optional<Eigen::Vector3d> p = hal::on_plane(k, camera, {u, v}, support);
  if (!p) return p;
  for (int i = 0; i < 3; ++i) {  // the height depends on the distance, which depends on it
    const double range = (*p - camera.translation()).norm();
    const double width = width_px * range / k.fx;
    const double centre = std::clamp(0.42 * width, 0.01, 0.08);
    p = hal::on_plane(k, camera, {u, v}, support + centre);
    if (!p) return p;
  }
  return p;
}

// An object's footprint on the table: the smallest rectangle around its silhouette's boundary,
// each pixel taken to the plane `height` above the table. `yaw` is its faces' yaw in
// [-π/4, π/4); `width` its shorter side, which the faces seen beyond the top do not stretch (a
// block's width whatever its yaw, a disc's diameter).
struct Footprint {
  double yaw = 0;
  double width = 0;
};

// Nothing for a silhouette of fewer than five pixels off the plane's horizon.
inline std::optional<Footprint> table_footprint(const hal::Intrinsics& k,
                                                const Eigen::Isometry3d& camera,
                                                const std::vector<std::pair<int, int>>& boundary,
                                                double height) {
  std::vector<cv::Point2f> on_table;
  for (const auto& [u, v] : boundary) {
    if (const auto p = hal::on_plane(k, camera, {u, v}, height)) {
      on_table.emplace_back(static_cast<float>(p->x()), static_cast<float>(p->y()));
    }
  }
  if (on_table.size() < 5) return std::nullopt;
  const cv::RotatedRect r = cv::minAreaRect(on_table);
  const double a = r.angle * M_PI / 180.0;
  return Footprint{std::remainder(a, M_PI / 2), std::min(r.size.width, r.size.height)};
}

}  // namespace osm::vision
