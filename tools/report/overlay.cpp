// The belief context over the camera's view — see overlay.hpp.
#include "tools/report/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "behaviors/belief_read.hpp"
#include "behaviors/pose_value.hpp"

namespace osm::report {
namespace {

using behaviors::point_of;

constexpr Tick kFresh = 50;  // ticks: data older than this is drawn as stale

const Schema* body_schema(const BeliefContext& b, const char* label) {
  for (const auto& [id, s] : b.schemas()) {
    if (s.type == SchemaType::Body && s.label == label) return &s;
  }
  return nullptr;
}

void label(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& color) {
  constexpr double kScale = 0.38;
  int base = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kScale, 1, &base);
  at.x = std::clamp(at.x, 0, std::max(0, img.cols - size.width));
  at.y = std::clamp(at.y, size.height + 2, img.rows - 2);
  cv::rectangle(img, {at.x - 1, at.y - size.height - 2}, {at.x + size.width + 1, at.y + base},
                cv::Scalar(20, 20, 20), cv::FILLED);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, kScale, color, 1, cv::LINE_AA);
}

void dashed_rectangle(cv::Mat& img, cv::Rect r, const cv::Scalar& color) {
  const cv::Point corners[] = {r.tl(), {r.x + r.width, r.y}, r.br(), {r.x, r.y + r.height}};
  for (int i = 0; i < 4; ++i) {
    const cv::Point a = corners[i], b = corners[(i + 1) % 4];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    for (double s = 0; s < len; s += 8) {
      const double e = std::min(len, s + 4);
      cv::line(img, a + (b - a) * (s / len), a + (b - a) * (e / len), color, 1);
    }
  }
}

}  // namespace

// The object schema's categories, as its label says them: "#9 red block large".
std::string schema_label(const Schema& s) {
  std::string out = "#" + std::to_string(s.id);
  for (const Field<std::string> field :
       {behaviors::kColor, behaviors::kShape, behaviors::kSize, behaviors::kWeight}) {
    if (const std::string* v = s.history.value(field)) out += " " + *v;
  }
  if (s.history.is_true(behaviors::kHeld)) out += " (held)";
  return out;
}

