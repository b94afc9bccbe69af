// docs/architecture.md "The event stream": every externally visible happening of a run as a type —
// a process's life (thesis §3.2), resources given and taken (§3.2.3), history writes and outcomes
// (§3.3.1), schemas made, merged and resolved (§3.3, §3.5.1), reaction thresholds (§3.4.7), the
// plan hierarchy's changes (§3.4), and what the run around the engine records (a scenario's start,
// events and end; speech heard and said). Observers read the fields; the trace writes each event
// as one JSON Lines record (engine/trace/trace.hpp) through its `fields`, in the order below.
//
// An event's text fields and spans point into the writer's data: they are valid while the event
// is delivered, so an observer that keeps one copies it. Building an event allocates nothing.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "engine/base/ids.hpp"
#include "engine/base/time.hpp"
#include "engine/base/value.hpp"

namespace osm {

// Appends an event's fields to a record as `,"key":value` (JSON; numbers in their shortest
// round-trip form, text always valid UTF-8).
class FieldWriter {
 public:
  explicit FieldWriter(std::string& out) : out_(out) {}
  FieldWriter& num(std::string_view key, std::int64_t v);
  FieldWriter& real(std::string_view key, double v);
  FieldWriter& flag(std::string_view key, bool v);
  FieldWriter& str(std::string_view key, std::string_view v);
  FieldWriter& value(std::string_view key, const Value& v);
  FieldWriter& ids(std::string_view key, std::span<const std::uint32_t> v);
  FieldWriter& hash(std::string_view key, std::uint64_t v);  // 16 hex digits, as a string

