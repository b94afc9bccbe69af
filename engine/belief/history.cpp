// thesis §3.3.1 — see history.hpp.
#include "engine/belief/history.hpp"

#include <algorithm>
#include <iterator>

namespace osm {

void InteractionHistory::append(HistoryEntry entry) {
  entries_.push_back(std::move(entry));
  index(entries_.size() - 1);
  if (const Attribute* a = entries_.back().attribute()) {
    if (by_field_.find(a->field)->second.size() >= 2 * kKeepPerField) compact();
  }
}

void InteractionHistory::compact() {
  keep_.assign(entries_.size(), false);
  for (const auto& [field, positions] : by_field_) {
    const std::size_t from =
        positions.size() > kKeepPerField ? positions.size() - kKeepPerField : 0;
    for (std::size_t j = from; j < positions.size(); ++j) keep_[positions[j]] = true;
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (!keep_[i] && !entries_[i].outcome()) continue;
    if (kept != i) entries_[kept] = std::move(entries_[i]);
    ++kept;
  }
  entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(kept), entries_.end());
  for (auto& [field, positions] : by_field_) positions.clear();
  for (std::size_t i = 0; i < entries_.size(); ++i) index(i);
}

void InteractionHistory::index(std::size_t position) {
  if (const Attribute* a = entries_[position].attribute()) {
    auto it = by_field_.find(a->field);
    if (it == by_field_.end()) it = by_field_.emplace(a->field, std::vector<std::size_t>{}).first;
    it->second.push_back(position);
  }
}

void InteractionHistory::absorb(const InteractionHistory& other) {
  std::vector<HistoryEntry> merged;
  merged.reserve(entries_.size() + other.entries_.size());
  std::merge(std::make_move_iterator(entries_.begin()), std::make_move_iterator(entries_.end()),
             other.entries_.begin(), other.entries_.end(), std::back_inserter(merged),
             [](const HistoryEntry& a, const HistoryEntry& b) { return a.tick < b.tick; });
  entries_ = std::move(merged);
  by_field_.clear();
  for (std::size_t i = 0; i < entries_.size(); ++i) index(i);
}

const HistoryEntry* InteractionHistory::latest(std::string_view field) const {
  auto it = by_field_.find(field);
  if (it == by_field_.end() || it->second.empty()) return nullptr;
  return &entries_[it->second.back()];
}

std::vector<const HistoryEntry*> InteractionHistory::since(std::string_view field,
                                                           Tick tick) const {
  std::vector<const HistoryEntry*> out;
  auto it = by_field_.find(field);
  if (it == by_field_.end()) return out;
  const std::vector<std::size_t>& positions = it->second;
  auto first = std::partition_point(positions.begin(), positions.end(),
                                    [&](std::size_t p) { return entries_[p].tick < tick; });
  for (; first != positions.end(); ++first) out.push_back(&entries_[*first]);
  return out;
}

std::vector<const HistoryEntry*> InteractionHistory::by_source(ProcessId source) const {
  std::vector<const HistoryEntry*> out;
  for (const HistoryEntry& e : entries_) {
    if (e.source == source) out.push_back(&e);
  }
  return out;
}

std::vector<const HistoryEntry*> InteractionHistory::outcomes() const {
  std::vector<const HistoryEntry*> out;
  for (const HistoryEntry& e : entries_) {
    if (e.outcome()) out.push_back(&e);
  }
  return out;
}

}  // namespace osm
