// thesis §3.2.1, §3.4: the names of the Trisk behavior classes, declared here once. Each part
// defines its classes under these constants and names another part's class — a plan
// fragment's step, a process it spawns, a class it looks for — by them, so a misspelt name does
// not compile. Trisk::start checks the list both ways once every part has defined its classes:
// a name here that no part defines, or a class a part defines under a name not here, is refused
// at start with the name. The lexicon names fragments by these names too (`fragment=Tap`),
// checked at start against the defined classes.
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <string_view>

namespace osm {
class BehaviorRegistry;
}

namespace osm::behaviors {

// The body schemas' coordination processes and the arm's projection (body_schemas.cpp)
inline constexpr char kArmCoordination[] = "ArmCoordination";
inline constexpr char kArmProjection[] = "ArmProjection";
inline constexpr char kCameraCoordination[] = "CameraCoordination";
inline constexpr char kFingerCoordination[] = "FingerCoordination";
inline constexpr char kHandCoordination[] = "HandCoordination";
inline constexpr char kNeckCoordination[] = "NeckCoordination";

// The contact and collision detectors, the grasp detector (contact.cpp)
inline constexpr char kGraspDetection[] = "GraspDetection";
inline constexpr char kLocationCollision[] = "LocationCollision";
inline constexpr char kTorqueCollision[] = "TorqueCollision";
inline constexpr char kTouchContact[] = "TouchContact";

// Segmentation and the visual trackers (visual_tracking.cpp)
inline constexpr char kSegmentation[] = "Segmentation";
inline constexpr char kVisualTracker[] = "VisualTracker";

// An object schema's coordination, categorizers, transform and mean shift (object_schemas.cpp)
inline constexpr char kColorCategorizer[] = "ColorCategorizer";
inline constexpr char kCoordinateTransform[] = "CoordinateTransform";
inline constexpr char kMeanShift[] = "MeanShift";
inline constexpr char kObjectCoordination[] = "ObjectCoordination";
inline constexpr char kShapeCategorizer[] = "ShapeCategorizer";
inline constexpr char kSizeCategorizer[] = "SizeCategorizer";

// The touch trackers (touch_tracking.cpp)
inline constexpr char kProvisionalTouchTracker[] = "ProvisionalTouchTracker";
inline constexpr char kTouchTracker[] = "TouchTracker";

// Looking, hearing and speaking (looking.cpp)
inline constexpr char kHearing[] = "Hearing";
inline constexpr char kLookAtPerson[] = "LookAtPerson";
inline constexpr char kLookAtTable[] = "LookAtTable";
inline constexpr char kSpeaking[] = "Speaking";

// The arm's and hand's actions (actions.cpp)
inline constexpr char kAvoidCollision[] = "AvoidCollision";
inline constexpr char kCarryBack[] = "CarryBack";
inline constexpr char kCarryTo[] = "CarryTo";
inline constexpr char kCloseHand[] = "CloseHand";
inline constexpr char kLetGo[] = "LetGo";
inline constexpr char kLiftUp[] = "LiftUp";
inline constexpr char kLowerToRest[] = "LowerToRest";
inline constexpr char kMoveAbove[] = "MoveAbove";
inline constexpr char kMoveTo[] = "MoveTo";
inline constexpr char kMoveToPerson[] = "MoveToPerson";
inline constexpr char kMoveToSide[] = "MoveToSide";
inline constexpr char kOpenHand[] = "OpenHand";
inline constexpr char kPointFinger[] = "PointFinger";
inline constexpr char kPutDown[] = "PutDown";
inline constexpr char kRetractHome[] = "RetractHome";
inline constexpr char kShapeForGrasp[] = "ShapeForGrasp";
inline constexpr char kSpreadForGrasp[] = "SpreadForGrasp";
inline constexpr char kTapDown[] = "TapDown";
inline constexpr char kWeigh[] = "Weigh";

// Pushing and turning (manipulation.cpp)
inline constexpr char kAimTurn[] = "AimTurn";
inline constexpr char kLocateAlong[] = "LocateAlong";
inline constexpr char kPush[] = "Push";
inline constexpr char kPushFinger[] = "PushFinger";
inline constexpr char kPushTo[] = "PushTo";
inline constexpr char kSeeTurned[] = "SeeTurned";
inline constexpr char kTurn[] = "Turn";
inline constexpr char kTurnHeld[] = "TurnHeld";

// Place schemas and the fragments that use them (places.cpp)
inline constexpr char kLocate[] = "Locate";
inline constexpr char kLocateBetween[] = "LocateBetween";
inline constexpr char kLowerAt[] = "LowerAt";
inline constexpr char kMove[] = "Move";
inline constexpr char kMoveBetween[] = "MoveBetween";
inline constexpr char kMoveUnder[] = "MoveUnder";
inline constexpr char kPlaceCoordination[] = "PlaceCoordination";
inline constexpr char kPutAt[] = "PutAt";
inline constexpr char kTouchWith[] = "TouchWith";

// The conditions, plan fragments and reaction controls of the requests (plans.cpp)
inline constexpr char kAllowFingerContact[] = "AllowFingerContact";
inline constexpr char kAtLocation[] = "AtLocation";
inline constexpr char kAtObject[] = "AtObject";
inline constexpr char kDescribeHeavy[] = "DescribeHeavy";
inline constexpr char kDescribeLight[] = "DescribeLight";
inline constexpr char kExplore[] = "Explore";
inline constexpr char kGrasp[] = "Grasp";
inline constexpr char kGraspFromSide[] = "GraspFromSide";
inline constexpr char kGroup[] = "Group";
inline constexpr char kGrouped[] = "Grouped";
inline constexpr char kHandClear[] = "HandClear";
inline constexpr char kHandEmpty[] = "HandEmpty";
inline constexpr char kHandMe[] = "HandMe";
inline constexpr char kHeldAt[] = "HeldAt";
inline constexpr char kIsGrasping[] = "IsGrasping";
inline constexpr char kLift[] = "Lift";
inline constexpr char kLook[] = "Look";
inline constexpr char kLookingAtTable[] = "LookingAtTable";
inline constexpr char kMoveObjectTo[] = "MoveObjectTo";
inline constexpr char kMoveToObject[] = "MoveToObject";
inline constexpr char kPickUp[] = "PickUp";
inline constexpr char kRelease[] = "Release";
inline constexpr char kSetDown[] = "SetDown";
inline constexpr char kSetHeavy[] = "SetHeavy";
inline constexpr char kSetLight[] = "SetLight";
inline constexpr char kTakeOffered[] = "TakeOffered";
inline constexpr char kTap[] = "Tap";
inline constexpr char kWithdrawOnContact[] = "WithdrawOnContact";

// The language and reference processes (language.cpp)
inline constexpr char kAwaitReferent[] = "AwaitReferent";
inline constexpr char kLanguage[] = "Language";
inline constexpr char kLookForReferent[] = "LookForReferent";
inline constexpr char kReference[] = "Reference";

// Every name above.
// clang-format off
inline constexpr std::array<std::string_view, 92> kTriskClasses = {
    kArmCoordination, kArmProjection, kCameraCoordination, kFingerCoordination, kHandCoordination,
    kNeckCoordination, kGraspDetection, kLocationCollision, kTorqueCollision, kTouchContact,
    kSegmentation, kVisualTracker, kColorCategorizer, kCoordinateTransform, kMeanShift,
    kObjectCoordination, kShapeCategorizer, kSizeCategorizer, kProvisionalTouchTracker,
    kTouchTracker, kHearing, kLookAtPerson, kLookAtTable, kSpeaking, kAvoidCollision, kCarryBack,
    kCarryTo, kCloseHand, kLetGo, kLiftUp, kLowerToRest, kMoveAbove, kMoveTo, kMoveToPerson,
    kMoveToSide, kOpenHand, kPointFinger, kPutDown, kRetractHome, kShapeForGrasp, kSpreadForGrasp,
    kTapDown, kWeigh, kAimTurn, kLocateAlong, kPush, kPushFinger, kPushTo, kSeeTurned, kTurn,
    kTurnHeld, kLocate, kLocateBetween, kLowerAt, kMove, kMoveBetween, kMoveUnder,
    kPlaceCoordination, kPutAt, kTouchWith, kAllowFingerContact, kAtLocation, kAtObject,
    kDescribeHeavy, kDescribeLight, kExplore, kGrasp, kGraspFromSide, kGroup, kGrouped, kHandClear,
    kHandEmpty, kHandMe, kHeldAt, kIsGrasping, kLift, kLook, kLookingAtTable, kMoveObjectTo,
    kMoveToObject, kPickUp, kRelease, kSetDown, kSetHeavy, kSetLight, kTakeOffered, kTap,
    kWithdrawOnContact, kAwaitReferent, kLanguage, kLookForReferent, kReference};
// clang-format on

// The check Trisk::start runs once its parts have defined their classes — those of `registry`
// from the `first`-th on: each one's name is in `declared`, and (when `all_parts`: a planner was
// given, so the parts that plan defined theirs) each name in `declared` is defined. Throws a
// LogicError naming the class.
void check_declared_classes(const BehaviorRegistry& registry, std::size_t first,
                            std::span<const std::string_view> declared, bool all_parts);

}  // namespace osm::behaviors
