// thesis §3.3.1, §3.4.3: the result of a behavior — success (optionally with a value) or failure
// with a reason. Failure is a value, not an exception: returning it costs nanoseconds
// (docs/architecture.md "Design rules", coroutines).
#pragma once
#include <exception>
#include <string>
#include <utility>

#include "engine/base/value.hpp"

namespace osm {

class Outcome {
 public:
  Outcome() = default;  // success with no value

  static Outcome success(Value value = {}) { return Outcome(true, {}, std::move(value)); }
  static Outcome failure(std::string reason) { return Outcome(false, std::move(reason), {}); }

  bool ok() const { return ok_; }
  const std::string& reason() const { return reason_; }
  const Value& value() const { return value_; }

 private:
  Outcome(bool ok, std::string reason, Value value)
      : ok_(ok), reason_(std::move(reason)), value_(std::move(value)) {}

  bool ok_ = true;
  std::string reason_;
  Value value_;
};

// How a behavior function ended: the outcome it returned, or the exception that escaped it.
struct Completion {
  Outcome outcome;
  std::exception_ptr error;
};

}  // namespace osm
