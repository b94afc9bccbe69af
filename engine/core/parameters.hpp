// thesis §3.4.7 "Reaction Control Processes": named thresholds of the unbound reactive
// processes (a collision force, a torque residual). Reactive processes read them every tick; a
// reaction-control process in a plan changes one while it holds priority and restores it after.
// Changes are traced by the engine.
//
// A parameter is declared once, with the type of its value, as a handle: `inline constexpr
// Parameter<double> kTurnAngle{"turn_angle"};` — reading it as another type does not compile. A
// flag is kept as 1 or 0 (the trace writes numbers). Reaction-control processes, declared as data
// (engine/planning/plan_fragment.hpp), name theirs by the handle's name.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace osm {

template <class T>
struct Parameter {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, bool>,
                "a parameter is a number or a flag");
  std::string_view name;
};

class ParameterTable {
 public:
  template <class T>
  T get(Parameter<T> p, T fallback) const {
    const std::optional<T> v = find(p);
    return v ? *v : fallback;
  }
  template <class T>
  std::optional<T> find(Parameter<T> p) const {
    if constexpr (std::is_same_v<T, bool>) {
      const std::optional<double> v = find(p.name);
      return v ? std::optional<bool>(*v != 0) : std::nullopt;
    } else {
      return find(p.name);
    }
  }

  double get(std::string_view name, double fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }
  std::optional<double> find(std::string_view name) const {
    auto it = values_.find(name);
    return it == values_.end() ? std::nullopt : std::optional<double>(it->second);
  }
  void set(std::string_view name, double value) {
    values_.insert_or_assign(std::string(name), value);
  }
  void erase(std::string_view name) {
    if (auto it = values_.find(name); it != values_.end()) values_.erase(it);
  }

 private:
  std::map<std::string, double, std::less<>> values_;
};

}  // namespace osm
