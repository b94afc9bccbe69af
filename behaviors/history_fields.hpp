// thesis §3.2.3, §4.4–4.7: the fields of the interaction histories the Trisk behaviors share —
// every one a behavior process writes, the kind of value it holds and what it means, declared
// here once. Processes talk through these (the belief context), never past it, and name them by
// the typed handles below (`kHeld` is a Field<bool>): a handle whose name or type is not in the
// table does not compile, and writing or reading a value of another type does not compile. The
// lexicon's description words and questions name fields by these names, and Trisk::start
// refuses a name not here or of a type the language cannot read (a misspelt field in the
// language data fails at start, naming its line). The `history_fields` test runs scenarios and
// checks every field written is here, with its type. A vector field may also hold the text
// "unknown": a tracker that lost its object says so (thesis §4.6). Beside these, the planner
// records whether each condition held as `condition.NAME` (kConditionField,
// engine/planning/plan_fragment.hpp).
#pragma once
#include <array>
#include <string>
#include <string_view>

#include "engine/belief/field.hpp"

namespace osm::behaviors {

struct HistoryField {
  std::string_view name;
  FieldType type;
  std::string_view meaning;
};

inline constexpr std::array<HistoryField, 48> kHistoryFields = {{
    // object schemas: what the camera sees (visual tracking, the top-face cues)
    {"visual_location", FieldType::Vector, "where on the table the camera sees it (m)"},
    {"visual_position", FieldType::Vector, "its region's centre in the image (pixels)"},
    {"visual_extent", FieldType::Vector, "its region's width and height in the image (pixels)"},
    {"visual_size", FieldType::Number, "its region's area (pixels)"},
    {"visual_color", FieldType::Text, "the colour class of its region"},
    {"visual_width", FieldType::Number, "its width on the table (m)"},
    {"visual_length", FieldType::Number, "its length on the table (m)"},
    {"visual_height", FieldType::Number, "its height above the table (m)"},
    {"visual_yaw", FieldType::Number, "its turn about the vertical (rad)"},
    {"visual_sides", FieldType::Number, "the share of its region that is side faces"},
    {"visual_squareness", FieldType::Number, "how well a square fits its top face"},
    {"meanshift_position", FieldType::Vector, "where the mean-shift tracker holds it (pixels)"},
    {"meanshift_confidence", FieldType::Number, "the tracker's confidence"},
    // object schemas: what touch and the hand found
    {"touch_location", FieldType::Vector, "where the fingertips met it (m)"},
    {"touch_height", FieldType::Number, "how high above its support a tap met it (m)"},
    {"held", FieldType::Flag, "the hand holds it"},
    {"not_in_hand", FieldType::Flag, "vision saw it far from the hand that was to hold it"},
    {"support", FieldType::Number, "the height it rests at when on another object (m)"},
    {"turn_goal", FieldType::Number, "the visual_yaw a turn is to leave it at (rad, modulo 90°)"},
    {"pushed_to", FieldType::Vector, "where a push left it, looked for there until seen (m)"},
    {"moved_from", FieldType::Vector, "where it rested when the hand last lifted or pushed it (m)"},
    {"load", FieldType::Number, "the arm's extra torque while lifting it"},
    // object schemas: the reconciled location and the categories (the reference processes read
    // these)
    {"location", FieldType::Vector, "where the robot believes it is (m)"},
    {"color", FieldType::Text, "its colour category"},
    {"size", FieldType::Text, "its size category"},
    {"shape", FieldType::Text, "its shape category"},
    {"weight", FieldType::Text, "heavy or light, found by lifting"},
    // body schemas
    {"joints", FieldType::Vector, "the arm's or hand's joint angles (rad)"},
    {"tool", FieldType::Vector, "the hand's tool frame: position and axes"},
    {"touch", FieldType::Vector, "a fingertip's force (N) and, in contact, its point (m)"},
    {"angles", FieldType::Vector, "the neck's pan and tilt (rad)"},
    {"pose", FieldType::Vector, "the camera's pose"},
    {"image_zone", FieldType::Vector, "the image rectangle the arm hides"},
    {"grasping", FieldType::Flag, "the hand's grasp holds something"},
    {"grasp_point", FieldType::Vector, "where the grasp closed (m)"},
    // the contact processes (unbound)
    {"contact", FieldType::Vector, "a fingertip began to touch something, there (m)"},
    {"inside_contact", FieldType::Vector, "a fingertip was pushed outwards, there (m)"},
    {"collision", FieldType::Vector, "the arm or hand collided, there (m)"},
    {"collision_with", FieldType::Text, "what the collision volumes met"},
    {"residual", FieldType::Number, "the joint torque residual that made a collision (N m)"},
    {"regions", FieldType::Vector, "the segmented regions of the last frame"},
    // speech
    {"heard", FieldType::Text, "an utterance heard"},
    {"say", FieldType::Text, "an utterance to speak (Speaking says each in order)"},
    {"said", FieldType::Text, "an utterance spoken"},
    {"understood", FieldType::Text, "the parse of an utterance acted on"},
    {"referents", FieldType::Vector, "the object schemas the last utterance referred to (ids)"},
    {"fault", FieldType::Text, "a fault in reading an utterance (the robot goes on hearing)"},
    {"not_understood", FieldType::Text, "an utterance that could not be acted on"},
}};

// The field named so, or nullptr.
constexpr const HistoryField* history_field(std::string_view name) {
  for (const HistoryField& f : kHistoryFields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

// The handle of a field in the table, of the type the table gives it; any other name or type
// is not a constant expression, so a handle that disagrees with the table does not compile.
// (By index and value, no pointer: g++ 12 with -fsanitize=undefined does not evaluate a pointer
// comparison at compile time.)
template <FieldValue T>
consteval Field<T> declared(std::string_view name) {
  for (std::size_t i = 0; i < kHistoryFields.size(); ++i) {
    if (kHistoryFields[i].name != name) continue;
    if (kHistoryFields[i].type != Field<T>::type) throw "a history field of another type";
    return Field<T>{name};
  }
  throw "not a history field";
}

inline constexpr Field<Vector> kVisualLocation = declared<Vector>("visual_location");
inline constexpr Field<Vector> kVisualPosition = declared<Vector>("visual_position");
inline constexpr Field<Vector> kVisualExtent = declared<Vector>("visual_extent");
inline constexpr Field<double> kVisualSize = declared<double>("visual_size");
inline constexpr Field<std::string> kVisualColor = declared<std::string>("visual_color");
inline constexpr Field<double> kVisualWidth = declared<double>("visual_width");
inline constexpr Field<double> kVisualLength = declared<double>("visual_length");
inline constexpr Field<double> kVisualHeight = declared<double>("visual_height");
inline constexpr Field<double> kVisualYaw = declared<double>("visual_yaw");
inline constexpr Field<double> kVisualSides = declared<double>("visual_sides");
inline constexpr Field<double> kVisualSquareness = declared<double>("visual_squareness");
inline constexpr Field<Vector> kMeanshiftPosition = declared<Vector>("meanshift_position");
inline constexpr Field<double> kMeanshiftConfidence = declared<double>("meanshift_confidence");
inline constexpr Field<Vector> kTouchLocation = declared<Vector>("touch_location");
inline constexpr Field<double> kTouchHeight = declared<double>("touch_height");
inline constexpr Field<bool> kHeld = declared<bool>("held");
inline constexpr Field<bool> kNotInHand = declared<bool>("not_in_hand");
inline constexpr Field<double> kSupport = declared<double>("support");
inline constexpr Field<double> kTurnGoal = declared<double>("turn_goal");
inline constexpr Field<Vector> kPushedTo = declared<Vector>("pushed_to");
inline constexpr Field<Vector> kMovedFrom = declared<Vector>("moved_from");
inline constexpr Field<double> kLoad = declared<double>("load");
inline constexpr Field<Vector> kLocation = declared<Vector>("location");
inline constexpr Field<std::string> kColor = declared<std::string>("color");
inline constexpr Field<std::string> kSize = declared<std::string>("size");
inline constexpr Field<std::string> kShape = declared<std::string>("shape");
inline constexpr Field<std::string> kWeight = declared<std::string>("weight");
inline constexpr Field<Vector> kJoints = declared<Vector>("joints");
inline constexpr Field<Vector> kTool = declared<Vector>("tool");
inline constexpr Field<Vector> kTouch = declared<Vector>("touch");
inline constexpr Field<Vector> kAngles = declared<Vector>("angles");
inline constexpr Field<Vector> kPose = declared<Vector>("pose");
inline constexpr Field<Vector> kImageZone = declared<Vector>("image_zone");
inline constexpr Field<bool> kGrasping = declared<bool>("grasping");
inline constexpr Field<Vector> kGraspPoint = declared<Vector>("grasp_point");
inline constexpr Field<Vector> kContact = declared<Vector>("contact");
inline constexpr Field<Vector> kInsideContact = declared<Vector>("inside_contact");
inline constexpr Field<Vector> kCollision = declared<Vector>("collision");
inline constexpr Field<std::string> kCollisionWith = declared<std::string>("collision_with");
inline constexpr Field<double> kResidual = declared<double>("residual");
inline constexpr Field<Vector> kRegions = declared<Vector>("regions");
inline constexpr Field<std::string> kHeard = declared<std::string>("heard");
inline constexpr Field<std::string> kSay = declared<std::string>("say");
inline constexpr Field<std::string> kSaid = declared<std::string>("said");
inline constexpr Field<std::string> kUnderstood = declared<std::string>("understood");
inline constexpr Field<Vector> kReferents = declared<Vector>("referents");
inline constexpr Field<std::string> kFault = declared<std::string>("fault");
inline constexpr Field<std::string> kNotUnderstood = declared<std::string>("not_understood");

}  // namespace osm::behaviors
