// Shared helpers for the engine tests: defining behavior classes tersely.
#pragma once
#include <string>
#include <vector>

#include "engine/core/awaitables.hpp"
#include "engine/core/engine.hpp"

namespace osm::test {

inline const BehaviorClass& define(Engine& e, std::string name, BehaviorFunction fn,
                                   std::vector<std::string> resources = {},
                                   ProcessKind kind = ProcessKind::Action,
                                   std::vector<BindingSlot> slots = {},
                                   OnResourceLoss on_loss = OnResourceLoss::Suspend) {
  BehaviorClass c;
  c.name = std::move(name);
  c.kind = kind;
  c.slots = std::move(slots);
  c.resources = std::move(resources);
  c.on_resource_loss = on_loss;
  c.function = std::move(fn);
  return e.define(std::move(c));
}

// A coordination class that only keeps its schema company.
inline Behavior IdleCoordination(ProcessRef) {
  for (;;) co_await next_tick();
}

inline void define_coordination(Engine& e, std::string name = "Coord") {
  define(e, std::move(name), IdleCoordination, {}, ProcessKind::Coordination, {{"schema", {}}});
}

// Appends the process's name to `log` every tick, forever.
inline Behavior Ticker(ProcessRef, std::vector<std::string>* log, std::string name) {
  for (;;) {
    log->push_back(name);
    co_await next_tick();
  }
}

inline void run(Engine& e, int ticks) {
  for (int i = 0; i < ticks; ++i) e.tick();
}

}  // namespace osm::test
