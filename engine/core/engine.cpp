// thesis §3.2, §3.3 — the engine and its tick; see engine.hpp.
#include "engine/core/engine.hpp"

#include <algorithm>
#include <exception>
#include <new>

#include "engine/core/awaitables.hpp"

namespace osm {

const char* to_string(ProcessState s) {
  switch (s) {
    case ProcessState::Instantiated: return "instantiated";
    case ProcessState::Active: return "active";
    case ProcessState::Suspended: return "suspended";
    case ProcessState::Finished: return "finished";
  }
  return "?";
}

Process::Process() : run(new (frame_pool::allocate(sizeof(RunState))) RunState{}) {
  run->process = this;
}

Process::~Process() {
  run->~RunState();
  frame_pool::release(run, sizeof(RunState));
}

bool Process::is_bound_to(SchemaId s) const {
  return s != kNoSchema && std::find(bindings.begin(), bindings.end(), s) != bindings.end();
}

Tick detail::wake_tick_after(const Process& process, SimTime delay) {
  const SimTime period = process.engine->tick_period();
  const Tick ticks = delay <= 0 ? 1 : (delay + period - 1) / period;
  return process.engine->now() + std::max<Tick>(ticks, 1);
}

Engine::Engine(EngineConfig config) : config_(config), arbiter_(config.holder_bonus) {}

Engine::~Engine() {
  // Destroy every frame, newest process first, while the rest of the engine is still intact
  // (RAII cleanup in a behavior may still read the belief context).
  for (auto it = table_.rbegin(); it != table_.rend(); ++it) {
    Process& p = *it->second;
    if (p.root) std::exchange(p.root, {}).destroy();
  }
}

Process* Engine::find(ProcessId id) {
  auto it = table_.find(id);
  return it == table_.end() ? nullptr : it->second.get();
}

const Process* Engine::process(ProcessId id) const {
  auto it = table_.find(id);
  return it == table_.end() ? nullptr : it->second.get();
}

Process& Engine::checked(ProcessId id, const char* what) {
  Process* p = find(id);
  if (p == nullptr) {
    throw LogicError(std::string(what) + ": no process " + std::to_string(id));
  }
  return *p;
}

bool Engine::has_active(std::string_view class_name) const {
  for (const auto& [id, p] : table_) {
    if (p->runs() && p->cls->name == class_name) return true;
  }
  return false;
}

ProcessId Engine::holder(std::string_view resource) const {
  for (std::size_t r = 0; r < resources_.size(); ++r) {
    if (resources_.name(static_cast<ResourceId>(r)) == resource) {
      return arbiter_.holder(static_cast<ResourceId>(r));
    }
  }
  return kNoProcess;
}

// ---------------------------------------------------------------- processes

ProcessId Engine::instantiate(std::string_view class_name, std::vector<SchemaId> bindings,
                              double priority, ProcessId owner) {
  const BehaviorClass* cls = classes_.find(class_name);
  if (cls == nullptr) {
    throw LogicError("unknown behavior class '" + std::string(class_name) + "'");
  }
  if (bindings.size() != cls->slots.size()) {
    throw LogicError("behavior class '" + cls->name + "' has " + std::to_string(cls->slots.size()) +
                     " binding slots, given " + std::to_string(bindings.size()));
  }
  for (std::size_t i = 0; i < bindings.size(); ++i) {
    if (bindings[i] == kNoSchema) continue;
    const Schema* s = belief_.schema(bindings[i]);
    if (s == nullptr) {
      throw LogicError("binding slot '" + cls->slots[i].name + "' of '" + cls->name +
                       "': no schema " + std::to_string(bindings[i]));
    }
    // A reference stands in for an object (thesis §3.5.1).
    const bool stands_in =
        s->type == SchemaType::Reference && cls->slots[i].type == SchemaType::Object;
    if (cls->slots[i].type && *cls->slots[i].type != s->type && !stands_in) {
      throw LogicError("binding slot '" + cls->slots[i].name + "' of '" + cls->name + "' takes " +
                       (*cls->slots[i].type == SchemaType::Object ? "an " : "a ") +
                       to_string(*cls->slots[i].type) + " schema");
    }
  }
  Process* owner_process = owner == kNoProcess ? nullptr : &checked(owner, "owner");

  auto record = std::make_unique<Process>();
  Process& p = *record;
  p.engine = this;
  p.id = next_process_++;
  p.class_id = cls->id;
  p.cls = cls;
  p.bindings = std::move(bindings);
  p.owner = owner;
  p.priority = std::clamp(priority, 0.0, 1.0);
  p.created_at = now_;
  table_.emplace(p.id, std::move(record));
  pending_.push_back(&p);
  if (owner_process) owner_process->owned.push_back(p.id);
  for (SchemaId s : p.bindings) {
    if (s != kNoSchema) belief_.schema(s)->processes.insert(p.id);
  }

  trace_.emit(now_, events::ProcessCreated{.pid = p.id,
                                           .cls = cls->name,
                                           .process_kind = to_string(cls->kind),
                                           .bind = p.bindings,
                                           .owner = owner,
                                           .priority = p.priority});
  return p.id;
}

void Engine::set_priority(ProcessId id, double priority) {
  checked(id, "set_priority").priority = std::clamp(priority, 0.0, 1.0);
}

void Engine::cancel(ProcessId id, Failure why) {
  Process& p = checked(id, "cancel");
  finish(p, Outcome::failure(std::move(why)), Ending::Cancelled);
}

void Engine::cancel(ProcessId id, std::string words) {
  cancel(id, Failure::cancelled(std::move(words)));
}

void Engine::rebind(ProcessId id, std::size_t slot, SchemaId schema) {
  Process& p = checked(id, "rebind");
  if (slot >= p.bindings.size()) throw LogicError("rebind: no such binding slot");
  if (p.cls->kind == ProcessKind::Coordination) {
    throw LogicError("rebind: a coordination process is bound to its schema for life");
  }
  if (schema != kNoSchema && belief_.schema(schema) == nullptr) {
    throw LogicError("rebind: no schema " + std::to_string(schema));
  }
  const SchemaId old = p.bindings[slot];
  p.bindings[slot] = schema;
  if (Schema* s = belief_.schema(old); s && !p.is_bound_to(old)) s->processes.erase(id);
  if (Schema* s = belief_.schema(schema)) s->processes.insert(id);
  trace_.emit(now_, events::ProcessRebound{
                        .pid = id, .slot = p.cls->slots[slot].name, .from = old, .to = schema});
}

void Engine::release(ProcessId id) {
  Process& p = checked(id, "release");
  if (!p.finished()) throw LogicError("release: process is still running");
  if (std::find(finished_.begin(), finished_.end(), &p) == finished_.end()) {
    finished_.push_back(&p);
  }
  if (Process* owner = find(p.owner)) std::erase(owner->owned, id);
  p.owner = kNoProcess;  // reclaimed at the end of this tick whatever its owner does
}

std::vector<PotentialProcess> Engine::potential_processes(ClassId cls_id) const {
  const BehaviorClass& cls = classes_.at(cls_id);
  std::vector<PotentialProcess> out;
  std::vector<SchemaId> partial;
  // Every assignment of distinct schemas of the accepted types to the slots, in id order.
  auto extend = [&](auto&& self, std::size_t slot) -> void {
    if (slot == cls.slots.size()) {
      out.push_back({cls_id, partial});
      return;
    }
    for (const auto& [id, schema] : belief_.schemas()) {
      if (cls.slots[slot].type && *cls.slots[slot].type != schema.type) continue;
      if (std::find(partial.begin(), partial.end(), id) != partial.end()) continue;
      partial.push_back(id);
      self(self, slot + 1);
      partial.pop_back();
    }
  };
  extend(extend, 0);
  return out;
}

// ---------------------------------------------------------------- the tick

void Engine::tick() {
  admit_pending();
  if (body_) body_->sense(now_);
  if (flow_) flow_->assign_priorities();
  arbitrate();
  resume_runnable();
  if (body_) body_->actuate(now_);
  reclaim();
  ++now_;
}

void Engine::admit_pending() {
  // Ids are handed out in increasing order, so appending keeps both lists in id order.
  for (Process* p : pending_) {
    if (p->finished()) continue;  // cancelled before it ever ran
    run_list_.push_back(p->run);
    if (p->cls->needs.empty()) {
      activate(*p);
    } else {
      contenders_.push_back(p);
    }
  }
  pending_.clear();
}

void Engine::activate(Process& p) {
  const bool first = p.run->state == ProcessState::Instantiated;
  p.run->state = ProcessState::Active;
  if (!first) {
    p.resumed_at = now_;
    trace_.emit(now_, events::ProcessResumed{.pid = p.id});
    return;
  }
  p.activated_at = now_;
  trace_.emit(now_, events::ProcessActivated{.pid = p.id});
  try {
    Behavior::Handle root = p.cls->function(ProcessRef(*this, p.id)).release(p, p.returned);
    p.root = root;
    p.run->resume_at = root;
  } catch (const std::exception& e) {
    finish(p, Outcome::failure(Failure::exception(e.what())), Ending::Failed);
  }
}

void Engine::arbitrate() {
  for (const Arbiter::Change& change : arbiter_.arbitrate(contenders_, resources_.size())) {
    Process& p = *change.process;
    for (ResourceId r : p.cls->needs) {
      if (change.gained) {
        trace_.emit(now_, events::ResourceGranted{.res = resources_.name(r), .pid = p.id});
      } else {
        trace_.emit(now_, events::ResourceLost{.res = resources_.name(r), .pid = p.id});
      }
    }
    if (change.gained) {
      activate(p);
    } else if (p.cls->on_resource_loss == OnResourceLoss::Fail &&
               p.run->state == ProcessState::Active) {
      finish(p, Outcome::failure(Failure::lost_resource(resources_.name(p.cls->needs.front()))),
             Ending::Failed);
    } else if (p.run->state == ProcessState::Active) {
      p.run->state = ProcessState::Suspended;
      trace_.emit(now_, events::ProcessSuspended{.pid = p.id});
    }
  }
}

void Engine::resume_runnable() {
  // Processes created while this runs wait in pending_, so run_list_ does not change size here.
  for (RunState* r : run_list_) {
    if (r->state != ProcessState::Active) continue;
    if (r->wake_at > now_) continue;
    if (observer_) observer_->before(*r->process);
    resume(*r);
    if (observer_) observer_->after(*r->process);  // finished ones live to the tick's end
  }
}

void Engine::resume(RunState& r) {
  Process& p = *r.process;
  current_ = &p;
  if (r.wait) {
    bool ready = false;
    try {
      ready = r.wait();
    } catch (const std::exception& e) {
      current_ = nullptr;
      finish(p, Outcome::failure(Failure::exception(e.what())), Ending::Failed);
      return;
    }
    if (!ready) {
      current_ = nullptr;
      return;
    }
    r.wait = {};
  }
  r.resume_at.resume();
  current_ = nullptr;
  if (r.cancel_requested) {
    finish(p, std::move(p.cancelled_with), Ending::Cancelled);
  } else if (r.root_done) {
    complete(p);
  }
}

void Engine::complete(Process& p) {
  if (!p.returned.error) {
    Outcome returned = std::move(p.returned.outcome);
    finish(p, std::move(returned), Ending::Returned);
    return;
  }
  std::string what = "unknown";
  try {
    std::rethrow_exception(std::exchange(p.returned.error, {}));
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
  }
  finish(p, Outcome::failure(Failure::exception(std::move(what))), Ending::Failed);
}

void Engine::finish(Process& p, Outcome outcome, Ending ending) {
  if (p.finished()) return;
  if (&p == current_) {  // cannot destroy a running frame: defer to its next suspension
    if (!p.run->cancel_requested) {
      p.run->cancel_requested = true;
      p.cancelled_with = std::move(outcome);
    }
    return;
  }
  const bool was_active = p.activated_at >= 0;
  p.run->state = ProcessState::Finished;
  p.outcome = std::move(outcome);
  if (p.run->holds_resources) {
    arbiter_.release(p);
    p.run->holds_resources = false;
    for (ResourceId r : p.cls->needs) {
      trace_.emit(now_, events::ResourceReleased{.res = resources_.name(r), .pid = p.id});
    }
  }
  if (p.root) std::exchange(p.root, {}).destroy();  // RAII cleanup, innermost frame first
  p.run->resume_at = {};
  p.run->wait = {};

  trace_.emit(now_, events::ProcessFinished{.pid = p.id,
                                            .ok = p.outcome.ok(),
                                            .reason = p.outcome.reason(),
                                            .value = &p.outcome.value()});
  if (ending == Ending::Returned && was_active) record_outcome(p);

  for (SchemaId s : p.bindings) {
    if (Schema* schema = belief_.schema(s)) schema->processes.erase(p.id);
  }
  finished_.push_back(&p);
  // The processes it owns end with it; so does its claim on the ones already finished.
  for (ProcessId child : p.owned) {
    if (Process* c = find(child)) {
      if (c->finished()) {
        if (std::find(finished_.begin(), finished_.end(), c) == finished_.end()) {
          finished_.push_back(c);
        }
      } else {
        finish(*c, Outcome::failure(Failure::cancelled("owner finished")), Ending::Cancelled);
      }
    }
  }
}

// thesis §3.3.1: an action's or plan fragment's outcome goes to the history of every schema it
// is bound to, and to the history of its class (the data for §3.4.4's predictions).
void Engine::record_outcome(const Process& p) {
  if (p.cls->kind != ProcessKind::Action && p.cls->kind != ProcessKind::PlanFragment) return;
  HistoryEntry entry{now_, p.id,
                     OutcomeRecord{p.class_id, p.bindings, p.outcome.ok(), p.outcome.reason(),
                                   now_ - p.activated_at}};
  for (SchemaId s : p.bindings) {
    if (Schema* schema = belief_.schema(s)) schema->history.append(entry);
  }
  belief_.class_history(p.class_id).append(entry);
  trace_.emit(now_, events::HistoryOutcome{.cls = p.cls->name,
                                           .pid = p.id,
                                           .bind = p.bindings,
                                           .ok = p.outcome.ok(),
                                           .reason = p.outcome.reason(),
                                           .elapsed = now_ - p.activated_at});
}

void Engine::reclaim() {
  if (finished_.empty()) return;
  std::erase_if(run_list_, [](const RunState* r) { return r->state == ProcessState::Finished; });
  std::erase_if(contenders_, [](const Process* p) { return p->finished(); });
  // A finished process is kept while a live owner may still read its outcome.
  std::vector<ProcessId>& doomed = reclaim_buffer_;
  doomed.clear();
  for (Process* p : finished_) {
    const Process* owner = p->owner == kNoProcess ? nullptr : process(p->owner);
    if (owner == nullptr || owner->finished()) doomed.push_back(p->id);
  }
  finished_.clear();
  std::sort(doomed.begin(), doomed.end());
  doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());
  for (ProcessId id : doomed) {
    Process& p = *table_.at(id);
    if (Process* owner = find(p.owner)) std::erase(owner->owned, id);
    std::erase(pending_, &p);  // created and ended within this tick: never admitted
    table_.erase(id);
  }
}

