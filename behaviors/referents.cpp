// Finding a noun phrase's referents — see referents.hpp.
#include "behaviors/referents.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "behaviors/belief_read.hpp"

namespace osm::behaviors {
namespace {

using Eigen::Vector2d;

// Two measures closer than this are the same to the eye: positions, distances (m), widths.
constexpr double kSamePlace = 0.01;
constexpr double kSameWidth = 0.006;
// An object this far to one side of a landmark is on that side of it ("behind", "left of").
constexpr double kToOneSide = 0.02;
// "beside", "next to": within this of the landmark.
constexpr double kBeside = 0.15;
// "on": its centre this much higher than the landmark's and within this across.
constexpr double kAbove = 0.02, kOnAcross = 0.04;

std::optional<Vector2d> at(const BeliefContext& b, SchemaId id) {
  const auto p = location_of(b, id);
  return p ? std::optional<Vector2d>(p->head<2>()) : std::nullopt;
}

// The objects `tokens` fit: those confirming every token; settling, the best partial matches
// when none does.
std::vector<SchemaId> fitting(const BeliefContext& b, const std::vector<DescriptionToken>& tokens,
                              bool settle) {
  std::vector<SchemaId> full = find_every(b, tokens);
  if (!full.empty() || !settle) return full;
  const ReferentSearch partial = find_referent(b, tokens, true, true);
  if (partial.referent != kNoSchema) return {partial.referent};
  return partial.candidates;
}

// The width vision measured (its longer side), or a size category's order.
std::optional<double> width_of(const BeliefContext& b, SchemaId id) {
  const auto length = number_of(b, id, kVisualLength);
  const auto width = number_of(b, id, kVisualWidth);
  if (length || width) return std::max(length.value_or(0.0), width.value_or(0.0));
  const Schema* s = b.schema(id);
  const std::string* size = s ? s->history.value(kSize) : nullptr;
  if (size) return *size == "large" ? 1.0 : 0.0;
  return std::nullopt;
}

std::optional<double> load_of(const BeliefContext& b, SchemaId id) {
  if (const auto load = number_of(b, id, kLoad)) return load;
  const Schema* s = b.schema(id);
  const std::string* weight = s ? s->history.value(kWeight) : nullptr;
  if (weight) return *weight == "heavy" ? 1e3 : 0.0;
  return std::nullopt;
}

// How far an object goes in a rank's order, the first the most (none: it cannot be placed).
std::optional<double> measure(const BeliefContext& b, SchemaId id, const std::string& rank,
                              const std::optional<Vector2d>& landmark) {
  if (rank == "large" || rank == "small") {
    const auto w = width_of(b, id);
    return w ? std::optional<double>(rank == "large" ? *w : -*w) : std::nullopt;
  }
  if (rank == "high" || rank == "low") {  // "the top square": the highest
    const auto p = location_of(b, id);
    return p ? std::optional<double>(rank == "high" ? p->z() : -p->z()) : std::nullopt;
  }
  if (rank == "heavy" || rank == "light") {
    const auto l = load_of(b, id);
    return l ? std::optional<double>(rank == "heavy" ? *l : -*l) : std::nullopt;
  }
  const auto p = at(b, id);
  if (!p) return std::nullopt;
  const Vector2d from = landmark.value_or(Vector2d::Zero());  // the robot stands at the origin
  if (rank == "left") return p->y();
  if (rank == "right") return -p->y();
  if (rank == "near") return -(*p - from).norm();
  if (rank == "far") return (*p - from).norm();
  return std::nullopt;
}

double tolerance(const std::string& rank) {
  return rank == "large" || rank == "small" ? kSameWidth : kSamePlace;
}

// Whether `id` stands in `relation` to the landmark at `l` (a 3-D location): on that side of it
// (within 45° of straight out from it, or anywhere on that side when `loose`), beside it, on it
// or under it.
bool related(const BeliefContext& b, SchemaId id, const std::string& relation,
             const Eigen::Vector3d& l, bool loose) {
  const auto p = location_of(b, id);
  if (!p) return false;
  const Vector2d d = (*p - l).head<2>();
  const auto side = [&](double along, double across) {
    return along > kToOneSide && (loose || along >= std::abs(across));
  };
  if (relation == "left_of") return side(d.y(), d.x());
  if (relation == "right_of") return side(-d.y(), d.x());
  if (relation == "behind") return side(d.x(), d.y());
  if (relation == "in_front_of") return side(-d.x(), d.y());
  if (relation == "beside") return d.norm() < kBeside;
  if (relation == "on") return p->z() - l.z() > kAbove && d.norm() < kOnAcross;
  if (relation == "under") return l.z() - p->z() > kAbove && d.norm() < kOnAcross;
  return true;  // near, far, away_from: an order, not a side
}

// Orders `objects` by `rank` (those it cannot place last); whether the first two tie.
bool order(const BeliefContext& b, std::vector<SchemaId>& objects, const std::string& rank,
           const std::optional<Vector2d>& landmark) {
  std::vector<std::pair<double, SchemaId>> scored;
  for (SchemaId id : objects) {
    scored.emplace_back(measure(b, id, rank, landmark).value_or(-1e9), id);
  }
  // The most first; of two alike, the one nearer the robot (then the older schema).
  const auto nearness = [&](SchemaId id) { return -at(b, id).value_or(Vector2d(9, 9)).norm(); };
  std::stable_sort(scored.begin(), scored.end(), [&](const auto& x, const auto& y) {
    if (std::abs(x.first - y.first) > tolerance(rank)) return x.first > y.first;
    return nearness(x.second) > nearness(y.second);
  });
  for (std::size_t i = 0; i < scored.size(); ++i) objects[i] = scored[i].second;
  return scored.size() > 1 && std::abs(scored[0].first - scored[1].first) <= tolerance(rank);
}

}  // namespace

Referents resolve_among(const BeliefContext& b, const Phrase& phrase,
                        std::vector<SchemaId> objects) {
  Referents out;
  out.tied = order(b, objects, phrase.rank, std::nullopt);
  out.fit = objects;
  if (!out.tied && !objects.empty()) out.referent = objects.front();
  return out;
}

void left_to_right(const BeliefContext& b, std::vector<SchemaId>& objects) {
  std::stable_sort(objects.begin(), objects.end(), [&](SchemaId x, SchemaId y) {
    return at(b, x).value_or(Vector2d::Zero()).y() > at(b, y).value_or(Vector2d::Zero()).y();
  });
}

Referents resolve(const BeliefContext& b, const Phrase& phrase, bool settle,
                  std::span<const SchemaId> excluded) {
  Referents out;
  out.fit = fitting(b, phrase.tokens, settle);
  // "that is not blue": none confirmed so
  std::vector<SchemaId> unwanted(excluded.begin(), excluded.end());
  for (const DescriptionToken& t : phrase.unless) {
    const std::vector<SchemaId> is = find_every(b, std::vector<DescriptionToken>{t});
    unwanted.insert(unwanted.end(), is.begin(), is.end());
  }
  std::erase_if(out.fit, [&](SchemaId id) {
    return std::find(unwanted.begin(), unwanted.end(), id) != unwanted.end();
  });
  std::optional<Vector2d> from;  // what a "nearest"/"farthest" order is measured from
  if (phrase.landmark) {
    // The landmark; if it could be several ("the circle on the green one"), the one of them
    // that something the phrase fits stands so to.
    const Referents l = resolve(b, *phrase.landmark, settle);
    std::vector<SchemaId> landmarks = l.referent != kNoSchema ? std::vector<SchemaId>{l.referent}
                                      : l.ambiguous           ? l.fit
                                                              : std::vector<SchemaId>{};
    std::vector<std::pair<SchemaId, std::vector<SchemaId>>> placed;
    for (SchemaId landmark : landmarks) {
      const auto where = location_of(b, landmark);
      if (!where) continue;
      std::vector<SchemaId> strict, loose;
      for (SchemaId id : out.fit) {
        if (id == landmark) continue;
        if (related(b, id, phrase.relation, *where, false)) strict.push_back(id);
        if (related(b, id, phrase.relation, *where, true)) loose.push_back(id);
      }
      if (!strict.empty() || !loose.empty())
        placed.emplace_back(landmark, strict.empty() ? loose : strict);
    }
    if (placed.size() != 1) {
      out.no_landmark = placed.empty();
      out.ambiguous = placed.size() > 1;
      if (placed.empty()) out.fit.clear();
      return out;
    }
    out.fit = placed.front().second;
    from = location_of(b, placed.front().first)->head<2>();
  }
  const std::string rank = !phrase.rank.empty() ? phrase.rank
                           : phrase.relation == "far" || phrase.relation == "away_from" ? "far"
                           : phrase.landmark                                            ? "near"
                           : phrase.ordinal > 0                                         ? "left"
                                                : "";  // "the second circle": from the left
  if (!rank.empty()) {
    out.tied = order(b, out.fit, rank, from);
    // Equal in size ("the bigger circle" among five large ones): it cannot tell which is meant.
    const bool by_size = rank == "large" || rank == "small" || rank == "heavy" || rank == "light";
    if (out.tied && by_size && phrase.definite && !phrase.plural && phrase.ordinal == 0) {
      out.ambiguous = true;
      return out;
    }
  } else if (phrase.plural || !phrase.definite) {
    left_to_right(b, out.fit);
  }
  if (phrase.plural) {
    if (phrase.count > 0 && out.fit.size() > phrase.count) out.fit.resize(phrase.count);
    return out;
  }
  if (phrase.ordinal > 0) {  // "the second circle from the left": the second of that order
    if (out.fit.size() < phrase.ordinal) return {{}, kNoSchema, false, false, false};
    out.fit.erase(out.fit.begin(),
                  out.fit.begin() + static_cast<std::ptrdiff_t>(phrase.ordinal - 1));
    out.tied = false;
  }
  if (out.fit.empty()) return out;
  if (phrase.definite && rank.empty() && out.fit.size() > 1) {
    out.ambiguous = true;
    return out;
  }
  out.referent = out.fit.front();
  return out;
}

}  // namespace osm::behaviors
