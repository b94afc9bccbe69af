// thesis §3.4.7 "Reaction Control Processes": named thresholds of the unbound reactive
// processes (a collision force, a torque residual). Reactive processes read them every tick; a
// reaction-control process in a plan changes one while it holds priority and restores it after.
// Changes are traced by the engine.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace osm {

class ParameterTable {
 public:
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
