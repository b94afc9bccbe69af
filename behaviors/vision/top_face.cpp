// thesis §4.7.2, §4.5.4 — an object's top from its region's lit part; see top_face.hpp.
#include "behaviors/vision/top_face.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace osm::vision {

std::optional<TopFace> top_face(const Segmenter& segmenter, const Region& region) {
  if (region.top_area == 0 || !segmenter.colors().shows_shading(region.color)) return std::nullopt;
  return TopFace{{region.tcx, region.tcy},
                 1.0 - static_cast<double>(region.top_area) / region.area};
}

std::optional<double> top_height(const Segmenter& segmenter, const Region& region,
                                 const hal::Intrinsics& k, const Eigen::Isometry3d& camera,
                                 double support) {
  if (region.top_area == 0) return std::nullopt;
  // Which way is down in the image at the top: world verticals converge on the point below the
  // camera, so off the image's centre they lean.
  const Eigen::Vector2d centre(region.tcx, region.tcy);
  const auto at = hal::on_plane(k, camera, centre, support);
  if (!at) return std::nullopt;
  const auto above = hal::project(k, camera, *at + Eigen::Vector3d(0, 0, 0.01));
  const auto here = hal::project(k, camera, *at);
  if (!above || !here || (*here - *above).norm() < 1e-6) return std::nullopt;
  const Eigen::Vector2d down = (*here - *above).normalized();
  const Eigen::Vector2d across(-down.y(), down.x());
  const int reach = std::max(1, (region.x1 - region.x0) / 6);
  const Eigen::Vector3d o = camera.translation();
  std::vector<double> heights;
  for (int s = -reach; s <= reach; ++s) {
    // March down from the top's centre line: the last lit point is the top's near edge, the
    // last point of the region the side's foot.
    const Eigen::Vector2d from = centre + s * across;
    auto pixel = [&](double t) {
      const Eigen::Vector2d q = from + t * down;
      return std::pair{static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y()))};
    };
    double top = -1, foot = -1;
    for (double t = 0; t < 4 * (region.y1 - region.y0 + 1); t += 0.5) {
      const auto [x, y] = pixel(t);
      if (!segmenter.contains(region, x, y)) {
        if (t > 0) break;
        continue;
      }
      foot = t;
      if (segmenter.lit(region, x, y)) top = t;
    }
    // The side must show below the top, and end against the background: a nearer object
    // there would be hiding its foot.
    if (top < 0 || foot <= top) continue;
    const auto [bx, by] = pixel(foot + 1.0);
    if (segmenter.surface_at(bx, by) != ColorModel::kNone) continue;
    const auto base = hal::on_plane(k, camera, from + foot * down, support);
    if (!base) continue;
    const Eigen::Vector3d d = hal::ray_of(k, camera, from + top * down);
    const double along = d.head<2>().squaredNorm();
    if (along < 1e-9) continue;
    const double t = (base->head<2>() - o.head<2>()).dot(d.head<2>()) / along;
    heights.push_back(o.z() + t * d.z() - support);
  }
  if (heights.empty()) return std::nullopt;
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  const double h = heights[heights.size() / 2];
  if (!(h > 0.005 && h < 0.5)) return std::nullopt;
  return h;
}

std::optional<TopOutline> top_outline(const Segmenter& segmenter, const Region& region,
                                      const hal::Intrinsics& k, const Eigen::Isometry3d& camera,
                                      double height) {
  std::vector<cv::Point2f> on_plane;
  for (const auto& [u, v] : segmenter.top_boundary(region)) {
    if (const auto p = hal::on_plane(k, camera, {u, v}, height)) {
      on_plane.emplace_back(static_cast<float>(p->x()), static_cast<float>(p->y()));
    }
  }
  if (on_plane.size() < 5) return std::nullopt;
  const cv::RotatedRect r = cv::minAreaRect(on_plane);
  std::vector<cv::Point2f> hull;
  cv::convexHull(on_plane, hull);
  const double rect = static_cast<double>(r.size.width) * r.size.height;
  if (rect <= 0) return std::nullopt;
  return TopOutline{std::remainder(r.angle * M_PI / 180.0, M_PI / 2),
                    std::min(r.size.width, r.size.height), std::max(r.size.width, r.size.height),
                    cv::contourArea(hull) / rect};
}

}  // namespace osm::vision