// ---------------------------------------------------------------- schemas

SchemaId Engine::create_schema(SchemaType type, std::string label,
                               std::string_view coordination_class, ProcessId requester) {
  const BehaviorClass* cls = classes_.find(coordination_class);
  if (cls == nullptr || cls->kind != ProcessKind::Coordination || cls->slots.size() != 1) {
    throw LogicError("'" + std::string(coordination_class) +
                     "' is not a coordination class with one binding slot");
  }
  Schema& s = belief_.add_schema(type, std::move(label), now_);
  const SchemaId id = s.id;
  trace_.emit(now_, events::SchemaCreated{
                        .schema = id, .type = to_string(type), .label = s.label, .by = requester});
  const ProcessId coordinator = instantiate(coordination_class, {id});
  belief_.schema(id)->coordinator = coordinator;
  return id;
}

void Engine::delete_schema(SchemaId id, std::string words) {
  if (words.empty()) words = "schema " + std::to_string(id) + " deleted";
  delete_schema(id, Failure::cancelled(std::move(words)));
}

void Engine::delete_schema(SchemaId id, const Failure& why) {
  Schema* s = belief_.schema(id);
  if (s == nullptr) throw LogicError("delete_schema: no schema " + std::to_string(id));
  const std::vector<ProcessId> bound(s->processes.begin(), s->processes.end());
  for (ProcessId pid : bound) {
    if (Process* p = find(pid)) {
      finish(*p, Outcome::failure(why), Ending::Cancelled);
      // A process still running finishes when it next suspends; until then it sees no schema.
      std::replace(p->bindings.begin(), p->bindings.end(), id, kNoSchema);
    }
  }
  belief_.remove_schema(id);
  trace_.emit(now_, events::SchemaDeleted{.schema = id});
}

