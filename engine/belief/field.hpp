// thesis §3.3.1 "Attributes and Outcomes": an interaction-history field named with the kind of
// value it holds. A `Field<T>` is a handle — a name and a type, declared once by whoever defines
// the field (Trisk's are in behaviors/history_fields.hpp) — so that a process writes a value of
// the field's type and reads one back without testing the variant: writing a number to a flag
// field, or reading a vector as text, does not compile.
#pragma once
#include <concepts>
#include <string_view>
#include <type_traits>

#include "engine/base/value.hpp"

namespace osm {

enum class FieldType { Flag, Number, Vector, Text };

// The value types a field can hold (Value's alternatives but the empty one).
template <class T>
concept FieldValue = std::same_as<T, bool> || std::same_as<T, double> || std::same_as<T, Vector> ||
    std::same_as<T, std::string>;

// What may be written to a field of type T: a flag takes only a bool, a number any arithmetic
// value but a bool, a vector or text what converts to it.
template <class T, class U>
constexpr bool writable_as() {
  using V = std::remove_cvref_t<U>;
  if constexpr (std::same_as<T, bool>) return std::same_as<V, bool>;
  if constexpr (std::same_as<T, double>) return std::is_arithmetic_v<V> && !std::same_as<V, bool>;
  return std::convertible_to<U, T>;
}
template <class T, class U>
concept WritableAs = writable_as<T, U>();

template <FieldValue T>
constexpr FieldType field_type() {
  if constexpr (std::same_as<T, bool>) return FieldType::Flag;
  if constexpr (std::same_as<T, double>) return FieldType::Number;
  if constexpr (std::same_as<T, Vector>) return FieldType::Vector;
  return FieldType::Text;
}

constexpr std::string_view to_string(FieldType t) {
  switch (t) {
    case FieldType::Flag: return "flag";
    case FieldType::Number: return "number";
    case FieldType::Vector: return "vector";
    case FieldType::Text: return "text";
  }
  return "?";
}

template <FieldValue T>
struct Field {
  std::string_view name;

  static constexpr FieldType type = field_type<T>();
};

}  // namespace osm
