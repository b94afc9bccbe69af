// thesis §3.2.1 "Behavior Classes and Binding Slots": a behavior class is like a thread class —
// a kind, a preset number of binding slots, the resources it needs to run, and its behavior
// function (a factory for the coroutine). Classes are registered by name so that scenarios, the
// planner and the parser can refer to them.
#pragma once
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/base/ids.hpp"
#include "engine/belief/schema.hpp"
#include "engine/core/behavior.hpp"

namespace osm {

class ProcessRef;

// The top-level classes of thesis Figure 3-2 and §3.4.7.
enum class ProcessKind : std::uint8_t {
  Sensory,
  Action,
  PlanFragment,
  Condition,
  Translation,
  Coordination,
  Reference,
  ReactionControl,
  Planner,  // thesis §3.4.3: the process that holds the planner resource and backchains
};

const char* to_string(ProcessKind k);

// What a process that loses one of its resources does: keep its frame and wait to win it back
// (Suspend), or end with a failure outcome (Fail) — for actions that cannot resume mid-motion.
enum class OnResourceLoss : std::uint8_t { Suspend, Fail };

struct BindingSlot {
  std::string name;
  std::optional<SchemaType> type;  // the schema type it accepts; nullopt accepts any
};

using BehaviorFunction = std::function<Behavior(ProcessRef)>;

// Declared with designated initializers, e.g.
//   engine.define({.name = "Tap", .kind = ProcessKind::Action, .slots = {{"obj",
//   SchemaType::Object}},
//                  .resources = {"arm"}, .function = Tap});
struct BehaviorClass {
  std::string name{};
  ProcessKind kind = ProcessKind::Action;
  std::vector<BindingSlot> slots{};
  std::vector<std::string> resources{};
  OnResourceLoss on_resource_loss = OnResourceLoss::Suspend;
  BehaviorFunction function{};
  // What an instance declares it does, for processes that look for such processes by what they
  // do rather than by name (e.g. Trisk's "grasps its object", behaviors/trisk.hpp).
  std::vector<std::string> traits{};

  // Filled in at registration.
  ClassId id = 0;
  std::vector<ResourceId> needs{};

  std::optional<std::size_t> slot_index(std::string_view slot) const;
  bool has_trait(std::string_view trait) const;
};

class ResourceTable;

class BehaviorRegistry {
 public:
  // Registers a class; its resource names are interned in `resources`. Throws
  // A LogicError for an empty or duplicate name or a missing behavior function.
  const BehaviorClass& add(BehaviorClass cls, ResourceTable& resources);

  const BehaviorClass* find(std::string_view name) const;
  const BehaviorClass& at(ClassId id) const { return classes_.at(id - 1); }
  std::size_t size() const { return classes_.size(); }
  const std::deque<BehaviorClass>& all() const { return classes_; }

 private:
  std::deque<BehaviorClass> classes_;  // stable addresses: processes point at their class
  std::map<std::string, ClassId, std::less<>> by_name_;
};

}  // namespace osm
