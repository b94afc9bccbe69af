// thesis §3.3.1, §3.4.3: the result of a behavior — success (optionally with a value) or failure
// with why (engine/core/failure.hpp), in words once (`reason`). Failure is a value, not an
// exception: returning it costs nanoseconds (docs/architecture.md "Design rules", coroutines).
#pragma once
#include <exception>
#include <memory>
#include <string>
#include <utility>

#include "engine/base/value.hpp"
#include "engine/core/failure.hpp"

namespace osm {

class Outcome {
 public:
  Outcome() = default;  // success with no value

  static Outcome success(Value value = {}) { return Outcome(true, nullptr, std::move(value)); }
  static Outcome failure(Failure why) {
    return Outcome(false, std::make_shared<const Failure>(std::move(why)), {});
  }
  // A failure in the behavior's own words.
  static Outcome failure(std::string words) { return failure(Failure::said(std::move(words))); }

  bool ok() const { return ok_; }
  // Why it failed (an empty Said failure when it succeeded) and that in words.
  const Failure& why() const { return why_ ? *why_ : kNone; }
  const std::string& reason() const { return reason_; }
  const Value& value() const { return value_; }

 private:
  Outcome(bool ok, std::shared_ptr<const Failure> why, Value value)
      : ok_(ok), why_(std::move(why)), value_(std::move(value)) {
    if (why_) reason_ = words(*why_);
  }
  static inline const Failure kNone{};

  bool ok_ = true;
  std::shared_ptr<const Failure> why_;
  std::string reason_;
  Value value_;
};

// How a behavior function ended: the outcome it returned, or the exception that escaped it.
struct Completion {
  Outcome outcome;
  std::exception_ptr error;
};

}  // namespace osm
