// thesis §4.7.2, §4.5.4 — an object's top from its region's lit part; see top_face.hpp.
#include "behaviors/vision/top_face.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace osm::vision {

namespace {

using Eigen::Vector2d;

// The pixel nearest a point of the image.
std::pair<int, int> pixel_at(const Vector2d& q) {
  return {static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y()))};
}

// Regions below an object's top, at most: objects it hides the tops of, or a larger top it stands
// on and what that one stands on.
constexpr std::size_t kPile = 3;

// How far past `upper`'s edge `lower`'s top may begin: pixels of neither (an edge's blend)
// between them.
constexpr double kEdgeGap = 3;

// Whether `upper`, whose side's foot meets `lower`'s lit top at `foot`, stands on that top:
// `lower`'s lit top shows on both sides of `upper`, `rise` pixels above the foot — further back
// than the foot. A nearer object's top hiding the foot of one behind it ends at that foot: its
// edge beside it is no higher (a round top's falls away, a turned block's rises on one side
// only).
bool stands_on(const Segmenter& segmenter, const Region& upper, const Region& lower,
               const Vector2d& foot, const Vector2d& down, double rise) {
  const Vector2d across(-down.y(), down.x());
  const Vector2d from = foot - rise * down;
  const double widest = 2.0 * (upper.x1 - upper.x0 + 1);
  for (const double side : {-1.0, 1.0}) {
    double t = 0;
    for (; t < widest; t += 0.5) {
      const auto [x, y] = pixel_at(from + side * t * across);
      if (!segmenter.contains(upper, x, y)) break;
    }
    bool beside = false;
    for (const double end = t + kEdgeGap; t <= end && !beside; t += 0.5) {
      const auto [x, y] = pixel_at(from + side * t * across);
      beside = segmenter.lit(lower, x, y);
    }
    if (!beside) return false;
  }
  return true;
}

}  // namespace

std::optional<TopFace> top_face(const Segmenter& segmenter, const Region& region) {
  if (region.top_area == 0 || !segmenter.colors().shows_shading(region.color)) return std::nullopt;
  return TopFace{{region.tcx, region.tcy},
                 1.0 - static_cast<double>(region.top_area) / region.area};
}

bool top_covered(const Segmenter& segmenter, const Region& region, double hidden_share) {
  if (!segmenter.colors().shows_shading(region.color)) return false;
  const int w = region.x1 - region.x0 + 1;
  int columns = 0, met = 0;
  const Region* on = nullptr;  // the region above in the middle column it meets, and where
  Vector2d foot;
  const int middle = (region.x0 + region.x1) / 2;
  for (int x = region.x0 + w / 4; x <= region.x1 - w / 4; ++x, ++columns) {
    int y = region.y0;
    while (y <= region.y1 && !segmenter.contains(region, x, y)) ++y;
    const Region* above = y <= region.y1 ? segmenter.region_at(x, y - 1) : nullptr;
    if (above == nullptr || above->label == region.label) continue;
    ++met;
    if (on == nullptr || std::abs(x - middle) < std::abs(foot.x() - middle)) {
      on = above;
      foot = Vector2d(x, y - 1);
    }
  }
  if (columns == 0 || 2 * met <= columns) return false;
  if (region.top_area <= (1.0 - hidden_share) * region.area) return true;
  // Less of it in shade: covered where a smaller object stands on it, its top showing on both
  // sides of that one's foot (measured in the middle column met).
  double side = 0;  // how long the side of the one on it shows above its foot (pixels)
  while (segmenter.contains(*on, static_cast<int>(foot.x()), static_cast<int>(foot.y() - side)) &&
         !segmenter.lit(*on, static_cast<int>(foot.x()), static_cast<int>(foot.y() - side))) {
    ++side;
  }
  return stands_on(segmenter, *on, region, foot, Vector2d(0, 1), std::max(1.0, side / 2));
}

