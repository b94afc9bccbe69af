// thesis §3.2: a behavior process — an instance of a behavior class with bindings from its
// slots to schemas, a state, a priority score in [0, 1] and an owner.
#pragma once
#include <coroutine>
#include <string>
#include <vector>

#include "engine/base/ids.hpp"
#include "engine/base/time.hpp"
#include "engine/core/frame_pool.hpp"
#include "engine/core/outcome.hpp"

namespace osm {

class Engine;
struct BehaviorClass;
struct Process;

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

// What the scheduler reads for every process every tick, kept apart from the rest of the record
// in 48 bytes drawn from the frame pool, so that these lie densely in memory and a tick over many
// processes touches one such block and one frame each. Coroutine promises point here.
struct RunState {
  std::coroutine_handle<> resume_at;  // innermost suspended coroutine of this process
  Tick wake_at = 0;                   // not resumed before this tick (the `delay` awaitable)
  WaitPredicate wait;                 // not resumed until this holds (the `until` awaitable)
  Process* process = nullptr;
  ProcessState state = ProcessState::Instantiated;
  bool root_done = false;         // the behavior function returned (set by its final suspend)
  bool cancel_requested = false;  // self-cancellation, applied when it next suspends
  bool holds_resources = false;   // won every resource it needs at the last arbitration
};

struct Process {
  Process();
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  RunState* const run;  // hot scheduling state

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
  Tick resumed_at = -1;    // when it last won its resources back after a suspension
  Completion returned;     // what the behavior function returned or threw
  Outcome outcome;         // valid once finished
  Outcome cancelled_with;  // why it was cancelled while it ran, until it next suspends
  std::vector<ProcessId> owned;

  ProcessState state() const { return run->state; }
  bool runs() const { return run->state == ProcessState::Active; }
  bool finished() const { return run->state == ProcessState::Finished; }
  bool is_bound_to(SchemaId s) const;
};

}  // namespace osm
