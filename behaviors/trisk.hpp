// thesis chapter 4: the Trisk instance of the Object Schema Model — the behavior classes that
// turn the robot's senses into schemas and its schemas into action, over the HAL only. One
// Trisk object is what the processes share beside the histories, each part with its writer:
// the ids start() makes (frozen once it returns: ids()); the segmentation module (written by
// Segmentation and, each its own track, the visual trackers: vision_to_write); the mean-shift
// module (used by the process holding its "meanshift" resource: the engine's arbitration); the
// grasp (written by the grasp detector only: grasp_to_write); the read-only models (models.hpp,
// shared between instances). A process that poses collision volumes owns its own. It outlives
// the engine's processes. What else the processes tell each other goes through the interaction
// histories: what is heard (Hearing's "heard"), to be said (Language's "say") and said
// (Speaking's "said"), a hand that holds something other than its object (the object's
// "not_in_hand").
#pragma once
#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "behaviors/discourse.hpp"
#include "behaviors/meaning.hpp"
#include "behaviors/models.hpp"
#include "behaviors/vision/mean_shift.hpp"
#include "behaviors/vision/vision.hpp"
#include "engine/core/awaitables.hpp"
#include "engine/core/engine.hpp"
#include "engine/planning/planning.hpp"
#include "hal/robot.hpp"

namespace osm::behaviors {

class Trisk {
 public:
  Trisk(Engine& engine, hal::Robot robot, std::shared_ptr<const TriskModels> models);

  // Defines the behavior classes and starts the always-on processes: the body schemas,
  // segmentation, hearing and speaking, looking at the table, and the contact, collision and
  // grasp detectors; with `planning`, also the conditions and plan fragments of §4.9, the
  // primary motivations named in `motivations` (collision, curiosity, social) and the language
  // processes (§3.5).
  void start(Planning* planning = nullptr, const std::vector<std::string>& motivations = kAll);
  static inline const std::vector<std::string> kAll = {"collision", "curiosity", "social"};

  // What the grasp-detection process sees (§4.7.1): whether the fingertips hold something, since
  // when, where (the mean of the contact points) and which object schema it is, if known. The
  // grasp detector (GraspDetection) is its one writer; the rest read it through grasp().
  struct Grasp {
    bool holding = false;
    Tick since = -1;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    // Where the tool was when the grasp began (PutDown returns to its height; CarryBack over it).
    Eigen::Vector3d tool_at = Eigen::Vector3d::Zero();
    bool detached = false;  // taken from its object by the coordination (§4.8): known real
    SchemaId target = kNoSchema;
  };

  // What start() makes and is given, frozen once it returns: the body schemas (§3.3.3), the
  // unbound processes whose histories or state the others read, the planner and the social
  // motivation the language asks (none without a planner).
  struct Ids {
    SchemaId arm_schema = kNoSchema, hand_schema = kNoSchema, neck_schema = kNoSchema,
             camera_schema = kNoSchema;
    std::array<SchemaId, 3> finger_schemas{};
    std::vector<ProcessId> contact_sources;  // the unbound contact and collision detectors
    ProcessId grasp_detector = kNoProcess;
    // What is heard, to be said and said.
    ProcessId hearing = kNoProcess, language = kNoProcess, speaking = kNoProcess;
    Planning* planning = nullptr;
    SocialMotivation* social = nullptr;  // requests from the person
  };
  const Ids& ids() const { return ids_; }

  Engine& engine;
  hal::Robot robot;
  // The models, read-only (models.hpp), and each by the name the processes use.
  const std::shared_ptr<const TriskModels> models;
  const PerceptionConfig& config;
  const ActionConfig& actions;
  const vision::ColorModel& colors;
  const vision::ShapeModel& shapes;
  const Parser& parser;  // the language perspective's grammar and lexicon (§3.5)
  // The one mean-shift module (§4.5.3), used only by the MeanShift process holding the
  // "meanshift" resource.
  vision::MeanShiftTracker mean_shift;
  // The collision volumes' indices of the arm's and hand's joints (each process that poses the
  // volumes owns its own: hal::CollisionVolumes(robot.model)).
  const std::vector<int> arm_joints, hand_joints;

  // The segmentation module (§4.7.2), which every vision process reads. Its writers: Segmentation
  // (each frame, and a track for each region no tracker claims) and each VisualTracker, for its
  // own track only; anyone else gets PermissionError from vision_to_write.
  const vision::Vision& vision() const { return vision_; }
  vision::Vision& vision_to_write(ProcessRef writer);

