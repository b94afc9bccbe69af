// thesis §3.4: the planning perspective — primary motivations, plan hierarchies of conditions and
// plan fragments, priority flow, backchaining by the planner, prediction of success rates from
// the outcome statistics, and revision of a running hierarchy.
//
// Every tick, at the engine's priority stage (assign_priorities):
//   1. each motivation examines the belief context and may support new roots
//   2. the hierarchies are revised: a condition that became true stops its child (§3.4.6); a
//      failed or finished child is discarded so its condition re-plans; a child running more than
//      `overtime_factor` × its predicted time is stopped and counted a failure; a root whose
//      condition holds, or whose process ended, is removed and its motivation told
//   3. priority flows from each root's support down: a condition with a child passes all of it
//      to the child, a plan fragment to every child of its current step; only leaves keep any
//   4. the planner's priority becomes the highest score held by an unsatisfied condition
// The planner process (resource `planner`) then runs one cycle in the resume stage: it first
// checks each condition with a running child for a clearly better suggestion — one whose
// expected time to success t_r is `replace_ratio` times shorter (a new attribute changes the
// predictions at once) — then backchains the unsatisfied childless condition with the
// highest priority (ties: lowest process id) — the suggestion with the highest priority × k
// (ties: fragment classes in definition order, then bindings in schema-id order, the child that
// last failed at the condition last) is instantiated and attached.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/planning/motivation.hpp"
#include "engine/planning/plan_fragment.hpp"
#include "engine/planning/prediction.hpp"

namespace osm {

class OutcomeStore;

struct PlanningConfig {
  MotivationScores scores;
  PredictionConfig prediction;
  double replace_ratio =
      1.5;  // a suggestion replaces a running child whose t_r is this many times its own
  double overtime_factor = 3.0;  // a child running this many times its predicted time is stopped
  double min_adjusted_priority = 1e-3;  // suggestions below this are not worth attaching
};

// One process in a plan hierarchy.
struct PlanNode {
  ProcessId parent = kNoProcess;
  std::vector<ProcessId> children;        // a condition's attached child; a fragment's current step
  Motivation* motivation = nullptr;       // roots: who supports it
  double support = 0;                     // roots: the motivation's score
  double flow = 0;                        // the score that reached it this tick
  bool satisfied = false;                 // conditions: the last evaluation
  bool unplannable = false;               // conditions: no suggestion worth attaching
  bool awaiting = false;                  // Resolved with no suggestion: left to its reference
  Prediction predicted;                   // fragments attached by the planner: the prediction then
  ClassId failed_cls = 0;                 // conditions: the child that last failed here, which goes
  std::vector<SchemaId> failed_bindings;  // after suggestions predicted as well as it,
  std::shared_ptr<const Failure> failed;  // and why (an unplannable condition reports it)
};

// Why a condition cannot be planned: "no plan for NAME", and the failure of the child that last
// tried, if one did ("no plan for PickUp; the last try: Lift failed: step 2: ...").
Failure unplannable(const Process& condition, const PlanNode& n);

struct Suggestion {
  ClassId cls = 0;
  std::vector<SchemaId> bindings;
  Prediction prediction;
  double adjusted = 0;  // the condition's priority × k
};

class Planning : public PriorityFlow {
 public:
  explicit Planning(Engine& engine, PlanningConfig config = {});
  ~Planning() override;
  Planning(const Planning&) = delete;
  Planning& operator=(const Planning&) = delete;

  Engine& engine() { return engine_; }
  const PlanningConfig& config() const { return config_; }
  // The built-in condition that a reference schema has resolved (thesis §3.5.1).
  static constexpr std::string_view kResolved = "Resolved";

  // --- declarations
  const BehaviorClass& define(ConditionClass cls);
  const BehaviorClass& define(PlanFragmentClass cls);
  // The one-action fragment of a simple action (thesis §3.4.3): its preconditions, then the
  // action; named NAME.
  const BehaviorClass& wrap_action(std::string name, std::string action,
                                   std::vector<BindingSlot> slots, Step preconditions,
                                   std::vector<SlotMapping> effects);
  // A reaction-control class: while it holds priority it sets `parameter` to `value`, and
  // restores the default when it loses priority or ends (thesis §3.4.7).
  const BehaviorClass& define_reaction_control(std::string name, std::string parameter,
                                               double value);
  // The check pass, once every class is defined: throws a LogicError naming the
  // fragment, the step and the name when a fragment's child or effect is not a defined class,
  // an effect is not a condition, or a mapping binds a different number of schemas than the
  // class has slots. (A fragment's slot names are checked when it is defined.)
  void check() const;

