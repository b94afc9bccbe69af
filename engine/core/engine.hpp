// thesis §3.2, §3.3: the engine — the flat set of behavior processes (perspective 1) resumed by
// a deterministic tick scheduler, the resources they compete for, and the belief context they
// read and write (perspective 2). One tick (tick() below):
//
//   1. admit the processes created since the last tick (a process created during tick t first
//      runs at t+1); those that need no resources become active at once
//   2. Body::sense — the sensor snapshot for this tick
//   2b. PriorityFlow::assign_priorities — the planning perspective recomputes every priority from
//      the motivations down the plan hierarchies (planning.hpp)
//   3. arbitrate resources by priority (resources.hpp); winners become active, losers are
//      suspended or fail as their class says
//   4. resume every runnable process once, in process-id order
//   5. Body::actuate — send this tick's commands
//   6. reclaim finished processes
//
// Without a priority flow, priorities are whatever set_priority last said. Nothing here reads a
// wall clock, an unordered container or a random device: the same calls give the same trace, byte
// for byte.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/base/errors.hpp"
#include "engine/base/ids.hpp"
#include "engine/base/time.hpp"
#include "engine/belief/belief_context.hpp"
#include "engine/core/behavior_class.hpp"
#include "engine/core/body.hpp"
#include "engine/core/parameters.hpp"
#include "engine/core/process.hpp"
#include "engine/core/process_ref.hpp"
#include "engine/core/resources.hpp"
#include "engine/trace/trace.hpp"

