// The object schemas as ROS markers — see belief_markers.hpp.
#include "tools/report/belief_markers.hpp"

#include <algorithm>
#include <optional>

#include "behaviors/belief_read.hpp"
#include "behaviors/vision/color_model.hpp"
#include "tools/report/overlay.hpp"

namespace osm::report {
namespace {

constexpr Tick kEvery = 10;  // ticks between marker updates (10 Hz at 100 Hz ticks)

}  // namespace

BeliefMarkers::BeliefMarkers(const std::string& colors) {
  std::map<std::string, std::array<double, 4>> sums;  // r, g, b, n
  for (const vision::ColorExample& e : vision::read_training(colors).examples) {
    std::array<double, 4>& s = sums[e.label];
    s[0] += e.r, s[1] += e.g, s[2] += e.b, s[3] += 1;
  }
  for (const auto& [name, s] : sums) {
    colors_[name] = {static_cast<float>(s[0] / s[3] / 255), static_cast<float>(s[1] / s[3] / 255),
                     static_cast<float>(s[2] / s[3] / 255)};
  }
}

void BeliefMarkers::noticed(const Traced& e) {
  const EventKind kind = kind_of(e.event);
  changed_ = changed_ || kind == EventKind::SchemaCreated || kind == EventKind::SchemaMerged ||
             kind == EventKind::SchemaDeleted;
}

bool BeliefMarkers::due(Tick now) {
  const bool due = changed_ || now % kEvery == 0;
  changed_ = false;
  return due;
}

std::vector<hal::ros::SchemaMarker> BeliefMarkers::of(const Engine& engine) const {
  const BeliefContext& b = engine.belief();
  std::vector<hal::ros::SchemaMarker> markers;
  for (const auto& [id, s] : b.schemas()) {
    if (s.type != SchemaType::Object) continue;
    const std::optional<Eigen::Vector3d> at = behaviors::location_of(b, id);
    if (!at) continue;
    hal::ros::SchemaMarker m;
    m.id = static_cast<int>(id);
    m.at = *at;
    const auto number = [&](Field<double> field, double otherwise) {
      return behaviors::number_of(b, id, field).value_or(otherwise);
    };
    m.size = {number(behaviors::kVisualLength, 0.05), number(behaviors::kVisualWidth, 0.05),
              number(behaviors::kVisualHeight, 0.05)};
    m.at.z() = std::max(m.at.z(), m.size.z() / 2);  // the marker's centre, not its base
    m.yaw = number(behaviors::kVisualYaw, 0);
    if (const std::string* c = s.history.value(behaviors::kColor)) {
      if (const auto it = colors_.find(*c); it != colors_.end()) m.rgb = it->second;
    }
    m.label = schema_label(s);
    markers.push_back(std::move(m));
  }
  return markers;
}

}  // namespace osm::report
