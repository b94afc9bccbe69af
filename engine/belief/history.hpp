// thesis §3.3.1 "Interaction Histories", "Attributes and Outcomes": a log of what processes
// observed (attributes: field = value, with tick, source process and optional confidence) and of
// how behaviors ended (outcomes: class, bindings, success, elapsed ticks). Queries answer with
// the tick of the data, so a reader can tell stale data from fresh.
//
// Retention (so that hours of running stay in bounded memory): every outcome is kept,
// and of each attribute field its newest `kKeepPerField` values; when a field has twice that
// many, the history is compacted in place (its entries keep their order). No reader looks
// further back than that: the planner and the language read the latest values and the outcomes.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/base/ids.hpp"
#include "engine/base/time.hpp"
#include "engine/base/value.hpp"
#include "engine/belief/field.hpp"

namespace osm {

struct Attribute {
  std::string field;
  Value value;
  std::optional<double> confidence;
};

struct OutcomeRecord {
  ClassId cls = 0;
  std::vector<SchemaId> bindings;
  bool success = false;
  std::string reason;  // why it failed; empty on success
  Tick elapsed = 0;    // ticks from activation to the end
};

struct HistoryEntry {
  Tick tick = 0;
  ProcessId source = kNoProcess;
  std::variant<Attribute, OutcomeRecord> data;

  const Attribute* attribute() const { return std::get_if<Attribute>(&data); }
  const OutcomeRecord* outcome() const { return std::get_if<OutcomeRecord>(&data); }
};

class InteractionHistory {
 public:
  static constexpr std::size_t kKeepPerField = 128;

  void append(HistoryEntry entry);

  // Merges another history in (schema merging): entries are interleaved by tick, those of
  // equal tick keeping this history's first. Nothing is dropped.
  void absorb(const InteractionHistory& other);

  const std::vector<HistoryEntry>& entries() const { return entries_; }
  std::size_t size() const { return entries_.size(); }

  // The most recent value written to `field` (the entry carries its tick and source).
  const HistoryEntry* latest(std::string_view field) const;
  template <FieldValue T>
  const HistoryEntry* latest(Field<T> field) const {
    return latest(field.name);
  }
  // The most recent value of `field` if it is of the field's type, else nullptr.
  template <FieldValue T>
  const T* value(Field<T> field) const;
  // Whether a flag's most recent value is true (false when it has none).
  bool is_true(Field<bool> field) const {
    const bool* b = value(field);
    return b && *b;
  }
  // Every value of `field` written at or after `tick` and still kept, oldest first.
  std::vector<const HistoryEntry*> since(std::string_view field, Tick tick) const;
  template <FieldValue T>
  std::vector<const HistoryEntry*> since(Field<T> field, Tick tick) const {
    return since(field.name, tick);
  }
  // Every entry written by `source`, oldest first.
  std::vector<const HistoryEntry*> by_source(ProcessId source) const;
  // Every outcome, oldest first.
  std::vector<const HistoryEntry*> outcomes() const;
  // Calls f(field, latest entry) for every attribute field, in field-name order.
  template <class F>
  void for_each_latest(F&& f) const {
    for (const auto& [field, positions] : by_field_) f(field, entries_[positions.back()]);
  }

 private:
  void index(std::size_t position);
  void compact();  // to the newest kKeepPerField values of each field, and every outcome

  std::vector<HistoryEntry> entries_;
  std::vector<bool> keep_;  // compact()'s marks, kept for its capacity
  std::map<std::string, std::vector<std::size_t>, std::less<>> by_field_;
};

// The value entry `e` holds as `field`'s type, or nullptr: no entry, an outcome, or a value of
// another type (a vector field that holds the text "unknown" — a tracker that lost its object —
// reads as no value).
template <FieldValue T>
const T* value_in(const HistoryEntry* e, Field<T> /*field*/) {
  const Attribute* a = e ? e->attribute() : nullptr;
  return a ? std::get_if<T>(&a->value) : nullptr;
}

template <FieldValue T>
const T* InteractionHistory::value(Field<T> field) const {
  return value_in(latest(field.name), field);
}

}  // namespace osm