  const Grasp& grasp() const { return grasp_; }
  // The grasp to write, for its one writer: anyone but the grasp detector gets PermissionError
  // (which fails that process).
  Grasp& grasp_to_write(ProcessRef writer);

 private:
  vision::Vision vision_;
  Ids ids_;
  Grasp grasp_;
};

// Why an action failed when its object was not where the robot believed it: the object's schema
// was deleted (it left the camera's view of the table), or a tap found nothing where it was
// seen — the failure's code (engine/core/failure.hpp), and its words. A request that fails so is
// made once more, its noun phrases resolved anew (language.cpp).
inline constexpr std::uint16_t kNotWhereSeen = 1;
inline constexpr std::string_view kObjectGone = "it is gone";
inline constexpr std::string_view kFoundNothing = "found nothing there";

// The trait of the plan fragments that close the hand on the object they are bound to (Grasp,
// GraspFromSide): while one runs, the grasp detector knows which object the hand holds.
inline constexpr std::string_view kGraspsItsObject = "grasps its object";

// The engine parameter (§3.4.7's table) that scales every arm move's time: set by the language
// for a request said with a manner ("slowly", "quickly"), unset for one without.
inline constexpr Parameter<double> kMoveTimeScale{"move_time_scale"};
// The engine parameters of a push and a turn (manipulation.cpp), set by the language for the
// request it makes, read when the push's place is located and when the turn is aimed and made:
// how far to push (m; unset: ActionConfig::push_distance, 5 cm) and by how much to turn (rad,
// counterclockwise seen from above; unset: ActionConfig::turn_angle, π/4).
inline constexpr Parameter<double> kPushDistance{"push_distance"};
inline constexpr Parameter<double> kTurnAngle{"turn_angle"};
// The contact force (N) past which a touch is a collision (contact.cpp), which the reaction
// controls AllowFingerContact and WithdrawOnContact change while the fingers are to touch.
inline constexpr Parameter<double> kTouchCollision{"touch_collision"};
// The engine parameter that makes the last "pick up" of a request a lift and a put-down where it
// was (the Token Test's "pick up": lift it, show it, put it back) rather than a hold; the hook
// that installs Trisk in a scenario run sets it from the scenario's `pick_up: show`.
inline constexpr Parameter<bool> kPickUpShows{"pick_up_shows"};

// co_await next_frame(t, seen): wait until the segmentation module has a frame newer than `seen`
// (the per-object vision processes have nothing new to read before then).
inline auto next_frame(const Trisk* t, Tick seen) {
  return until([t, seen] { return t->vision().frame_tick() > seen; });
}

// A started Trisk instance with `models`. The engine keeps it (Engine::keep) as long as its
// processes run.
std::shared_ptr<Trisk> start_trisk(Engine& engine, hal::Robot robot,
                                   std::shared_ptr<const TriskModels> models,
                                   Planning* planning = nullptr,
                                   const std::vector<std::string>& motivations = Trisk::kAll);
// The same with its models read from the files below `data` (TriskModels::load).
std::shared_ptr<Trisk> start_trisk(Engine& engine, hal::Robot robot, const std::string& data,
                                   Planning* planning = nullptr,
                                   const std::vector<std::string>& motivations = Trisk::kAll,
                                   PerceptionConfig config = {});

// Registers a behavior class whose function also gets the shared Trisk instance.
using TriskBehavior = Behavior (*)(ProcessRef, Trisk*);
void define(Trisk& trisk, BehaviorClass cls, TriskBehavior function);

// What a part of the instance is started with: the planner (none: the parts that plan define
// nothing) and the primary motivations to run; and what a part makes that the others use — the
// social motivation, which goes into the instance's ids.
struct TriskStart {
  Planning* planning = nullptr;
  const std::vector<std::string>& motivations;
  SocialMotivation* social = nullptr;
};
// The parts — each file of behaviors/meson.build's `trisk_parts` list, NAME.cpp, defines
// `void define_NAME(Trisk&, TriskStart&)`, its behavior classes (and conditions, plan
// fragments, motivations); Trisk::start calls them in the list's order (behaviors/README.md).

// The unit direction in the table plane of a place's label (places.cpp), from the robot's point
// of view: `left`/`left_of` +y, `right`/`right_of` −y, `back`/`behind` +x (away from the robot),
// `forward`/`in_front_of` −x; `beside` +y; zero for `on` and `away_from` (the place is found
// otherwise); none for another word.
std::optional<Eigen::Vector2d> place_direction(const std::string& label);

// Whether the neck's body schema says the camera looks at the table (the LookingAtTable
// condition).
bool looking_at_table(const Trisk& t, const BeliefContext& b);

}  // namespace osm::behaviors
