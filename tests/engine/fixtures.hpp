// Shared helpers for the engine tests: defining behavior classes tersely, and watching the
// engine's typed events.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <utility>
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

// What the engine's events (engine/trace/events.hpp) say of how processes ended and of the
// parameters set, kept from the engine's trace listener.
struct EventWatch {
  explicit EventWatch(Engine& e) : engine(e) {
    e.trace().listen([this](const Traced& t) {
      if (const auto* f = std::get_if<events::ProcessFinished>(&t.event); f && !f->ok) {
        failed[f->pid] = std::string(f->reason);
      } else if (const auto* p = std::get_if<events::ParameterSet>(&t.event)) {
        parameters.emplace_back(std::string(p->name), p->value);
      }
    });
  }
  ~EventWatch() { engine.trace().listen(nullptr); }  // the engine may outlive the watch
  EventWatch(const EventWatch&) = delete;
  EventWatch& operator=(const EventWatch&) = delete;

  Engine& engine;
  std::map<ProcessId, std::string> failed;  // each failed process's reason
  std::vector<std::pair<std::string, std::optional<double>>> parameters;  // in the order set
};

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
