// thesis §3.4.3, §3.4.7 — the generic coroutines of the planning perspective: the condition
// process, the plan-fragment executor (one coroutine runs any declared fragment), the
// reaction-control process and the planner process; and the declarations that register them.
#include <algorithm>
#include <optional>
#include <stdexcept>

#include "engine/base/errors.hpp"
#include "engine/core/awaitables.hpp"
#include "engine/planning/planning.hpp"

namespace osm {
namespace {

// Evaluates its predicate every tick; writes the boolean to its first bound schema's history
// whenever it changes.
Behavior RunCondition(ProcessRef self, Planning* planning, const ConditionClass* cls) {
  const std::string field = std::string(kConditionField) + cls->name;
  std::optional<bool> written;
  for (;;) {
    const std::vector<SchemaId>& bindings = self.process().bindings;
    const bool holds = cls->holds(self.belief(), bindings);
    planning->set_satisfied(self.id(), holds);
    if (written != holds) {
      auto first =
          std::find_if(bindings.begin(), bindings.end(), [](SchemaId s) { return s != kNoSchema; });
      if (first != bindings.end()) self.write(*first, Field<bool>{field}, holds);
      written = holds;
    }
    co_await next_tick();
  }
}

// Runs the steps of a declared fragment in order: a step's children are instantiated (a
// condition carried over from the previous step with the same bindings stays the same,
// sustained, process), the fragment waits until every child is satisfied, then ends the
// children the next step does not keep. Any child failure fails the fragment. A fragment with
// reference schemas in object slots first waits on a Resolved condition for each (§3.5.2: "the
// resolution of the reference process becomes the first precondition"); their resolution
// rebinds the fragment, so the steps are bound to the referents.
Behavior RunFragment(ProcessRef self, Planning* planning, const PlanFragmentClass* cls) {
  Engine& engine = self.engine();
  Step resolved;  // step 0: Resolved(r) for each reference bound
  {
    const std::vector<SchemaId>& bound = self.process().bindings;
    for (std::size_t i = 0; i < bound.size() && i < cls->slots.size(); ++i) {
      const Schema* s = self.belief().schema(bound[i]);
      if (s && s->type == SchemaType::Reference && cls->slots[i].type == SchemaType::Object) {
        resolved.push_back({std::string(Planning::kResolved), {cls->slots[i].name}});
      }
    }
  }
  const std::size_t first = resolved.empty() ? 1 : 0;
  std::vector<ProcessId> current;
  auto finish = [&](bool ok, bool tried, ProcessId failed) {
    // What the failing child acted on (read before the children are dropped).
    const Process* f = engine.process(failed);
    const std::vector<SchemaId> involved = f ? f->bindings : std::vector<SchemaId>{};
    for (ProcessId c : current) planning->drop(c, "fragment ended");
    planning->set_step(self.id(), {});
    if (!tried) return;  // its references never resolved: nothing learned
    const Process& p = self.process();
    planning->record_outcome(
        p.class_id, p.bindings, ok,
        static_cast<double>((engine.now() - p.activated_at) * engine.tick_period()) / 1e6,
        involved);
  };
  for (std::size_t step = first; step <= cls->steps.size(); ++step) {
    std::vector<ProcessId> next;
    for (const SlotMapping& child : step == 0 ? resolved : cls->steps[step - 1]) {
      std::vector<SchemaId> b = map_slots(child, self.process().bindings, cls->slots);
      auto sustained = std::find_if(current.begin(), current.end(), [&](ProcessId c) {
        const Process* p = engine.process(c);
        return p && !p->finished() && p->cls->kind == ProcessKind::Condition &&
               p->cls->name == child.cls && p->bindings == b;
      });
      next.push_back(sustained != current.end()
                         ? *sustained
                         : planning->spawn_child(self.id(), child.cls, std::move(b)));
    }
    for (ProcessId c : current) {
      if (std::find(next.begin(), next.end(), c) == next.end()) planning->drop(c, "step ended");
    }
    current = next;
    planning->set_step(self.id(), current);
    for (Failure why;;) {
      ProcessId failed = kNoProcess;
      const Planning::StepState state = planning->step_state(self.id(), &why, &failed);
      if (state == Planning::StepState::Failed) {
        finish(false, step > 0, failed);
        co_return Outcome::failure(step == 0 ? std::move(why)
                                             : Failure::step(step, std::move(why)));
      }
      if (state == Planning::StepState::Done) break;
      co_await next_tick();
    }
  }
  finish(true, true, kNoProcess);
  co_return Outcome::success();
}

// While it holds priority, `parameter` is `value`; otherwise (and after) what it was before.
Behavior RunReactionControl(ProcessRef self, std::string parameter, double value) {
  struct Restore {
    Engine* engine;
    std::string parameter;
    std::optional<double> previous;
    bool applied = false;
    void set(bool apply) {
      if (apply == applied) return;
      if (apply) previous = engine->parameters().find(parameter);
      engine->set_parameter(parameter, apply ? std::optional<double>(value_) : previous);
      applied = apply;
    }
    double value_;
    ~Restore() { set(false); }
  };
  Restore restore{&self.engine(), parameter, std::nullopt, false, value};
  for (;;) {
    restore.set(self.process().priority > 0);
    co_await next_tick();
  }
}

Behavior RunPlanner(ProcessRef, Planning* planning) {
  for (;;) {
    planning->plan_cycle();
    co_await next_tick();
  }
}

void check_mapping(const std::string& owner, const SlotMapping& m,
                   const std::vector<BindingSlot>& slots) {
  for (const std::string& name : m.bind) {
    const bool known = std::any_of(slots.begin(), slots.end(),
                                   [&](const BindingSlot& s) { return s.name == name; });
    if (!known) {
      throw LogicError("plan fragment '" + owner + "': " + m.cls + " is bound to '" + name +
                       "', which is not one of its slots");
    }
  }
}

}  // namespace

Planning::Planning(Engine& engine, PlanningConfig config)
    : engine_(engine), config_(config), statistics_(config.prediction) {
  engine_.define({.name = "Planner",
                  .kind = ProcessKind::Planner,
                  .resources = {"planner"},
                  .function = [this](ProcessRef self) { return RunPlanner(self, this); }});
  planner_ = engine_.instantiate("Planner");
  engine_.attach(this);
  // thesis §3.5.1: a fragment bound to a reference process cannot proceed until it resolves.
  define(ConditionClass{.name = std::string(kResolved),
                        .slots = {{"ref", std::nullopt}},
                        .holds = [](const BeliefContext& b, std::span<const SchemaId> s) {
                          const Schema* x = s.empty() ? nullptr : b.schema(s[0]);
                          return x != nullptr && x->type != SchemaType::Reference;
                        }});
}

const BehaviorClass& Planning::define(ConditionClass cls) {
  if (!cls.holds) throw LogicError("condition '" + cls.name + "' has no predicate");
  conditions_.push_back(std::make_unique<ConditionClass>(std::move(cls)));
  const ConditionClass* decl = conditions_.back().get();
  return engine_.define(
      {.name = decl->name,
       .kind = ProcessKind::Condition,
       .slots = decl->slots,
       .function = [this, decl](ProcessRef self) { return RunCondition(self, this, decl); }});
}

const BehaviorClass& Planning::define(PlanFragmentClass cls) {
  for (const Step& step : cls.steps) {
    for (const SlotMapping& child : step) check_mapping(cls.name, child, cls.slots);
  }
  for (const SlotMapping& effect : cls.effects) check_mapping(cls.name, effect, cls.slots);
  auto owned = std::make_unique<FragmentDecl>(FragmentDecl{std::move(cls), 0});
  const PlanFragmentClass* decl = &owned->decl;
  const BehaviorClass& registered = engine_.define(
      {.name = decl->name,
       .kind = ProcessKind::PlanFragment,
       .slots = decl->slots,
       .function = [this, decl](ProcessRef self) { return RunFragment(self, this, decl); },
       .traits = decl->traits});
  owned->id = registered.id;
  fragment_by_class_[registered.id] = owned.get();
  fragments_.push_back(std::move(owned));
  return registered;
}

namespace {

void check_child(const BehaviorRegistry& classes, const std::string& where, const SlotMapping& m,
                 bool effect) {
  const BehaviorClass* cls = classes.find(m.cls);
  if (cls == nullptr) {
    throw LogicError(where + " names '" + m.cls + "', which is not a defined class");
  }
  if (effect && cls->kind != ProcessKind::Condition) {
    throw LogicError(where + " names '" + m.cls + "' (kind " + to_string(cls->kind) +
                     "), which is not a condition");
  }
  if (m.bind.size() != cls->slots.size()) {
    throw LogicError(where + " binds " + std::to_string(m.bind.size()) + " schemas to '" + m.cls +
                     "', which has " + std::to_string(cls->slots.size()) + " slots");
  }
}

}  // namespace

void Planning::check() const {
  for (const auto& f : fragments_) {
    const std::string owner = "plan fragment '" + f->decl.name + "'";
    for (std::size_t i = 0; i < f->decl.steps.size(); ++i) {
      for (const SlotMapping& child : f->decl.steps[i]) {
        check_child(engine_.classes(), owner + ", step " + std::to_string(i + 1), child, false);
      }
    }
    for (const SlotMapping& effect : f->decl.effects) {
      check_child(engine_.classes(), owner + ", effect", effect, true);
    }
  }
}

const BehaviorClass& Planning::wrap_action(std::string name, std::string action,
                                           std::vector<BindingSlot> slots, Step preconditions,
                                           std::vector<SlotMapping> effects) {
  std::vector<std::string> all;
  for (const BindingSlot& s : slots) all.push_back(s.name);
  std::vector<Step> steps;
  if (!preconditions.empty()) steps.push_back(std::move(preconditions));
  steps.push_back({SlotMapping{std::move(action), std::move(all)}});
  return define(PlanFragmentClass{.name = std::move(name),
                                  .slots = std::move(slots),
                                  .steps = std::move(steps),
                                  .effects = std::move(effects)});
}

const BehaviorClass& Planning::define_reaction_control(std::string name, std::string parameter,
                                                       double value) {
  return engine_.define({.name = std::move(name),
                         .kind = ProcessKind::ReactionControl,
                         .function = [parameter, value](ProcessRef self) {
                           return RunReactionControl(self, parameter, value);
                         }});
}

}  // namespace osm
