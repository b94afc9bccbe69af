// thesis §3.4.3 "Condition Backchaining", §3.4.4, §3.4.6 — the planner's cycle: suggestions for a
// condition from the effects of the plan fragment classes, their predicted success rates, the
// choice, and the replacement of a running child by a clearly better suggestion.
#include <algorithm>

#include "engine/planning/planning.hpp"

namespace osm {

Prediction Planning::predict(ClassId fragment, std::span<const SchemaId> bindings) const {
  lookup_keys(fragment, bindings, scratch_keys_, scratch_ids_text_);
  return statistics_.predict(engine_.classes().at(fragment).name, scratch_keys_);
}

std::vector<Suggestion> Planning::suggestions(ProcessId condition) const {
  std::vector<Suggestion> out;
  const Process* c = engine_.process(condition);
  const PlanNode* cn = node(condition);
  if (c == nullptr || cn == nullptr) return out;
  for (const auto& f : fragments_) {
    const PlanFragmentClass& decl = f->decl;
    const std::size_t class_start = out.size();
    for (const SlotMapping& effect : decl.effects) {
      if (effect.cls != c->cls->name) continue;
      const std::size_t effect_start = out.size();
      // The effect's slots take the condition's schemas; the rest are permuted over the schemas.
      std::vector<SchemaId> b(decl.slots.size(), kNoSchema);
      bool consistent = true;
      for (std::size_t i = 0; i < effect.bind.size() && i < c->bindings.size(); ++i) {
        const auto slot = engine_.classes().at(f->id).slot_index(effect.bind[i]);
        if (b[*slot] != kNoSchema && b[*slot] != c->bindings[i]) consistent = false;
        b[*slot] = c->bindings[i];
      }
      if (!consistent) continue;
      auto fill = [&](auto&& self, std::size_t slot) -> void {
        if (slot == b.size()) {
          // One effect never repeats a binding; two effects of one class may (Grouped(a, b)
          // and Grouped(b, a) both met by the same move).
          const bool seen = std::any_of(out.begin() + static_cast<std::ptrdiff_t>(class_start),
                                        out.begin() + static_cast<std::ptrdiff_t>(effect_start),
                                        [&](const Suggestion& s) { return s.bindings == b; });
          if (seen) return;
          Suggestion s{f->id, b, predict(f->id, b), 0};
          s.adjusted = cn->flow * s.prediction.k;
          out.push_back(std::move(s));
          return;
        }
        if (b[slot] != kNoSchema) {
          self(self, slot + 1);
          return;
        }
        for (const auto& [id, schema] : engine_.belief().schemas()) {
          if (decl.slots[slot].type && *decl.slots[slot].type != schema.type) continue;
          if (std::find(b.begin(), b.end(), id) != b.end()) continue;
          b[slot] = id;
          self(self, slot + 1);
          b[slot] = kNoSchema;
        }
      };
      fill(fill, 0);
    }
  }
  // Ties keep the enumeration order: fragment classes as defined, bindings in schema-id order —
  // except that the child that last failed at this condition goes after its equals.
  auto failed_here = [cn](const Suggestion& s) {
    return s.cls == cn->failed_cls && s.bindings == cn->failed_bindings;
  };
  std::stable_sort(out.begin(), out.end(), [&](const Suggestion& a, const Suggestion& b) {
    if (a.prediction.k != b.prediction.k) return a.prediction.k > b.prediction.k;
    return !failed_here(a) && failed_here(b);
  });
  return out;
}

void Planning::attach_child(ProcessId condition, const Suggestion& s, const char* why) {
  const ProcessId child = spawn_child(condition, engine_.classes().at(s.cls).name, s.bindings);
  nodes_.at(child).predicted = s.prediction;
  nodes_.at(condition).children = {child};
  engine_.trace().emit(engine_.now(), events::PlanAttached{.condition = condition,
                                                           .pid = child,
                                                           .cls = engine_.classes().at(s.cls).name,
                                                           .bind = s.bindings,
                                                           .p = s.prediction.likelihood,
                                                           .t_r = s.prediction.success_rate_s,
                                                           .k = s.prediction.k,
                                                           .why = why});
}

void Planning::plan_cycle() {
  // Revision: a running child whose expected time to success has become much worse than the
  // best suggestion's (an attribute was written, an outcome recorded) is replaced.
  scratch_ids_.clear();
  for (const auto& [id, n] : nodes_) {
    if (!n.children.empty() && !n.satisfied &&
        engine_.process(id)->cls->kind == ProcessKind::Condition) {
      scratch_ids_.push_back(id);
    }
  }
  for (ProcessId id : scratch_ids_) {
    // A replacement earlier in this pass may have dropped this condition with its ancestor.
    const auto it = nodes_.find(id);
    if (it == nodes_.end() || it->second.children.empty()) continue;
    const ProcessId child = it->second.children.front();
    const Process* c = engine_.process(child);
    if (c == nullptr || c->finished()) continue;
    const std::vector<Suggestion> s = suggestions(id);
    if (s.empty()) continue;
    const Suggestion& best = s.front();
    if (best.cls == c->class_id && best.bindings == c->bindings) continue;
    const Prediction now = predict(c->class_id, c->bindings);
    if (now.success_rate_s < config_.replace_ratio * best.prediction.success_rate_s) continue;
    drop(child, "replaced by a better plan");
    attach_child(id, best, "replaced");
  }

  // Backchaining: the unsatisfied childless condition with the highest priority.
  ProcessId target = kNoProcess;
  double best_flow = 0;
  for (const auto& [id, n] : nodes_) {
    if (n.satisfied || n.unplannable || n.awaiting || !n.children.empty() || n.flow <= best_flow)
      continue;
    if (engine_.process(id)->cls->kind != ProcessKind::Condition) continue;
    target = id;
    best_flow = n.flow;
  }
  if (target == kNoProcess) return;
  const std::vector<Suggestion> s = suggestions(target);
  if (s.empty() || s.front().adjusted < config_.min_adjusted_priority) {
    if (engine_.process(target)->cls->name == kResolved) {
      nodes_.at(target).awaiting = true;  // its reference process resolves it, or fails
      return;
    }
    nodes_.at(target).unplannable = true;
    engine_.trace().emit(
        engine_.now(), events::PlanUnplannable{.condition = target,
                                               .suggestions = static_cast<std::int64_t>(s.size())});
    return;
  }
  attach_child(target, s.front(), "planned");
}

}  // namespace osm