namespace osm {

// Thrown when a process writes to a history it may not write to (thesis §3.3.1).
class PermissionError : public LogicError {
 public:
  using LogicError::LogicError;
};

// The tick's priority stage (thesis §3.4.2–3.4.3): one object recomputes the priority of every
// process it supports, after the sensor snapshot and before arbitration.
class PriorityFlow {
 public:
  virtual ~PriorityFlow() = default;
  virtual void assign_priorities() = 0;
};

// Told of each process's turn in the resume stage, before and after it (a profiler's hook: the
// engine reads no clock, and nothing in the tick depends on the observer).
class ResumeObserver {
 public:
  virtual ~ResumeObserver() = default;
  virtual void before(const Process& process) = 0;
  virtual void after(const Process& process) = 0;
};

struct EngineConfig {
  SimTime tick_period = milliseconds(10);
  double holder_bonus = 0.05;  // thesis §3.4.2: against dithering between equal priorities
};

// thesis §3.2.3: a potential behavior process B = (f, M) — a class and a binding of its slots.
struct PotentialProcess {
  ClassId cls = 0;
  std::vector<SchemaId> bindings;
};

class Engine {
 public:
  explicit Engine(EngineConfig config = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // --- behavior classes and resources
  const BehaviorClass& define(BehaviorClass cls) {
    return classes_.add(std::move(cls), resources_);
  }
  const BehaviorRegistry& classes() const { return classes_; }
  const ResourceTable& resources() const { return resources_; }
  ProcessId holder(std::string_view resource) const;

  // --- processes
  // Instantiates a process of a registered class (a LogicError for an unknown class or
  // a wrong number of bindings). It joins the scheduler at the next tick.
  ProcessId instantiate(std::string_view class_name, std::vector<SchemaId> bindings = {},
                        double priority = 0.0, ProcessId owner = kNoProcess);
  void set_priority(ProcessId id, double priority);
  // Ends a process with a failure outcome: at once if it is suspended, when it next suspends if
  // it is the one running. Its frame is destroyed (RAII cleanup innermost first) and the
  // processes it owns are cancelled too. `why` is its failure; words are a Cancelled one.
  void cancel(ProcessId id, Failure why);
  void cancel(ProcessId id, std::string words = "cancelled");
  void rebind(ProcessId id, std::size_t slot, SchemaId schema);
  // Reclaims a finished process that an owner kept to read its outcome.
  void release(ProcessId id);
  const Process* process(ProcessId id) const;
  std::size_t live_processes() const { return table_.size(); }
  // Whether a process of the class is active now (scenario triggers, reports).
  bool has_active(std::string_view class_name) const;
  ProcessId running() const { return current_ ? current_->id : kNoProcess; }
  std::vector<PotentialProcess> potential_processes(ClassId cls) const;

  // --- schemas (thesis §3.3)
  // Creates a schema with its coordination process (a class of kind Coordination with one slot,
  // permanently bound to the new schema). `requester` is traced.
  SchemaId create_schema(SchemaType type, std::string label, std::string_view coordination_class,
                         ProcessId requester = kNoProcess);
  // Its coordination process and every process bound to it are cancelled, failing with `why`
  // (words: a Cancelled failure; default "schema N deleted").
  void delete_schema(SchemaId id, const Failure& why);
  void delete_schema(SchemaId id, std::string words = {});
  // `absorbed` disappears into `kept`: its processes are rebound to `kept`, its history merged,
  // its coordination process cancelled.
  void merge_schemas(SchemaId kept, SchemaId absorbed);
  // thesis §3.5.1, Figure 3-7: the reference schema `reference` has found `referent` (an object
  // schema): every process bound to it but its reference process is rebound to the referent,
  // and the reference schema is gone (its history with it). The reference process, now
  // unbound, ends by itself.
  void resolve_reference(SchemaId reference, SchemaId referent);
  const BeliefContext& belief() const { return belief_; }

  // --- history writes, permission-checked (see ProcessRef::write)
  void write(ProcessId writer, SchemaId schema, std::string_view field, Value value,
             std::optional<double> confidence = std::nullopt);
  void write_own(ProcessId writer, std::string_view field, Value value,
                 std::optional<double> confidence = std::nullopt);

  // --- time
  void tick();
  Tick now() const { return now_; }
  SimTime tick_period() const { return config_.tick_period; }
  SimTime sim_time() const { return now_ * config_.tick_period; }

  // The body must outlive the engine: processes destroyed with it (cancelled at teardown) may
  // still stop a motion on the way out.
  void attach(Body* body) { body_ = body; }
  void attach(PriorityFlow* flow) { flow_ = flow; }
  void observe(ResumeObserver* observer) { observer_ = observer; }
  // Keeps what the processes share (a behavior library's state, behaviors/trisk.hpp) until
  // after their frames are destroyed, so it outlives them whatever order its owners go in.
  void keep(std::shared_ptr<const void> shared) { kept_.push_back(std::move(shared)); }

  // Named thresholds of reactive processes (thesis §3.4.7); set_parameter traces the change,
  // and a nullopt value restores the default (erases it).
  const ParameterTable& parameters() const { return parameters_; }
  void set_parameter(std::string_view name, std::optional<double> value);
  // The same through its handle (parameters.hpp); a flag is set as 1 or 0.
  template <class T>
  void set_parameter(Parameter<T> p, std::optional<std::type_identity_t<T>> value) {
    set_parameter(p.name,
                  value ? std::optional<double>(static_cast<double>(*value)) : std::nullopt);
  }
  Trace& trace() { return trace_; }
  const Trace& trace() const { return trace_; }

 private:
  Process* find(ProcessId id);
  Process& checked(ProcessId id, const char* what);
  void admit_pending();
  void arbitrate();
  void resume_runnable();
  void resume(RunState& r);
  void reclaim();
  void activate(Process& p);
  void complete(Process& p);
  enum class Ending { Returned, Failed, Cancelled };
  void finish(Process& p, Outcome outcome, Ending ending);
  // Every process bound to `from` but its coordinator is bound to `to` instead; the coordinator
  // is left bound to nothing, and cancelled with `coordinator_reason` unless that is empty.
  void move_bindings(Schema& from, Schema& to, const std::string& coordinator_reason);
  void record_outcome(const Process& p);
  void append_attribute(InteractionHistory& h, SchemaId schema, ProcessId writer,
                        std::string_view field, Value value, std::optional<double> confidence);

  EngineConfig config_;
  BehaviorRegistry classes_;
  ResourceTable resources_;
  Arbiter arbiter_;
  BeliefContext belief_;
  Trace trace_;
  std::vector<std::shared_ptr<const void>> kept_;  // released after every frame (~Engine)
  Body* body_ = nullptr;
  PriorityFlow* flow_ = nullptr;
  ResumeObserver* observer_ = nullptr;
  ParameterTable parameters_;

  Tick now_ = 0;
  ProcessId next_process_ = 1;
  std::map<ProcessId, std::unique_ptr<Process>> table_;  // every process not yet reclaimed
  std::vector<Process*> pending_;                        // created since the last tick
  std::vector<RunState*> run_list_;                      // admitted, in id order
  std::vector<Process*> contenders_;                     // admitted and needing resources
  std::vector<Process*> finished_;                       // finished, awaiting reclamation
  std::vector<ProcessId> reclaim_buffer_;
  Process* current_ = nullptr;  // the process being resumed
};

}  // namespace osm
