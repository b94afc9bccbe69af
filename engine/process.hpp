// thesis §3.2: a behavior process — an instance of a behavior class with bindings from its
// slots to schemas, a state, a priority score in [0, 1] and an owner. The scheduler's hot fields
// (what it reads for every process every tick) come first.
#pragma once
#include <coroutine>
#include <string>
#include <vector>

#include "engine/ids.hpp"
#include "engine/outcome.hpp"
#include "engine/time.hpp"

namespace osm {

class Engine;
struct BehaviorClass;

// thesis §3.2.1: instantiated (constructed, competing for resources), active (its behavior
// function is running), suspended (it lost a resource and waits to win it back), finished.
enum class ProcessState : std::uint8_t { Instantiated, Active, Suspended, Finished };

const char* to_string(ProcessState s);

// A type-erased predicate a process waits on (the `until` awaitable). It lives in the waiting
// coroutine's frame, so waiting allocates nothing.
struct WaitPredicate {
  bool (*test)(void*) = nullptr;
  void* object = nullptr;
  explicit operator bool() const { return test != nullptr; }
  bool operator()() const { return test(object); }
};

struct Process {
  // Hot: read by the scheduler every tick.
  std::coroutine_handle<> resume_at;  // innermost suspended coroutine of this process
  Tick wake_at = 0;                   // not resumed before this tick (the `delay` awaitable)
  WaitPredicate wait;                 // not resumed until this holds (the `until` awaitable)
  ProcessState state = ProcessState::Instantiated;
  bool root_done = false;         // the behavior function returned (set by its final suspend)
  bool cancel_requested = false;  // self-cancellation, applied when it next suspends
  bool holds_resources = false;   // won every resource it needs at the last arbitration

  // Identity and bindings.
  Engine* engine = nullptr;
  ProcessId id = kNoProcess;
  ClassId class_id = 0;
  const BehaviorClass* cls = nullptr;
  std::vector<SchemaId> bindings;  // one per binding slot of the class; kNoSchema if unbound
  ProcessId owner = kNoProcess;
  double priority = 0.0;

  // Lifetime.
  std::coroutine_handle<> root;  // the behavior function's frame, once active
  Tick created_at = 0;
  Tick activated_at = -1;
  Completion returned;  // what the behavior function returned or threw
  Outcome outcome;      // valid once finished
  std::string cancel_reason;
  std::vector<ProcessId> owned;

  bool runs() const { return state == ProcessState::Active; }
  bool finished() const { return state == ProcessState::Finished; }
  bool is_bound_to(SchemaId s) const;
};

}  // namespace osm
