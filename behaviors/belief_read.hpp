// Reading the belief context (thesis §3.3.1): the attributes the Trisk processes look up most — an
// object's location and support, the hand's tool point.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>

#include "behaviors/history_fields.hpp"
#include "engine/belief/belief_context.hpp"

namespace osm::behaviors {

// A vector value as a point, if it has three coordinates.
inline std::optional<Eigen::Vector3d> point_of(const Vector* v) {
  if (!v || v->size() < 3) return std::nullopt;
  return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
}

// A point as a history value.
inline Vector point_value(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// The schema's latest value of `field` as a point, if it has one.
inline std::optional<Eigen::Vector3d> point_of(const BeliefContext& b, SchemaId s,
                                               Field<Vector> field) {
  const Schema* schema = b.schema(s);
  return schema ? point_of(schema->history.value(field)) : std::nullopt;
}

// The reconciled location of an object schema (its coordination process writes it, §4.8).
inline std::optional<Eigen::Vector3d> location_of(const BeliefContext& b, SchemaId s) {
  return point_of(b, s, kLocation);
}

// The newest number in a schema's field, if any.
inline std::optional<double> number_of(const BeliefContext& b, SchemaId s, Field<double> field) {
  const Schema* schema = b.schema(s);
  const double* v = schema ? schema->history.value(field) : nullptr;
  return v ? std::optional<double>(*v) : std::nullopt;
}

// The height of what an object stands on (PutDown writes it; the table, 0, until then).
inline double support_of(const BeliefContext& b, SchemaId s) {
  return number_of(b, s, kSupport).value_or(0.0);
}

// What an object in the hand comes down onto: the support written since it was grasped (it was
// felt coming to rest there), else the table — what it stood on before says nothing of where it
// has been carried.
inline double support_in_hand(const BeliefContext& b, SchemaId s) {
  const Schema* o = b.schema(s);
  const HistoryEntry* support = o ? o->history.latest(kSupport) : nullptr;
  const HistoryEntry* held = o ? o->history.latest(kHeld) : nullptr;
  return support && held && support->tick >= held->tick ? support_of(b, s) : 0.0;
}

// The object schema whose location is nearest `p` and within `within` metres.
inline SchemaId nearest_object(const BeliefContext& b, const Eigen::Vector3d& p, double within) {
  SchemaId best = kNoSchema;
  double nearest = within;
  for (const auto& [id, schema] : b.schemas()) {
    if (schema.type != SchemaType::Object) continue;
    const auto at = point_of(schema.history.value(kLocation));
    if (!at) continue;
    const double d = (*at - p).norm();
    if (d <= nearest) nearest = d, best = id;
  }
  return best;
}

}  // namespace osm::behaviors
