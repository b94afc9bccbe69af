// thesis §3.4.2, §3.4.3, §3.4.6 — plan hierarchies, priority flow and revision; see planning.hpp.
#include "engine/planning/planning.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/planning/outcome_store.hpp"

namespace osm {

std::vector<SchemaId> map_slots(const SlotMapping& m, std::span<const SchemaId> from,
                                const std::vector<BindingSlot>& slots) {
  std::vector<SchemaId> out;
  out.reserve(m.bind.size());
  for (const std::string& name : m.bind) {
    std::size_t i = 0;
    while (i < slots.size() && slots[i].name != name) ++i;
    out.push_back(i < slots.size() && i < from.size() ? from[i] : kNoSchema);
  }
  return out;
}

Planning::~Planning() {
  // Processes that run planning code must not outlive it.
  for (const auto& [id, node] : nodes_) {
    if (node.parent == kNoProcess) {
      if (const Process* p = engine_.process(id); p && !p->finished()) engine_.cancel(id);
    }
  }
  if (const Process* p = engine_.process(planner_); p && !p->finished()) engine_.cancel(planner_);
  engine_.attach(static_cast<PriorityFlow*>(nullptr));
}

Motivation& Planning::add(std::unique_ptr<Motivation> motivation) {
  motivations_.push_back(std::move(motivation));
  return *motivations_.back();
}

ProcessId Planning::support(Motivation& motivation, std::string_view cls,
                            std::vector<SchemaId> bindings, double score) {
  // Owned by the planner process, so that a finished root is kept until its motivation is told.
  const ProcessId id = engine_.instantiate(cls, std::move(bindings), 0, planner_);
  PlanNode& n = nodes_[id];
  n.motivation = &motivation;
  n.support = score;
  engine_.trace().emit(
      engine_.now(),
      events::PlanSupported{.pid = id, .motivation = motivation.name(), .score = score});
  return id;
}

const PlanNode* Planning::node(ProcessId id) const {
  auto it = nodes_.find(id);
  return it == nodes_.end() ? nullptr : &it->second;
}

std::vector<ProcessId> Planning::roots() const {
  std::vector<ProcessId> out;
  for (const auto& [id, n] : nodes_) {
    if (n.motivation != nullptr) out.push_back(id);
  }
  return out;
}

// ---------------------------------------------------------------- learning

void Planning::attach(OutcomeStore* store) {
  store_ = store;
  if (store_) store_->load(statistics_);
}

void Planning::lookup_keys(ClassId fragment, std::span<const SchemaId> bindings,
                           std::vector<OutcomeKey>& keys, std::vector<std::string>& ids) const {
  const BehaviorClass& cls = engine_.classes().at(fragment);
  keys.clear();
  ids.resize(std::max(ids.size(), bindings.size()));  // the `id` keys view these strings
  for (std::size_t i = 0; i < bindings.size() && i < cls.slots.size(); ++i) {
    const Schema* s = engine_.belief().schema(bindings[i]);
    if (s == nullptr) continue;
    const std::string_view slot = cls.slots[i].name;
    s->history.for_each_latest([&](std::string_view field, const HistoryEntry& e) {
      const std::string* text = std::get_if<std::string>(&e.attribute()->value);
      const bool* flag = std::get_if<bool>(&e.attribute()->value);
      if (field.starts_with(kConditionField) || (!text && !flag)) return;
      keys.push_back(
          {cls.name, slot, field, text ? std::string_view(*text) : (*flag ? "true" : "false")});
    });
    ids[i] = std::to_string(bindings[i]);
    keys.push_back({cls.name, slot, "id", ids[i]});
  }
}

void Planning::record_outcome(ClassId fragment, std::span<const SchemaId> bindings, bool success,
                              double elapsed_s, std::span<const SchemaId> involved) {
  std::vector<OutcomeKey> keys;
  std::vector<std::string> ids;
  std::vector<SchemaId> charged(bindings.begin(), bindings.end());
  if (!involved.empty()) {
    for (SchemaId& s : charged) {
      if (std::find(involved.begin(), involved.end(), s) == involved.end()) s = kNoSchema;
    }
  }
  lookup_keys(fragment, charged, keys, ids);
  keys.push_back({engine_.classes().at(fragment).name, {}, {}, {}});
  for (const OutcomeKey& k : keys) statistics_.add(k, success, elapsed_s);
  if (store_) store_->append(keys, success, elapsed_s);
}

bool Planning::makes_true(const Process& fragment, const Process& condition) const {
  const auto decl = fragment_by_class_.find(fragment.class_id);
  if (decl == fragment_by_class_.end()) return false;
  const PlanFragmentClass& f = decl->second->decl;
  return std::any_of(f.effects.begin(), f.effects.end(), [&](const SlotMapping& e) {
    return e.cls == condition.cls->name &&
           map_slots(e, fragment.bindings, f.slots) == condition.bindings;
  });
}

double Planning::elapsed_s(const Process& p) const {
  if (p.activated_at < 0) return 0;
  return static_cast<double>((engine_.now() - p.activated_at) * engine_.tick_period()) / 1e6;
}

// ---------------------------------------------------------------- the priority stage

void Planning::assign_priorities() {
  // A fault in the planner fails its process (and the roots it owns); planning runs on with a
  // new one.
  if (const Process* p = engine_.process(planner_); p == nullptr || p->finished()) {
    planner_ = engine_.instantiate("Planner");
  }
  for (auto& m : motivations_) m->examine(*this);
  revise();
  for (auto& [id, n] : nodes_) {
    n.flow = 0;
    engine_.set_priority(id, 0);
  }
  for (auto& [id, n] : nodes_) {
    if (n.motivation != nullptr) flow(id, n.support);
  }
  double planner_priority = 0;
  for (const auto& [id, n] : nodes_) {
    const Process* p = engine_.process(id);
    if (p->cls->kind == ProcessKind::Condition && !n.satisfied && !n.unplannable) {
      planner_priority = std::max(planner_priority, n.flow);
    }
  }
  engine_.set_priority(planner_, planner_priority);
}

void Planning::flow(ProcessId id, double score) {
  PlanNode& n = nodes_.at(id);
  n.flow = score;
  switch (engine_.process(id)->cls->kind) {
    case ProcessKind::Condition:
      if (n.satisfied) return;
      if (n.children.empty()) {
        engine_.set_priority(id, score);  // a leaf: it competes for the planner
      } else {
        flow(n.children.front(), score);
      }
      return;
    case ProcessKind::PlanFragment:
      for (ProcessId c : n.children) flow(c, score);
      return;
    default: engine_.set_priority(id, score);
  }
}

void Planning::revise() {
  scratch_ids_.clear();
  for (const auto& [id, n] : nodes_) scratch_ids_.push_back(id);
  for (ProcessId id : scratch_ids_) {
    auto it = nodes_.find(id);
    if (it == nodes_.end()) continue;  // forgotten with an ancestor earlier in this pass
    PlanNode& n = it->second;
    const Process* p = engine_.process(id);
    if (p == nullptr) {
      forget(id);
      continue;
    }
    const bool condition = p->cls->kind == ProcessKind::Condition;
    if (condition && !n.children.empty()) {
      const ProcessId child = n.children.front();
      const Process* c = engine_.process(child);
      if (n.satisfied) {  // true mid-execution: stop the child, pass priority back up
        // A fragment that made its effect true has succeeded at what it was attached for.
        if (c && !c->finished() && makes_true(*c, *p)) {
          record_outcome(c->class_id, c->bindings, true, elapsed_s(*c));
        }
        drop(child, "condition became true");
        n.children.clear();
      } else if (c == nullptr || c->finished()) {  // failed (or done yet not true): re-plan
        engine_.trace().emit(
            engine_.now(),
            events::PlanDiscarded{.condition = id, .pid = child, .ok = c && c->outcome.ok()});
        if (c && !c->outcome.ok()) {
          n.failed_cls = c->class_id;
          n.failed_bindings = c->bindings;
          n.failed = std::make_shared<const Failure>(
              Failure::child_failed(c->cls->name, c->outcome.why()));
        }
        drop(child, "discarded");
        n.children.clear();
      } else if (const PlanNode* cn = node(child);
                 cn && cn->predicted.outcome_time_s > 0 &&
                 elapsed_s(*c) > config_.overtime_factor * cn->predicted.outcome_time_s) {
        engine_.trace().emit(engine_.now(),
                             events::PlanOvertime{.condition = id,
                                                  .pid = child,
                                                  .elapsed_s = elapsed_s(*c),
                                                  .predicted_s = cn->predicted.outcome_time_s});
        record_outcome(c->class_id, c->bindings, false, elapsed_s(*c));
        drop(child, "overtime");
        n.children.clear();
      }
    }
    if (n.motivation == nullptr) continue;
    if (condition && n.satisfied) {
      end_root(id, true, Failure{});
    } else if (p->finished()) {
      end_root(id, p->outcome.ok(), p->outcome.why());
    } else if (condition && n.unplannable) {
      end_root(id, false, unplannable(*p, n));
    }
  }
}

Failure unplannable(const Process& condition, const PlanNode& n) {
  return Failure::no_plan(condition.cls->name, n.failed);
}

void Planning::end_root(ProcessId root, bool achieved, const Failure& why) {
  Motivation* m = nodes_.at(root).motivation;
  if (const Process* p = engine_.process(root)) {
    if (!p->finished()) engine_.cancel(root, achieved ? Failure::cancelled("achieved") : why);
    engine_.release(root);
  }
  forget(root);
  engine_.trace().emit(
      engine_.now(),
      events::PlanRootEnded{
          .pid = root, .motivation = m->name(), .achieved = achieved, .reason = words(why)});
  m->root_ended(*this, root, achieved, why);
}

void Planning::forget(ProcessId id) {
  auto it = nodes_.find(id);
  if (it == nodes_.end()) return;
  const std::vector<ProcessId> children = std::move(it->second.children);
  nodes_.erase(it);
  for (ProcessId c : children) forget(c);
}

// ---------------------------------------------------------------- used by the coroutines

void Planning::set_satisfied(ProcessId condition, bool satisfied) {
  if (auto it = nodes_.find(condition); it != nodes_.end()) it->second.satisfied = satisfied;
}

ProcessId Planning::spawn_child(ProcessId parent, std::string_view cls,
                                std::vector<SchemaId> bindings) {
  const ProcessId id = engine_.instantiate(cls, std::move(bindings), 0, parent);
  nodes_[id].parent = parent;
  return id;
}

void Planning::set_step(ProcessId fragment, std::vector<ProcessId> children) {
  if (auto it = nodes_.find(fragment); it != nodes_.end())
    it->second.children = std::move(children);
}

void Planning::drop(ProcessId id, const std::string& reason) {
  if (const Process* p = engine_.process(id)) {
    if (!p->finished()) engine_.cancel(id, reason);
    engine_.release(id);
  }
  forget(id);
}

Planning::StepState Planning::step_state(ProcessId fragment, Failure* why,
                                         ProcessId* failed) const {
  const PlanNode* n = node(fragment);
  if (n == nullptr) return StepState::Waiting;
  StepState state = StepState::Done;
  for (ProcessId c : n->children) {
    const Process* p = engine_.process(c);
    const PlanNode* cn = node(c);
    if (failed) *failed = c;
    if (p == nullptr || cn == nullptr) {
      *why = Failure::child_vanished(c);
      return StepState::Failed;
    }
    if (p->finished() && !p->outcome.ok()) {
      *why = Failure::child_failed(p->cls->name, p->outcome.why());
      return StepState::Failed;
    }
    switch (p->cls->kind) {
      case ProcessKind::Condition:
        if (cn->unplannable) {
          *why = unplannable(*p, *cn);
          return StepState::Failed;
        }
        if (!cn->satisfied) state = StepState::Waiting;
        break;
      case ProcessKind::ReactionControl: break;  // a modifier of its step, never awaited
      default:
        if (!p->finished()) state = StepState::Waiting;
    }
  }
  return state;
}

}  // namespace osm
