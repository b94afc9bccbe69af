// thesis §3.2.3, §3.4.2 — see resources.hpp.
#include "engine/core/resources.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/base/errors.hpp"
#include "engine/core/behavior_class.hpp"
#include "engine/core/process.hpp"

namespace osm {

ResourceId ResourceTable::intern(std::string_view name) {
  auto it = ids_.find(name);
  if (it != ids_.end()) return it->second;
  if (names_.size() >= 0xffff) throw LogicError("too many resources");
  const auto id = static_cast<ResourceId>(names_.size());
  names_.emplace_back(name);
  ids_.emplace(std::string(name), id);
  return id;
}

std::span<const Arbiter::Change> Arbiter::arbitrate(std::span<Process* const> contenders,
                                                    std::size_t resource_count) {
  bids_.clear();
  bids_.reserve(contenders.size());  // once per new peak of contenders, never per tick
  changes_.reserve(contenders.size());
  for (Process* p : contenders) {
    if (p->finished()) continue;
    if (p->priority <= 0.0) continue;
    bids_.push_back({p->priority + (p->run->holds_resources ? holder_bonus_ : 0.0), p->id, p});
  }
  std::sort(bids_.begin(), bids_.end(), [](const Bid& a, const Bid& b) {
    return a.priority != b.priority ? a.priority > b.priority : a.id < b.id;
  });

  holders_.assign(resource_count, kNoProcess);
  for (const Bid& bid : bids_) {
    const std::vector<ResourceId>& needs = bid.process->cls->needs;
    const bool free = std::all_of(needs.begin(), needs.end(),
                                  [&](ResourceId r) { return holders_[r] == kNoProcess; });
    if (!free) continue;
    for (ResourceId r : needs) holders_[r] = bid.id;
  }

  changes_.clear();
  for (Process* p : contenders) {
    if (p->finished()) continue;
    const ResourceId first = p->cls->needs.front();
    const bool holds = holders_[first] == p->id;
    if (holds != p->run->holds_resources) changes_.push_back({p, holds});
    p->run->holds_resources = holds;
  }
  return changes_;
}

void Arbiter::release(const Process& p) {
  for (ResourceId r : p.cls->needs) {
    if (r < holders_.size() && holders_[r] == p.id) holders_[r] = kNoProcess;
  }
}

}  // namespace osm
