// thesis §3.4.1 — the three primary motivations; see motivation.hpp.
#include "engine/planning/motivation.hpp"

#include "engine/planning/planning.hpp"

#include <algorithm>

namespace osm {

// The newest `field` entry of any unbound process's history (thesis §4.7.1: the collision
// detectors write to their own).
static const HistoryEntry* newest_entry(Planning& planning, const std::string& field) {
  const HistoryEntry* newest = nullptr;
  for (const auto& [pid, history] : planning.engine().belief().unbound_histories()) {
    const HistoryEntry* e = history.latest(field);
    if (e && (!newest || e->tick > newest->tick)) newest = e;
  }
  return newest;
}

void CollisionMotivation::examine(Planning& planning) {
  if (active_ != kNoProcess) return;  // one withdrawal at a time
  const HistoryEntry* newest = newest_entry(planning, field_);
  if (newest == nullptr || newest->tick <= answered_) return;
  answered_ = newest->tick;
  active_ = planning.support(*this, response_, {}, planning.config().scores.collision);
}

void CollisionMotivation::root_ended(Planning& planning, ProcessId root, bool, const Failure&) {
  if (root != active_) return;
  active_ = kNoProcess;
  // What the withdrawal itself bumped into on its way out is answered by it.
  if (const HistoryEntry* newest = newest_entry(planning, field_)) {
    answered_ = std::max(answered_, newest->tick);
  }
}

void CuriosityMotivation::examine(Planning& planning) {
  if (!take_.empty() && taking_ == kNoProcess) {
    const HistoryEntry* offer = newest_entry(planning, offered_);
    if (offer && offer->tick > offer_answered_) {
      offer_answered_ = offer->tick;
      if (planning.roots().empty()) {  // idle: nothing else is being done
        taking_ = planning.support(*this, take_, {}, planning.config().scores.curiosity);
        return;
      }
    }
  }
  if (active_ != kNoProcess || taking_ != kNoProcess) return;
  for (const auto& [id, schema] : planning.engine().belief().schemas()) {
    if (schema.type != SchemaType::Object || explored_.contains(id)) continue;
    target_ = id;
    active_ = planning.support(*this, explore_, {id}, planning.config().scores.curiosity);
    return;
  }
}

void CuriosityMotivation::root_ended(Planning&, ProcessId root, bool, const Failure&) {
  if (root == taking_) taking_ = kNoProcess;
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

void SocialMotivation::root_ended(Planning&, ProcessId root, bool achieved, const Failure& why) {
  results_.push_back({root, achieved, why});
}

}  // namespace osm
