// thesis §4.5.2, §4.7.2 — segmentation, locations and claiming; see vision.hpp.
#include "behaviors/vision/vision.hpp"

#include <algorithm>
#include <cmath>

#include "behaviors/vision/table_point.hpp"
#include "hal/workcell.hpp"

namespace osm::vision {

bool OcclusionZone::contains(const Eigen::Vector2d& p, double reach) const {
  for (const auto& poly : polygons) {
    const std::size_t n = poly.size();
    if (n < 3) continue;
    // Inside a convex polygon: on the same side of every edge; near it: within the margin.
    bool inside = true;
    double sign = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % n];
      const Eigen::Vector2d e = b - a, d = p - a;
      const double cross = e.x() * d.y() - e.y() * d.x();
      if (cross != 0) {
        if (sign == 0) sign = cross;
        if ((cross > 0) != (sign > 0)) inside = false;
      }
      const double t = std::clamp(d.dot(e) / std::max(e.squaredNorm(), 1e-12), 0.0, 1.0);
      if ((a + t * e - p).norm() <= margin + reach) return true;
    }
    if (inside) return true;
  }
  return false;
}

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  if (points.size() < 3) return points;
  auto turn = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {  // lower chain
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && turn(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

OcclusionZone zone_from(const std::vector<double>& written, double margin) {
  OcclusionZone zone;
  zone.margin = margin;
  std::size_t at = 1;
  const std::size_t polygons = written.empty() ? 0 : static_cast<std::size_t>(written[0]);
  for (std::size_t p = 0; p < polygons && at < written.size(); ++p) {
    const std::size_t n = static_cast<std::size_t>(written[at++]);
    std::vector<Eigen::Vector2d> poly;
    for (std::size_t i = 0; i < n && at + 1 < written.size() + 1; ++i, at += 2) {
      poly.emplace_back(written[at], written[at + 1]);
    }
    zone.polygons.push_back(std::move(poly));
  }
  return zone;
}

Vision::Vision(hal::Robot robot, const ColorModel& colors,
               const behaviors::PerceptionConfig& config)
    : robot_(robot),
      config_(config),
      segmenter_(colors,
                 static_cast<int>(std::lround(
                     config.min_region_area *
                     std::pow(behaviors::pixel_scale(robot.camera.intrinsics().width), 2)))) {}

bool Vision::update(const OcclusionZone& zone) {
  const hal::Frame* frame = robot_.camera.frame(frame_tick_);
  if (frame == nullptr) return false;
  frame_tick_ = frame->taken;
  camera_ = robot_.neck.tool_pose();
  zone_ = zone;
  const hal::Intrinsics k = robot_.camera.intrinsics();
  sightings_.clear();
  for (const Region& r : segmenter_.segment(*frame)) {
    Sighting s{r};
    const auto p = table_point(k, camera_, r.cx, r.cy, r.x1 - r.x0 + 1);
    if (p && hal::over_table(p->head<2>(), config_.table_margin)) {
      s.table = *p;
      s.located = true;
    }
    s.occluded = zone_.contains({r.cx, r.cy});
    s.cut = r.x0 <= 0 || r.y0 <= 0 || r.x1 >= frame->width - 1 || r.y1 >= frame->height - 1;
    sightings_.push_back(s);
  }
  match();
  return true;
}

Eigen::Vector3d Vision::located_on(const Sighting& s, double support) const {
  if (support <= 0) return s.table;
  const auto p = table_point(robot_.camera.intrinsics(), camera_, s.region.cx, s.region.cy,
                             s.region.x1 - s.region.x0 + 1, support);
  return p ? *p : s.table;
}

double Vision::claim_distance(const Track& t, const Sighting& s, bool hidden_far) const {
  if (!s.located) return 1e9;
  const double position = (located_on(s, t.support) - t.last.table).norm() /
                          (config_.claim_metres * (hidden_far ? 4.0 : 1.0));
  const double size = std::abs(std::log(s.region.area / std::max(1.0, double(t.last.region.area))));
  // A region of another colour is another object (a swapped one, Interaction 5).
  const double color = s.region.color == t.last.region.color ? 0.0 : 2.0;
  return position + 0.5 * size + color;
}

void Vision::match() {
  candidates_.clear();
  for (auto& [id, t] : tracks_) {
    t.claimed = false;
    // An object last seen where the arm now hides it may reappear further away (moved under the
    // hand, Interaction 5): its position counts a quarter as much — after every plain claim.
    const bool hidden = zone_.contains({t.last.region.cx, t.last.region.cy});
    for (std::size_t i = 0; i < sightings_.size(); ++i) {
      const int at = static_cast<int>(i);
      if (const double d = claim_distance(t, sightings_[i], false); d <= config_.claim_within) {
        candidates_.emplace_back(false, d, id, at);
      } else if (!hidden) {
        continue;
      } else if (const double far = claim_distance(t, sightings_[i], true);
                 far <= config_.claim_within) {
        candidates_.emplace_back(true, far, id, at);
      }
    }
  }
  std::sort(candidates_.begin(), candidates_.end());
  taken_.assign(sightings_.size(), false);
  for (const auto& [hidden_far, d, id, i] : candidates_) {
    const Sighting& s = sightings_[static_cast<std::size_t>(i)];
    if (s.occluded) continue;  // untrustworthy data
    Track& t = tracks_.at(id);
    if (t.claimed || taken_[static_cast<std::size_t>(i)] || (s.cut && t.whole)) continue;
    t.claimed = true;
    t.whole = t.whole || !s.cut;
    taken_[static_cast<std::size_t>(i)] = true;
    t.last = s;
    t.last.table = located_on(t.last, t.support);
    t.seen = frame_tick_;
  }
  unclaimed_.clear();
  for (std::size_t i = 0; i < sightings_.size(); ++i) {
    if (!taken_[i] && !sightings_[i].occluded && !sightings_[i].cut && sightings_[i].located) {
      unclaimed_.push_back(static_cast<int>(i));
    }
  }
}

std::optional<Eigen::Vector2d> Vision::image_point(const Eigen::Vector3d& table_point) const {
  const hal::Intrinsics k = robot_.camera.intrinsics();
  const auto px = hal::project(k, robot_.neck.tool_pose(), table_point);
  if (!px || px->x() < 0 || px->y() < 0 || px->x() >= k.width || px->y() >= k.height) return {};
  return px;
}

void Vision::add_track(ProcessId tracker, int sighting) {
  Track t;
  t.last = sightings_.at(static_cast<std::size_t>(sighting));
  t.seen = t.born = frame_tick_;
  t.claimed = true;
  t.whole = !t.last.cut;
  tracks_[tracker] = t;
  unclaimed_.erase(std::remove(unclaimed_.begin(), unclaimed_.end(), sighting), unclaimed_.end());
}

const Track* Vision::track(ProcessId tracker) const {
  const auto it = tracks_.find(tracker);
  return it == tracks_.end() ? nullptr : &it->second;
}

void Vision::expect_at(ProcessId tracker, const Eigen::Vector3d& table) {
  if (auto it = tracks_.find(tracker); it != tracks_.end()) it->second.last.table = table;
}

void Vision::set_support(ProcessId tracker, double height) {
  if (auto it = tracks_.find(tracker); it != tracks_.end()) {
    Track& t = it->second;
    if (height == t.support) return;
    // Expected on the new plane: its region of the newest frame seen there (the same pixels
    // seen standing on a pile are further along their rays), else where it was, raised.
    t.last.table = t.seen == frame_tick_ ? located_on(t.last, height)
                                         : t.last.table + Eigen::Vector3d(0, 0, height - t.support);
    t.support = height;
  }
}

}  // namespace osm::vision