namespace {

// Image coordinates at the overlay's scale.
struct Scaled {
  int scale;
  cv::Point operator()(double u, double v) const {
    return cv::Point(static_cast<int>(std::lround(u * scale)),
                     static_cast<int>(std::lround(v * scale)));
  }
};

// The occlusion zone (the arm's and hand's projection, §4.7.2).
void draw_occlusion_zone(cv::Mat& img, const BeliefContext& b, const Scaled& px) {
  if (const Schema* arm = body_schema(b, "arm")) {
    if (const Vector* z = arm->history.value(behaviors::kImageZone); z && !z->empty()) {
      cv::Mat shade = img.clone();
      std::size_t at = 1;
      for (std::size_t p = 0; p < static_cast<std::size_t>((*z)[0]) && at < z->size(); ++p) {
        const auto n = static_cast<std::size_t>((*z)[at++]);
        std::vector<cv::Point> poly;
        for (std::size_t i = 0; i < n && at + 1 < z->size(); ++i, at += 2) {
          poly.push_back(px((*z)[at], (*z)[at + 1]));
        }
        if (poly.size() >= 3) {
          cv::fillConvexPoly(shade, poly, cv::Scalar(40, 40, 160));
          cv::polylines(img, poly, true, cv::Scalar(60, 60, 220), 1, cv::LINE_AA);
        }
      }
      cv::addWeighted(shade, 0.35, img, 0.65, 0, img);
    }
  }
}

// The segmentation's regions: centroid and a circle of the region's area.
void draw_regions(cv::Mat& img, const BeliefContext& b, Tick now, const Scaled& px) {
  const int scale = px.scale;
  for (const auto& [pid, h] : b.unbound_histories()) {
    const HistoryEntry* e = h.latest(behaviors::kRegions);
    const Vector* r = value_in(e, behaviors::kRegions);
    if (!r || now - e->tick > kFresh) continue;
    for (std::size_t i = 0; i + 3 < r->size(); i += 4) {
      const cv::Point c = px((*r)[i], (*r)[i + 1]);
      const int radius = static_cast<int>(std::sqrt((*r)[i + 2] / M_PI) * scale);
      cv::circle(img, c, std::max(2, radius), cv::Scalar(170, 170, 170), 1, cv::LINE_AA);
      cv::drawMarker(img, c, cv::Scalar(200, 200, 200), cv::MARKER_CROSS, 6, 1);
    }
  }
}

// Each object schema where its tracker sees it, labelled with its categories; one not seen
// in this frame (under the arm, or out of view) dashed where its believed location projects.
void draw_objects(cv::Mat& img, const BeliefContext& b, Tick now, const hal::Frame& frame,
                  const hal::Intrinsics& k, const std::optional<hal::Pose>& cam, const Scaled& px) {
  const int scale = px.scale;
  for (const auto& [id, s] : b.schemas()) {
    if (s.type != SchemaType::Object) continue;
    const HistoryEntry* pos = s.history.latest(behaviors::kVisualPosition);
    const Vector* p = value_in(pos, behaviors::kVisualPosition);
    const Vector* extent = s.history.value(behaviors::kVisualExtent);
    const bool fresh = p && p->size() >= 2 && now - pos->tick <= kFresh;
    std::optional<Eigen::Vector2d> at;
    if (fresh) {
      at = Eigen::Vector2d((*p)[0], (*p)[1]);
    } else if (const auto where = behaviors::location_of(b, id); where && cam) {
      at = hal::project(k, *cam, *where);
    }
    if (!at || at->x() < 0 || at->y() < 0 || at->x() >= frame.width || at->y() >= frame.height) {
      continue;
    }
    const cv::Point c = px(at->x(), at->y());
    const int w = extent ? static_cast<int>((*extent)[0] * scale) : 12;
    const int h = extent ? static_cast<int>((*extent)[1] * scale) : 12;
    const cv::Rect box(c.x - w / 2 - 2, c.y - h / 2 - 2, w + 4, h + 4);
    const cv::Scalar color = fresh ? cv::Scalar(80, 230, 80) : cv::Scalar(40, 200, 230);
    if (fresh) {
      cv::rectangle(img, box, color, 1, cv::LINE_AA);
    } else {
      dashed_rectangle(img, box, color);
    }
    label(img, schema_label(s), {box.x, box.y - 3}, color);
  }
}

// The hand's tool point and recent fingertip contacts, projected with the camera's pose as
// the camera's body schema holds it.
void draw_hand(cv::Mat& img, const BeliefContext& b, Tick now, const hal::Intrinsics& k,
               const hal::Pose& cam, const Scaled& px) {
  if (const Schema* hand = body_schema(b, "hand")) {
    if (const auto tool = point_of(hand->history.value(behaviors::kTool))) {
      if (const auto q = hal::project(k, cam, *tool)) {
        const cv::Point c = px(q->x(), q->y());
        cv::circle(img, c, 6, cv::Scalar(230, 80, 230), 2, cv::LINE_AA);
        label(img, "hand", c + cv::Point(8, -6), cv::Scalar(230, 80, 230));
      }
    }
  }
  for (const auto& [pid, h] : b.unbound_histories()) {
    for (const HistoryEntry* e : h.since(behaviors::kContact, now - kFresh)) {
      const auto at = point_of(value_in(e, behaviors::kContact));
      const auto q = at ? hal::project(k, cam, *at) : std::nullopt;
      if (q) cv::circle(img, px(q->x(), q->y()), 4, cv::Scalar(40, 40, 255), cv::FILLED);
    }
  }
}

}  // namespace

cv::Mat belief_overlay(const Engine& engine, const hal::Frame& frame, const hal::Intrinsics& k,
                       int scale) {
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3,
                    const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat img;
  cv::cvtColor(rgb, img, cv::COLOR_RGB2BGR);
  if (scale <= 0) scale = std::max(1, (640 + frame.width - 1) / frame.width);
  cv::resize(img, img, {}, scale, scale, cv::INTER_NEAREST);
  const BeliefContext& b = engine.belief();
  const Tick now = engine.now();
  const Scaled px{scale};
  draw_occlusion_zone(img, b, px);
  draw_regions(img, b, now, px);
  const Schema* camera = body_schema(b, "camera");
  const Vector* pose = camera ? camera->history.value(behaviors::kPose) : nullptr;
  const std::optional<hal::Pose> cam = pose && pose->size() >= 12
                                           ? std::optional<hal::Pose>(behaviors::pose_of(*pose))
                                           : std::nullopt;
  draw_objects(img, b, now, frame, k, cam, px);
  if (cam) draw_hand(img, b, now, k, *cam, px);
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%.2f s", static_cast<double>(engine.sim_time()) / 1e6);
  label(img, stamp, {4, img.rows - 4}, cv::Scalar(255, 255, 255));
  return img;
}

}  // namespace osm::report