namespace {

// top_height, of an object `depth` up a pile of larger tops.
std::optional<TopHeight> height_of_top(const Segmenter& segmenter, const Region& region,
                                       const hal::Intrinsics& k, const Eigen::Isometry3d& camera,
                                       double support, std::size_t depth) {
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
  const double longest = 4 * (region.y1 - region.y0 + 1);  // pixels to march, at most
  const Eigen::Vector3d o = camera.translation();
  std::vector<double> tops;             // where the foot meets the background: the top's height
  std::vector<double> piled, piled_on;  // where it stands on a pile: the top's height, the pile's
  std::vector<std::pair<int, std::optional<double>>> bases;  // larger tops' heights, by region
  for (int s = -reach; s <= reach; ++s) {
    // March down from the top's centre line: the last lit point is the top's near edge, the
    // last point of the region the side's foot.
    const Eigen::Vector2d from = centre + s * across;
    auto pixel = [&](double t) { return pixel_at(from + t * down); };
    double top = -1, foot = -1;
    for (double t = 0; t < longest; t += 0.5) {
      const auto [x, y] = pixel(t);
      if (!segmenter.contains(region, x, y)) {
        if (foot >= 0) break;
        continue;  // (a top partly covered by one on it can have its centre on that one)
      }
      foot = t;
      if (segmenter.lit(region, x, y)) top = t;
    }
    if (top < 0 || foot <= top) continue;  // the side must show below the top
    // Below the foot: the background, or the side of a region whose top this one hides —
    // it stands on it: that one's first and last points along the march, and so on down; or
    // the lit top of a larger one it stands on (`base`: that top's height).
    std::vector<std::pair<double, double>> below;
    std::optional<double> base;
    const Region* upper = &region;
    double upper_side = foot - top;  // how long the side of the one above shows (pixels)
    bool seen = true;
    for (double end = foot; seen;) {
      const auto [bx, by] = pixel(end + 1.0);
      const Region* next = segmenter.region_at(bx, by);
      if (next == nullptr) break;
      // Too high a pile, a fleck, or the colour of the one above (a block on a block of its
      // colour is one region with it: this is a nearer one of that colour, hiding the foot):
      // not measured here.
      seen = below.size() < kPile && next->area >= segmenter.min_area() &&
             next->color != region.color && segmenter.colors().shows_shading(next->color);
      if (seen && segmenter.lit(*next, bx, by)) {
        // Its top in view: a larger one the one above stands on, measured down to its own
        // foot; else a nearer object hiding the foot: not measured.
        if (depth + 1 < kPile &&
            stands_on(segmenter, *upper, *next, from + end * down, down, upper_side / 2)) {
          const auto known = std::find_if(bases.begin(), bases.end(),
                                          [&](const auto& b) { return b.first == next->label; });
          if (known != bases.end()) {
            base = known->second;
          } else {
            const auto h = height_of_top(segmenter, *next, k, camera, 0.0, depth + 1);
            if (h) base = h->support + h->height;
            bases.emplace_back(next->label, base);
          }
        }
        seen = base.has_value();
        break;
      }
      double last = end + 1.0;
      for (double t = last; seen && t < end + 1.0 + longest; t += 0.5) {
        const auto [x, y] = pixel(t);
        if (!segmenter.contains(*next, x, y)) break;
        seen = !segmenter.lit(*next, x, y);
        last = t;
      }
      below.emplace_back(end + 1.0, last);
      upper = next;
      upper_side = last - end - 1.0;
      end = last;
    }
    if (!seen) continue;
    // From the bottom up (a pile stands on the table, or on a larger top): each top where the
    // ray through its near edge passes above its foot.
    const auto top_over = [&](double edge, double at, double plane) -> std::optional<double> {
      const auto foot_at = hal::on_plane(k, camera, from + at * down, plane);
      const Eigen::Vector3d d = hal::ray_of(k, camera, from + edge * down);
      const double along = d.head<2>().squaredNorm();
      if (!foot_at || along < 1e-9) return std::nullopt;
      return o.z() + (foot_at->head<2>() - o.head<2>()).dot(d.head<2>()) / along * d.z();
    };
    double plane = base ? *base : below.empty() ? support : 0.0;
    for (auto it = below.rbegin(); it != below.rend() && seen; ++it) {
      const auto z = top_over(it->first, it->second, plane);
      seen = z && *z > plane;
      if (seen) plane = *z;
    }
    const auto z = seen ? top_over(top, foot, plane) : std::nullopt;
    if (!z) continue;
    if (below.empty() && !base) {
      tops.push_back(*z - plane);
    } else {
      piled.push_back(*z - plane);
      piled_on.push_back(plane);
    }
  }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const bool on_pile = piled.size() > tops.size();
  if ((on_pile ? piled : tops).empty()) return std::nullopt;
  const TopHeight h{median(on_pile ? piled : tops), on_pile ? median(piled_on) : support};
  if (!(h.height > 0.005 && h.height < 0.5)) return std::nullopt;
  return h;
}

}  // namespace

std::optional<TopHeight> top_height(const Segmenter& segmenter, const Region& region,
                                    const hal::Intrinsics& k, const Eigen::Isometry3d& camera,
                                    double support) {
  return height_of_top(segmenter, region, k, camera, support, 0);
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
