// thesis §3.4.1–3.4.2: primary motivations. Each examines the belief context every tick and
// instantiates and supports processes: directly (priority straight to an action) or
// deliberatively (priority to a condition or plan fragment that the planner expands). The
// scores live in one place, MotivationScores.
#pragma once
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "engine/base/ids.hpp"
#include "engine/base/time.hpp"
#include "engine/core/failure.hpp"

namespace osm {

class Planning;

struct MotivationScores {
  double collision = 0.95;          // very high
  double curiosity = 0.1;           // very low
  double social = 0.6;              // moderate: requested actions (thesis §4.10)
  double social_description = 0.7;  // descriptions of objects (thesis §4.10)
};

class Motivation {
 public:
  virtual ~Motivation() = default;
  virtual std::string_view name() const = 0;
  // Called at the start of every priority stage.
  virtual void examine(Planning& planning) = 0;
  // A root this motivation supported has ended: its condition became true (achieved), or its
  // process finished (achieved = its outcome), or it could not be planned.
  virtual void root_ended(Planning& planning, ProcessId root, bool achieved,
                          const Failure& why) = 0;
};

// Reads the `field` entries of every unbound process's history; each new one gets a
// `response` action supported with the collision score (direct pathway) — one at a time, and
// what is written while a response runs is taken as answered by it.
class CollisionMotivation : public Motivation {
 public:
  CollisionMotivation(std::string field, std::string response)
      : field_(std::move(field)), response_(std::move(response)) {}
  std::string_view name() const override { return "collision"; }
  void examine(Planning& planning) override;
  void root_ended(Planning&, ProcessId root, bool, const Failure&) override;

 private:
  std::string field_, response_;
  Tick answered_ = -1;
  ProcessId active_ = kNoProcess;
};

// Explores every object schema once, oldest first, one at a time: supports `explore` (a plan
// fragment with one object slot) with the curiosity score (deliberative pathway). With `take`,
// also: while the robot is idle (no root at all), a new `offered` entry in an unbound
// process's history (an object pressed into the hand, thesis §4.7.1) gets `take` (no slots)
// with the curiosity score.
class CuriosityMotivation : public Motivation {
 public:
  explicit CuriosityMotivation(std::string explore, std::string take = {}, std::string offered = {})
      : explore_(std::move(explore)), take_(std::move(take)), offered_(std::move(offered)) {}
  std::string_view name() const override { return "curiosity"; }
  void examine(Planning& planning) override;
  void root_ended(Planning&, ProcessId root, bool, const Failure&) override;
  bool explored(SchemaId s) const { return explored_.contains(s); }

 private:
  std::string explore_, take_, offered_;
  std::set<SchemaId> explored_;
  ProcessId active_ = kNoProcess, taking_ = kNoProcess;
  SchemaId target_ = kNoSchema;
  Tick offer_answered_ = -1;
};

// Requests from the person (the language perspective makes them): each is a root supported
// with the social score until it ends; the results are kept for the caller.
class SocialMotivation : public Motivation {
 public:
  struct Result {
    ProcessId root;
    bool achieved;
    Failure why;  // when not achieved
  };
  std::string_view name() const override { return "social"; }
  void examine(Planning&) override {}
  void root_ended(Planning&, ProcessId root, bool achieved, const Failure& why) override;

  ProcessId request(Planning& planning, std::string_view cls, std::vector<SchemaId> bindings,
                    bool description = false);
  const std::vector<Result>& results() const { return results_; }

 private:
  std::vector<Result> results_;
};

}  // namespace osm