 private:
  void key(std::string_view k);
  std::string& out_;
};

// The kinds, as a record names them ("process.created", …).
enum class EventKind {
  ProcessCreated,
  ProcessRebound,
  ProcessActivated,
  ProcessResumed,
  ProcessSuspended,
  ProcessFinished,
  ResourceGranted,
  ResourceLost,
  ResourceReleased,
  HistoryAttribute,
  HistoryOutcome,
  SchemaCreated,
  SchemaDeleted,
  SchemaMerged,
  SchemaResolved,
  ParameterSet,
  PlanSupported,
  PlanAttached,
  PlanDiscarded,
  PlanOvertime,
  PlanUnplannable,
  PlanRootEnded,
  ScenarioStart,
  ScenarioEvent,
  ScenarioEnd,
  SpeechRecognized,
  SpeechOut,
};
std::string_view name(EventKind kind);

namespace events {

struct ProcessCreated {
  static constexpr EventKind kind = EventKind::ProcessCreated;
  ProcessId pid = 0;
  std::string_view cls{};           // its behavior class
  std::string_view process_kind{};  // "action", "sensory", … (thesis §3.2.2)
  std::span<const SchemaId> bind{};
  ProcessId owner = 0;
  double priority = 0;
  void fields(FieldWriter& w) const {
    w.num("pid", pid).str("class", cls).str("kind", process_kind).ids("bind", bind);
    w.num("owner", owner).real("priority", priority);
  }
};

struct ProcessRebound {
  static constexpr EventKind kind = EventKind::ProcessRebound;
  ProcessId pid = 0;
  std::string_view slot{};
  SchemaId from = 0, to = 0;
  void fields(FieldWriter& w) const {
    w.num("pid", pid).str("slot", slot).num("from", from).num("to", to);
  }
};

// A process that only changed state: activated, resumed or suspended.
template <EventKind K>
struct ProcessState {
  static constexpr EventKind kind = K;
  ProcessId pid = 0;
  void fields(FieldWriter& w) const { w.num("pid", pid); }
};
using ProcessActivated = ProcessState<EventKind::ProcessActivated>;
using ProcessResumed = ProcessState<EventKind::ProcessResumed>;
using ProcessSuspended = ProcessState<EventKind::ProcessSuspended>;

struct ProcessFinished {
  static constexpr EventKind kind = EventKind::ProcessFinished;
  ProcessId pid = 0;
  bool ok = false;
  std::string_view reason{};     // written when it failed
  const Value* value = nullptr;  // the result, written when there is one
  void fields(FieldWriter& w) const {
    w.num("pid", pid).flag("ok", ok);
    if (!ok) w.str("reason", reason);
    if (value != nullptr && has_value(*value)) w.value("value", *value);
  }
};

// A resource given to a process, taken from it, or given back.
template <EventKind K>
struct ResourceChange {
  static constexpr EventKind kind = K;
  std::string_view res{};
  ProcessId pid = 0;
  void fields(FieldWriter& w) const { w.str("res", res).num("pid", pid); }
};
using ResourceGranted = ResourceChange<EventKind::ResourceGranted>;
using ResourceLost = ResourceChange<EventKind::ResourceLost>;
using ResourceReleased = ResourceChange<EventKind::ResourceReleased>;

// An attribute written to a schema's history, or (schema 0) to the writing process's own.
struct HistoryAttribute {
  static constexpr EventKind kind = EventKind::HistoryAttribute;
  SchemaId schema = 0;
  std::string_view field{};
  const Value* value = nullptr;
  ProcessId src = 0;
  std::optional<double> conf{};
  void fields(FieldWriter& w) const {
    if (schema != 0) {
      w.num("schema", schema);
    } else {
      w.num("process", src);
    }
    w.str("field", field).value("value", *value).num("src", src);
    if (conf) w.real("conf", *conf);
  }
};

struct HistoryOutcome {
  static constexpr EventKind kind = EventKind::HistoryOutcome;
  std::string_view cls{};
  ProcessId pid = 0;
  std::span<const SchemaId> bind{};
  bool ok = false;
  std::string_view reason{};  // written when it failed
  Tick elapsed = 0;
  void fields(FieldWriter& w) const {
    w.str("class", cls).num("pid", pid).ids("bind", bind).flag("ok", ok);
    if (!ok) w.str("reason", reason);
    w.num("elapsed", elapsed);
  }
};

struct SchemaCreated {
  static constexpr EventKind kind = EventKind::SchemaCreated;
  SchemaId schema = 0;
  std::string_view type{};  // "object", "location", "body", "reference"
  std::string_view label{};
  ProcessId by = 0;
  void fields(FieldWriter& w) const {
    w.num("schema", schema).str("type", type).str("label", label).num("by", by);
  }
};

struct SchemaDeleted {
  static constexpr EventKind kind = EventKind::SchemaDeleted;
  SchemaId schema = 0;
  void fields(FieldWriter& w) const { w.num("schema", schema); }
};

struct SchemaMerged {
  static constexpr EventKind kind = EventKind::SchemaMerged;
  SchemaId kept = 0, absorbed = 0;
  void fields(FieldWriter& w) const { w.num("kept", kept).num("absorbed", absorbed); }
};

struct SchemaResolved {
  static constexpr EventKind kind = EventKind::SchemaResolved;
  SchemaId reference = 0, referent = 0;
  void fields(FieldWriter& w) const { w.num("reference", reference).num("referent", referent); }
};

// A reaction threshold set, or (no value) back to its default.
struct ParameterSet {
  static constexpr EventKind kind = EventKind::ParameterSet;
  std::string_view name{};
  std::optional<double> value{};
  void fields(FieldWriter& w) const {
    w.str("name", name);
    if (value) {
      w.real("value", *value);
    } else {
      w.str("value", "default");
    }
  }
};

struct PlanSupported {
  static constexpr EventKind kind = EventKind::PlanSupported;
  ProcessId pid = 0;
  std::string_view motivation{};
  double score = 0;
  void fields(FieldWriter& w) const {
    w.num("pid", pid).str("motivation", motivation).real("score", score);
  }
};

struct PlanAttached {
  static constexpr EventKind kind = EventKind::PlanAttached;
  ProcessId condition = 0, pid = 0;
  std::string_view cls{};
  std::span<const SchemaId> bind{};
  double p = 0, t_r = 0, k = 0;  // the prediction: likelihood, success rate, samples (§3.4.4)
  std::string_view why{};
  void fields(FieldWriter& w) const {
    w.num("condition", condition).num("pid", pid).str("class", cls).ids("bind", bind);
    w.real("p", p).real("t_r", t_r).real("k", k).str("why", why);
  }
};

struct PlanDiscarded {
  static constexpr EventKind kind = EventKind::PlanDiscarded;
  ProcessId condition = 0, pid = 0;
  bool ok = false;
  void fields(FieldWriter& w) const {
    w.num("condition", condition).num("pid", pid).flag("ok", ok);
  }
};

struct PlanOvertime {
  static constexpr EventKind kind = EventKind::PlanOvertime;
  ProcessId condition = 0, pid = 0;
  double elapsed_s = 0, predicted_s = 0;
  void fields(FieldWriter& w) const {
    w.num("condition", condition).num("pid", pid).real("elapsed_s", elapsed_s);
    w.real("predicted_s", predicted_s);
  }
};

struct PlanUnplannable {
  static constexpr EventKind kind = EventKind::PlanUnplannable;
  ProcessId condition = 0;
  std::int64_t suggestions = 0;
  void fields(FieldWriter& w) const {
    w.num("condition", condition).num("suggestions", suggestions);
  }
};

struct PlanRootEnded {
  static constexpr EventKind kind = EventKind::PlanRootEnded;
  ProcessId pid = 0;
  std::string_view motivation{};
  bool achieved = false;
  std::string_view reason{};  // written when there is one
  void fields(FieldWriter& w) const {
    w.num("pid", pid).str("motivation", motivation).flag("achieved", achieved);
    if (!reason.empty()) w.str("reason", reason);
  }
};

struct ScenarioStart {
  static constexpr EventKind kind = EventKind::ScenarioStart;
  std::string_view name{};
  std::uint64_t source = 0;  // the scenario file's hash
  std::int64_t seed = 0;
  std::optional<std::uint64_t> after{};  // the hash of the scenario it continues
  std::int64_t outcomes = 0;             // what the robot remembers
  void fields(FieldWriter& w) const {
    w.str("name", name).hash("source", source).num("seed", seed);
    if (after) w.hash("after", *after);
    w.num("outcomes", outcomes);
  }
};

struct ScenarioEvent {
  static constexpr EventKind kind = EventKind::ScenarioEvent;
  std::int64_t line = 0;  // in the scenario file
  std::string_view what{};
  void fields(FieldWriter& w) const { w.num("line", line).str("what", what); }
};

struct ScenarioEnd {
  static constexpr EventKind kind = EventKind::ScenarioEnd;
  std::uint64_t physics = 0;  // the simulated world's state hash
  std::int64_t met = 0, expectations = 0;
  void fields(FieldWriter& w) const {
    w.hash("physics", physics).num("met", met).num("expectations", expectations);
  }
};

struct SpeechRecognized {
  static constexpr EventKind kind = EventKind::SpeechRecognized;
  std::string_view words{};
  void fields(FieldWriter& w) const { w.str("words", words); }
};

struct SpeechOut {
  static constexpr EventKind kind = EventKind::SpeechOut;
  std::string_view text{};
  void fields(FieldWriter& w) const { w.str("text", text); }
};

}  // namespace events

using TraceEvent =
    std::variant<events::ProcessCreated, events::ProcessRebound, events::ProcessActivated,
                 events::ProcessResumed, events::ProcessSuspended, events::ProcessFinished,
                 events::ResourceGranted, events::ResourceLost, events::ResourceReleased,
                 events::HistoryAttribute, events::HistoryOutcome, events::SchemaCreated,
                 events::SchemaDeleted, events::SchemaMerged, events::SchemaResolved,
                 events::ParameterSet, events::PlanSupported, events::PlanAttached,
                 events::PlanDiscarded, events::PlanOvertime, events::PlanUnplannable,
                 events::PlanRootEnded, events::ScenarioStart, events::ScenarioEvent,
                 events::ScenarioEnd, events::SpeechRecognized, events::SpeechOut>;

inline EventKind kind_of(const TraceEvent& e) {
  return std::visit([](const auto& ev) { return ev.kind; }, e);
}

// An event as delivered: its tick, the event, and the record the trace wrote for it (with its
// newline) — for those whose job is the trace's bytes (digests, replay).
struct Traced {
  Tick tick = 0;
  const TraceEvent& event;
  std::string_view record{};
};

// The fields after the tick and the kind as the record writes them: `"pid":7,"ok":false`.
std::string fields_text(const TraceEvent& e);

}  // namespace osm
