// thesis §4.7.1 "Object-Directed Actions": the motions the arm and hand actions are made of —
// one arm move watched to its end, a straight move in short steps, a reach from above, home out of
// the camera's view, a wait for vision to locate an object anew — and what they read of the hand
// (the grasp's object, the load it carries, a fingertip's contact). Each motion commands the HAL
// only while its process holds the arm (or the hand), and stops the arm if its frame is destroyed
// mid-move (the action was cancelled or lost the arm).
#pragma once
#include <functional>

#include "behaviors/trisk.hpp"

namespace osm::behaviors {

// Stops the arm's command if it is still the one issued when the action's frame is destroyed
// (the action was cancelled or lost the arm).
struct StopArmOnExit {
  hal::Arm& arm;
  std::uint64_t command;
  ~StopArmOnExit() {
    if (arm.command().id == command && arm.command().running()) arm.stop("interrupted");
  }
};

// Whether the hand's grasp holds `obj`.
bool holding(const Trisk& t, SchemaId obj);
// The vertical force on the fingertips: the weight of what hangs in the grip.
double vertical_load(const Trisk& t);
// The weight hanging in the grip (N): what the fingertips are pulled down by, negative once what
// they hold is pressed onto something.
double hanging_load(const Trisk& t);
// The tool's height at which the hand — and `carried`, if it holds that — passes `clear_margin`
// over every object the robot believes stands within `clear_reach` of the straight way from
// `from` to `to` (its top: its support and twice its centre's height over it), and at least
// `floor`.
double clear_height(const Trisk& t, const BeliefContext& b, const Eigen::Vector3d& from,
                    const Eigen::Vector3d& to, SchemaId carried, double floor);
// Whether a fingertip feels more than `touch_contact`.
bool any_contact(const Trisk& t);
// The object's width as vision saw it (its length for a block: the longer side).
double seen_width(const BeliefContext& b, SchemaId obj);

// A joint that reads nothing (a fault) may come back: a motion waits for it up to `reading_wait`.
Behavior AwaitArmReadings(ProcessRef self, Trisk* t);
// A move's time in the manner asked for ("slowly", "quickly"): scaled by the engine's
// `kMoveTimeScale` parameter, which the language sets for the request it makes (traced).
SimTime paced(ProcessRef self, SimTime duration);
// What ends a motion early, done (what the hand carries has come to rest on something; a pushing
// fingertip presses too hard). A motion is given a pointer to one its caller keeps (nullptr:
// none), not a copy of a closure in the co_await expression (DESIGN: g++ 12 destroys such a
// temporary twice).
using StopWhen = std::function<bool()>;
// One arm motion to `target`; with `held` set it fails as soon as that object leaves the grasp;
// with `stop` set it ends early, done, once that holds.
Behavior MoveArm(ProcessRef self, Trisk* t, hal::Pose target, SimTime duration, SchemaId held,
                 const StopWhen* stop = nullptr);
// A straight move of the tool to `target`, in steps of at most `straight_step` (each a short
// joint-space move from where the arm is, so that the wrist cannot swing over to another
// solution on the way and tip what the hand holds).
Behavior MoveStraight(ProcessRef self, Trisk* t, hal::Pose target, SimTime duration, SchemaId held,
                      const StopWhen* stop = nullptr);
// The tool kept as it is, moved to `to`.
hal::Pose moved_to(const hal::Pose& from, const Eigen::Vector3d& to);
// The tool's turn about the vertical.
double yaw_of(const hal::Pose& p);
// To a pose at `to` from above: up first when the hand is low and far from it (so it does not
// sweep the table), across at the approach height or over what is under the way (clear_height),
// then down.
Behavior Reach(ProcessRef self, Trisk* t, Eigen::Vector3d to, double yaw, SchemaId held);
// Waits up to `look_again` for vision to locate the process's first bound object anew (after
// `since`).
Behavior LookAgain(ProcessRef self, Trisk* t, Tick since);
// Home, out of the camera's view of the table: up first, to the approach height or over what is
// under the hand. A retraction that loses the arm (the collision reaction takes it) is
// suspended, not failed: when it has the arm again it goes on home.
Behavior RetractHome(ProcessRef self, Trisk* t);
// Waits for a hand command to end.
Behavior AwaitHand(const hal::CommandState& c);

}  // namespace osm::behaviors
