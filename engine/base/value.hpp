// thesis §3.3.1 "Attributes and Outcomes": an attribute value is continuous (a number or a
// vector such as RGB colour or a location) or discrete (a category such as `red`, or a truth
// value). The same Value carries an outcome's optional result.
#pragma once
#include <string>
#include <variant>
#include <vector>

namespace osm {

using Vector = std::vector<double>;
using Value = std::variant<std::monostate, bool, double, Vector, std::string>;

inline bool has_value(const Value& v) { return !std::holds_alternative<std::monostate>(v); }

}  // namespace osm
