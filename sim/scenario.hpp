// A scenario file (YAML, read with yaml-cpp): the seed, duration, scene, optional history
// database (or the scenario whose database it starts from), timed or triggered events, and
// expectations checked against ground truth and the robot's belief. See README.md "Scenarios" for
// the format. A malformed file is refused with a ScenarioError naming the file, the line and the
// field.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/base/errors.hpp"
#include "sim/board.hpp"
#include "sim/fault.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace re2 {
class RE2;
}

namespace osm::sim {

class ScenarioError : public osm::RuntimeError {
 public:
  using osm::RuntimeError::RuntimeError;
};

// When an event fires: at a sim time, or the first tick a world condition holds.
struct Trigger {
  enum class Kind { At, HandNear, Lifted, Active, Idle } kind = Kind::At;
  double at_s = 0;      // at; idle: how long the robot has done nothing (s)
  std::string object;   // hand_near, lifted
  double within_m = 0;  // hand_near
  std::string cls;      // active: a behavior class with a running process
};

struct Event {
  Trigger when;
  enum class Kind { Say, SayAudio, AddObject, RemoveObject, MoveObject, Swap, Push, Fault };
  Kind kind = Kind::Say;
  std::string text;                   // say; say_audio: the WAV file as written
  std::string audio;                  // say_audio: that file, found beside the scenario
  ObjectSpec object;                  // add_object
  std::string id, other;              // remove/move/push: id; swap: id and other
  Eigen::Vector2d to{0, 0};           // move_object
  Eigen::Vector3d velocity{0, 0, 0};  // push
  FaultKind fault = FaultKind::CameraDropout;
  double duration_s = 0;  // a fault lasts this long from when the event fires
  std::string joint;      // a joint fault's joint
  int line = 0;
};

// The scenario format's name of a fault ("camera_dropout", "joint_nan", …).
const char* fault_name(FaultKind kind);

struct Expectation {
  enum class Kind {
    Touched,
    Lifted,
    Held,
    Distance,
    Relation,
    Moved,
    Said,
    Belief,
    Schemas,
    Displaced,
    Turned,
    OnTable,
    Still
  };
  Kind kind = Kind::Touched;
  bool never = false;                // negated over the whole run
  std::optional<double> within_s;    // must hold at some time up to this
  std::vector<std::string> objects;  // touched, lifted: a list; others: one or two
  bool in_order = false, only = false;
  std::optional<std::size_t> exactly;    // lifted: how many of the list (none: all of it)
  std::optional<double> max, min;        // turned: degrees; the rest: metres or counts
  std::string relation;                  // left_of, right_of, behind, in_front_of, beside, on
  std::string direction;                 // displaced: left, right, back, forward
  std::string pattern;                   // said: a regular expression (RE2 syntax)
  std::shared_ptr<const re2::RE2> said;  // the pattern, compiled when the file loads
  std::string field, value;              // belief
  int line = 0;
  std::string text;  // the expectation as written, for the report
};

struct Scenario {
  std::string file;
  std::string name;
  std::uint32_t seed = 1;
  double duration_s = 10;
  std::string history;  // path of an outcome store, relative to the file; empty: none
  // A scenario run first; this one starts from the outcome database that run writes (thesis
  // Interaction 3 starts from what Interaction 2 learned). Exclusive with `history`.
  std::shared_ptr<const Scenario> after;
  // The primary motivations the robot runs with (thesis §3.4.1).
  std::vector<std::string> motivations = {"collision", "curiosity", "social"};
  // What a "pick up" that no other request follows asks for (`pick_up:`): to hold the object up
  // (the thesis's PickUp), or, `show`, to lift it and put it down where it was (the Token Test's
  // "pick up"). The robot is told so when it is installed (Trisk's parameter kPickUpShows).
  bool pick_up_shows = false;
  // The robot: its model's name (a URDF in the models folder) and its camera.
  std::string robot = "trisk";
  int robot_line = 0;
  RenderConfig camera;
  double camera_rate_hz = 10;
  std::vector<ObjectSpec> objects;
  // A Token Test board laid out from the run's seed (scene: {board: …}), beside `objects`.
  std::optional<BoardSpec> board;
  std::vector<Event> events;
  std::vector<Expectation> expectations;
  std::uint64_t source_hash = 0;  // FNV-1a of the file's bytes
};

// How big a scenario may be. Past a limit the scenario is refused (a ScenarioError
// naming the file, the line and the limit), before anything runs; `osm run --max-objects` etc.
struct ScenarioLimits {
  std::size_t max_bytes = 1 << 20;  // the file (and each file it comes `after:`)
  std::size_t max_objects = 100;    // in the scene and added by events
  std::size_t max_events = 10000;
  std::size_t max_expectations = 1000;
};

// Whether a point is over the table top (the workcell's table, hal/workcell.hpp); if not, the
// top's extent, for the message that says so ("x 0.05 to 0.85 m, y -0.5 to 0.5 m").
bool over_table_top(const Eigen::Vector2d& p);
std::string off_table(const Eigen::Vector2d& at);  // empty when over it
// A `displaced` expectation's direction on the table, from the robot's point of view: left +y,
// right −y, back +x (away from the robot), forward −x (toward it).
std::optional<Eigen::Vector2d> direction_vector(const std::string& name);

// What is on the table at the start of a run with `seed`: the objects, then the board's tokens;
// an object `on` another placed on its top.
std::vector<ObjectSpec> scene_objects(const Scenario& scenario, std::uint32_t seed);

Scenario load_scenario(const std::string& path, const ScenarioLimits& limits = {});
Scenario parse_scenario(const std::string& text, const std::string& file,
                        const ScenarioLimits& limits = {});

}  // namespace osm::sim
