// thesis §3.4.1 — the three primary motivations; see motivation.hpp.
#include "engine/motivation.hpp"

#include "engine/planning.hpp"

namespace osm {

void CollisionMotivation::examine(Planning& planning) {
  if (active_ != kNoProcess) return;  // one withdrawal at a time
  // Unbound collision detectors write to their own histories (thesis §4.7.1).
  const HistoryEntry* newest = nullptr;
  for (const auto& [pid, history] : planning.engine().belief().unbound_histories()) {
    const HistoryEntry* e = history.latest(field_);
    if (e && e->tick > answered_ && (!newest || e->tick > newest->tick)) newest = e;
  }
  if (newest == nullptr) return;
  answered_ = newest->tick;
  active_ = planning.support(*this, response_, {}, planning.config().scores.collision);
}

void CollisionMotivation::root_ended(Planning&, ProcessId root, bool, const std::string&) {
  if (root == active_) active_ = kNoProcess;
}

void CuriosityMotivation::examine(Planning& planning) {
  if (active_ != kNoProcess) return;
  for (const auto& [id, schema] : planning.engine().belief().schemas()) {
    if (schema.type != SchemaType::Object || explored_.contains(id)) continue;
    target_ = id;
    active_ = planning.support(*this, explore_, {id}, planning.config().scores.curiosity);
    return;
  }
}

void CuriosityMotivation::root_ended(Planning&, ProcessId root, bool, const std::string&) {
  if (root != active_) return;
  explored_.insert(target_);  // explored, whatever the outcome: the history holds what happened
  active_ = kNoProcess;
}

ProcessId SocialMotivation::request(Planning& planning, std::string_view cls,
                                    std::vector<SchemaId> bindings, bool description) {
  const MotivationScores& s = planning.config().scores;
  return planning.support(*this, cls, std::move(bindings),
                          description ? s.social_description : s.social);
}

void SocialMotivation::root_ended(Planning&, ProcessId root, bool achieved,
                                  const std::string& reason) {
  results_.push_back({root, achieved, reason});
}

}  // namespace osm
