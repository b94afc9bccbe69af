// thesis §3.4.3, §3.5.2: why a behavior failed, as a value. A plan fragment fails because a step's
// child failed, which failed because its own child did, …; the chain is kept as values (each
// failure holds its cause), and `words` is the one place that turns it into text — the trace's
// `reason` fields and what the robot says are both made from it. What to say is decided from the
// value: the innermost failure's kind and code, never by reading the words back.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

namespace osm {

struct Failure {
  enum class Kind : std::uint8_t {
    Said,           // the behavior's own words: "the hand does not hold it"
    Reply,          // words for the person, said as they are: "I can't find the red circle"
    Cancelled,      // ended by another: its words ("condition became true", "owner finished")
    LostResource,   // preempted: `text` is the resource
    Exception,      // `text` is what the exception said
    ChildFailed,    // `text` is the child's class; `cause` its failure
    ChildVanished,  // `number` is the child's process id
    NoPlan,         // no plan for the condition `text`; `cause` the last try's failure, if any
    Step,           // a plan fragment's step `number` failed; `cause` is why
  };
  Kind kind = Kind::Said;
  std::string text;
  std::int64_t number = 0;
  // What the behaviors mean by it, for them to decide on (their own codes; 0: none).
  std::uint16_t code = 0;
  std::shared_ptr<const Failure> cause;

  static Failure said(std::string words, std::uint16_t code = 0) {
    return {Kind::Said, std::move(words), 0, code, nullptr};
  }
  static Failure reply(std::string words) { return {Kind::Reply, std::move(words), 0, 0, nullptr}; }
  static Failure cancelled(std::string words, std::uint16_t code = 0) {
    return {Kind::Cancelled, std::move(words), 0, code, nullptr};
  }
  static Failure lost_resource(std::string resource) {
    return {Kind::LostResource, std::move(resource), 0, 0, nullptr};
  }
  static Failure exception(std::string what) {
    return {Kind::Exception, std::move(what), 0, 0, nullptr};
  }
  static Failure child_failed(std::string cls, Failure why) {
    return {Kind::ChildFailed, std::move(cls), 0, 0,
            std::make_shared<const Failure>(std::move(why))};
  }
  static Failure child_vanished(std::int64_t pid) {
    return {Kind::ChildVanished, {}, pid, 0, nullptr};
  }
  static Failure no_plan(std::string condition, std::shared_ptr<const Failure> last_try) {
    return {Kind::NoPlan, std::move(condition), 0, 0, std::move(last_try)};
  }
  static Failure step(std::int64_t step, Failure why) {
    return {Kind::Step, {}, step, 0, std::make_shared<const Failure>(std::move(why))};
  }
};

// The failure in words, its causes inside: "step 2: LiftUp failed: it slipped out of the hand",
// "no plan for HeldAt; the last try: Grasp failed: lost resource hand", "exception: …".
std::string words(const Failure& f);

// The failure at the end of the chain, what went wrong first: for the examples above, "it slipped
// out of the hand" and "lost resource hand". A plan with no last try is its own innermost.
const Failure& innermost(const Failure& f);

}  // namespace osm
