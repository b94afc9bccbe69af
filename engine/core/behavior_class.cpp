// thesis §3.2.1 — see behavior_class.hpp.
#include "engine/core/behavior_class.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/base/errors.hpp"
#include "engine/core/resources.hpp"

namespace osm {

const char* to_string(ProcessKind k) {
  switch (k) {
    case ProcessKind::Sensory: return "sensory";
    case ProcessKind::Action: return "action";
    case ProcessKind::PlanFragment: return "plan_fragment";
    case ProcessKind::Condition: return "condition";
    case ProcessKind::Translation: return "translation";
    case ProcessKind::Coordination: return "coordination";
    case ProcessKind::Reference: return "reference";
    case ProcessKind::ReactionControl: return "reaction_control";
    case ProcessKind::Planner: return "planner";
  }
  return "?";
}

std::optional<std::size_t> BehaviorClass::slot_index(std::string_view slot) const {
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (slots[i].name == slot) return i;
  }
  return std::nullopt;
}

bool BehaviorClass::has_trait(std::string_view trait) const {
  return std::find(traits.begin(), traits.end(), trait) != traits.end();
}

const BehaviorClass& BehaviorRegistry::add(BehaviorClass cls, ResourceTable& resources) {
  if (cls.name.empty()) throw LogicError("behavior class needs a name");
  if (by_name_.contains(cls.name)) {
    throw LogicError("behavior class '" + cls.name + "' is already defined");
  }
  if (!cls.function) {
    throw LogicError("behavior class '" + cls.name + "' has no behavior function");
  }
  cls.id = static_cast<ClassId>(classes_.size() + 1);
  cls.needs.clear();
  for (const std::string& r : cls.resources) cls.needs.push_back(resources.intern(r));
  by_name_.emplace(cls.name, cls.id);
  classes_.push_back(std::move(cls));
  return classes_.back();
}

const BehaviorClass* BehaviorRegistry::find(std::string_view name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &classes_[it->second - 1];
}

}  // namespace osm
