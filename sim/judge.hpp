// Judging a scenario run (thesis chapter 5: what each interaction must show): the ground truth
// and the robot's belief, tick by tick, against the scenario's event triggers and expectations.
// Only the runner reads the ground truth; no behavior, planner or parser does.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "sim/judgement.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_world.hpp"

namespace osm::sim {

// A number as the judge's observations and the narrative print it.
std::string fixed(double v, int digits = 3);

class Judge {
 public:
  // `truth` and `engine` are read as the run goes; both outlive the judge.
  Judge(const Scenario& scenario, const GroundTruth& truth, const Engine& engine);
  ~Judge();
  Judge(const Judge&) = delete;
  Judge& operator=(const Judge&) = delete;

  // What the world did up to `now_s`: where each object came to rest, how high it rose, what
  // the hand touched first. Before the first tick and after each.
  void observe(double now_s);
  // Whether an event's trigger holds now; `previous_fired_s`: when the event before it in the
  // file fired (the start for the first; none while it has not).
  bool triggered(const Trigger& t, double now_s, std::optional<double> previous_fired_s) const;
  // After a tick: each expectation whose window is open and that holds now is met, and what met
  // it is kept.
  void check(double now_s);
  // At the end: every expectation's result, with what was observed.
  std::vector<ExpectationResult> results() const;
  // What the hand touched first, in order, and when.
  std::vector<Touch> touches() const;
  // What fell off the table, in order, and when.
  std::vector<Fall> falls() const;

 private:
  struct Watch;
  // Whether the expectation's condition holds now, and what was observed.
  static bool holds(const Expectation& x, const Watch& w, std::string& observed);

  const Scenario& scenario_;
  std::unique_ptr<Watch> watch_;
  std::vector<bool> seen_;  // held at some point in its window
  std::vector<std::string> observed_;
};

}  // namespace osm::sim
