// thesis §3.4.3: conditions and plan fragments, declared as data.
//
// A condition class is a predicate over the belief context and its bindings; its process
// evaluates it every tick and writes the boolean to its first bound schema's history as
// `condition.NAME`.
//
// A plan fragment class is the operator of a STRIPS-like planner, more flexible: slots, a
// sequence of steps — each a set of children (conditions, actions, sensory or reaction-control
// processes, other fragments) bound from the fragment's slots — and the effect conditions it is
// expected to make true. A condition listed in consecutive steps with the same bindings is one
// sustained process; a condition in the last step is a postcondition. One generic coroutine
// (planning.hpp) executes any declaration.
#pragma once
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/belief/belief_context.hpp"
#include "engine/core/behavior_class.hpp"

namespace osm {

// A running condition writes whether it holds to its first bound schema's history as the field
// "condition.NAME".
inline constexpr std::string_view kConditionField = "condition.";

// A child of a step, or an effect: a class and, for each of its slots in order, the name of the
// fragment slot whose schema fills it.
struct SlotMapping {
  std::string cls;
  std::vector<std::string> bind;
};

using Step = std::vector<SlotMapping>;

struct PlanFragmentClass {
  std::string name{};
  std::vector<BindingSlot> slots{};
  std::vector<Step> steps{};
  std::vector<SlotMapping> effects{};  // conditions made true by success
  std::vector<std::string> traits{};   // the class's traits (BehaviorClass::traits)
};

using ConditionPredicate = std::function<bool(const BeliefContext&, std::span<const SchemaId>)>;

struct ConditionClass {
  std::string name{};
  std::vector<BindingSlot> slots{};
  ConditionPredicate holds{};
};

}  // namespace osm