void Engine::merge_schemas(SchemaId kept, SchemaId absorbed) {
  Schema* keep = belief_.schema(kept);
  Schema* gone = belief_.schema(absorbed);
  if (keep == nullptr || gone == nullptr || kept == absorbed) {
    throw LogicError("merge_schemas: needs two different existing schemas");
  }
  move_bindings(*gone, *keep, "schema " + std::to_string(absorbed) + " merged");
  keep->history.absorb(gone->history);
  belief_.remove_schema(absorbed);
  trace_.emit(now_, events::SchemaMerged{.kept = kept, .absorbed = absorbed});
}

void Engine::resolve_reference(SchemaId reference, SchemaId referent) {
  Schema* ref = belief_.schema(reference);
  Schema* obj = belief_.schema(referent);
  if (ref == nullptr || ref->type != SchemaType::Reference || obj == nullptr ||
      obj->type != SchemaType::Object) {
    throw LogicError("resolve_reference: needs a reference schema and an object schema");
  }
  move_bindings(*ref, *obj, {});
  belief_.remove_schema(reference);
  trace_.emit(now_, events::SchemaResolved{.reference = reference, .referent = referent});
}

void Engine::move_bindings(Schema& from, Schema& to, const std::string& coordinator_reason) {
  const std::vector<ProcessId> bound(from.processes.begin(), from.processes.end());
  for (ProcessId pid : bound) {
    Process* p = find(pid);
    if (p == nullptr) continue;
    if (pid == from.coordinator) {
      if (!coordinator_reason.empty())
        finish(*p, Outcome::failure(Failure::cancelled(coordinator_reason)), Ending::Cancelled);
      std::replace(p->bindings.begin(), p->bindings.end(), from.id, kNoSchema);
      continue;
    }
    std::replace(p->bindings.begin(), p->bindings.end(), from.id, to.id);
    to.processes.insert(pid);
  }
}