  // --- motivations and roots
  Motivation& add(std::unique_ptr<Motivation> motivation);
  // Instantiates a root supported by `motivation` with `score`.
  ProcessId support(Motivation& motivation, std::string_view cls, std::vector<SchemaId> bindings,
                    double score);

  // --- queries
  const PlanNode* node(ProcessId id) const;
  std::vector<ProcessId> roots() const;
  std::vector<Suggestion> suggestions(ProcessId condition) const;
  Prediction predict(ClassId fragment, std::span<const SchemaId> bindings) const;
  const OutcomeStatistics& statistics() const { return statistics_; }

  // --- learning: outcomes go to the statistics, and to the store when one is attached (every
  // outcome the store already holds is loaded into the statistics). With `involved`, only the
  // slots bound to those schemas get the outcome's attribute tuples (the baseline always does):
  // a failure is charged to what the failing step acted on — a battery slipping out of the hand
  // says nothing about the block it was to go next to.
  void attach(OutcomeStore* store);
  void record_outcome(ClassId fragment, std::span<const SchemaId> bindings, bool success,
                      double elapsed_s, std::span<const SchemaId> involved = {});

  void assign_priorities() override;

  // --- used by the generic condition, fragment and planner coroutines
  void set_satisfied(ProcessId condition, bool satisfied);
  ProcessId spawn_child(ProcessId parent, std::string_view cls, std::vector<SchemaId> bindings);
  void set_step(ProcessId fragment, std::vector<ProcessId> children);
  void drop(ProcessId id, const std::string& reason);
  enum class StepState { Waiting, Done, Failed };
  // On Failed, `reason` says why and `failed` (if given) is the child that failed.
  StepState step_state(ProcessId fragment, Failure* why, ProcessId* failed = nullptr) const;
  void plan_cycle();

 private:
  struct FragmentDecl {
    PlanFragmentClass decl;
    ClassId id;
  };
  void revise();
  void end_root(ProcessId root, bool achieved, const Failure& why);
  void flow(ProcessId id, double score);
  void attach_child(ProcessId condition, const Suggestion& s, const char* why);
  void forget(ProcessId id);
  double elapsed_s(const Process& p) const;
  // Whether `condition` (class and bindings) is among the effects `fragment` declares.
  bool makes_true(const Process& fragment, const Process& condition) const;
  // The attribute and id lookup tuples of a fragment bound to `bindings` (thesis §3.4.4); `ids`
  // holds the strings the id tuples view.
  void lookup_keys(ClassId fragment, std::span<const SchemaId> bindings,
                   std::vector<OutcomeKey>& keys, std::vector<std::string>& ids) const;

  Engine& engine_;
  PlanningConfig config_;
  OutcomeStatistics statistics_;
  OutcomeStore* store_ = nullptr;
  std::vector<std::unique_ptr<Motivation>> motivations_;
  std::vector<std::unique_ptr<ConditionClass>> conditions_;
  std::vector<std::unique_ptr<FragmentDecl>> fragments_;  // definition order
  std::map<ClassId, const FragmentDecl*> fragment_by_class_;
  std::map<ProcessId, PlanNode> nodes_;  // id order
  ProcessId planner_ = kNoProcess;
  std::vector<ProcessId> scratch_ids_;
  mutable std::vector<OutcomeKey> scratch_keys_;
  mutable std::vector<std::string> scratch_ids_text_;
};

// The schemas a child or effect gets from a fragment's bindings (thesis §3.4.3: "each plan
// fragment subclass includes a specification of how to bind its schemas to its children").
std::vector<SchemaId> map_slots(const SlotMapping& m, std::span<const SchemaId> from,
                                const std::vector<BindingSlot>& slots);

}  // namespace osm