void Engine::set_parameter(std::string_view name, std::optional<double> value) {
  trace_.emit(now_, events::ParameterSet{.name = name, .value = value});
  if (value) {
    parameters_.set(name, *value);
  } else {
    parameters_.erase(name);
  }
}

// ---------------------------------------------------------------- history writes

void Engine::append_attribute(InteractionHistory& h, SchemaId schema, ProcessId writer,
                              std::string_view field, Value value,
                              std::optional<double> confidence) {
  h.append({now_, writer, Attribute{std::string(field), std::move(value), confidence}});
  trace_.emit(now_, events::HistoryAttribute{.schema = schema,
                                             .field = field,
                                             .value = &h.entries().back().attribute()->value,
                                             .src = writer,
                                             .conf = confidence});
}

void Engine::write(ProcessId writer, SchemaId schema, std::string_view field, Value value,
                   std::optional<double> confidence) {
  Process& p = checked(writer, "write");
  Schema* s = belief_.schema(schema);
  if (s == nullptr || !p.is_bound_to(schema)) {
    throw PermissionError("process " + std::to_string(writer) + " (" + p.cls->name +
                          ") is not bound to schema " + std::to_string(schema) +
                          " and may not write '" + std::string(field) + "' to its history");
  }
  append_attribute(s->history, schema, writer, field, std::move(value), confidence);
}

void Engine::write_own(ProcessId writer, std::string_view field, Value value,
                       std::optional<double> confidence) {
  Process& p = checked(writer, "write_own");
  if (!p.cls->slots.empty()) {
    throw PermissionError("process " + std::to_string(writer) + " (" + p.cls->name +
                          ") has binding slots: it writes to its schemas' histories, not its own");
  }
  append_attribute(belief_.unbound_history(writer), kNoSchema, writer, field, std::move(value),
                   confidence);
}

}  // namespace osm
