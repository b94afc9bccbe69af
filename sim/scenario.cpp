// Loading scenario files — see scenario.hpp.
#include "sim/scenario.hpp"

#include <re2/re2.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "engine/base/input_file.hpp"
#include "engine/trace/trace.hpp"
#include "hal/workcell.hpp"

namespace osm::sim {

const char* fault_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::CameraDropout: return "camera_dropout";
    case FaultKind::NoiseBurst: return "noise_burst";
    case FaultKind::ForceSpikes: return "force_spikes";
    case FaultKind::JointNaN: return "joint_nan";
    case FaultKind::JointFrozen: return "joint_frozen";
  }
  return "?";
}

namespace {

constexpr FaultKind kFaults[] = {FaultKind::CameraDropout, FaultKind::NoiseBurst,
                                 FaultKind::ForceSpikes, FaultKind::JointNaN,
                                 FaultKind::JointFrozen};

// The values a number field may take: from `lo` to `hi` in `unit` (above `lo` when `above`).
struct Range {
  double lo, hi;
  const char* unit;
  bool above = false;
  bool holds(double v) const { return (above ? v > lo : v >= lo) && v <= hi; }
  std::string text() const {
    char buf[96];
    std::snprintf(buf, sizeof buf, above ? "more than %g and at most %g%s%s" : "from %g to %g%s%s",
                  lo, hi, *unit ? " " : "", unit);
    return buf;
  }
};

// The ranges of the README's format tables: what the table holds, what the arm and the physics
// mean by a value.
// The least size and mass are what ODE can take: a radius or mass of 1e-300 is more than 0, but its
// inertia underflows to 0 and ODE refuses the body (found by tools/fuzz scenario).
constexpr Range kEdge{0.001, 0.5, "m"};     // a box's edge, a cylinder's length
constexpr Range kRadius{0.001, 0.25, "m"};  // a sphere's or cylinder's radius
constexpr Range kMass{0.001, 20, "kg"};
constexpr Range kFriction{0, 10, ""};
constexpr Range kYaw{-7, 7, "rad"};              // a turn and a bit either way
constexpr Range kSpeed{-10, 10, "m/s"};          // a push's velocity, each axis
constexpr Range kDuration{0, 86400, "s", true};  // a run: up to a day
constexpr Range kNear{0, 1, "m", true};          // hand_near's distance
constexpr Range kNoise{0, 255, ""};              // pixel noise, 0..255 units

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& what) const {
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw ScenarioError(file_ + ":" + std::to_string(line) + ": " +
                        (field.empty() ? "" : "field '" + field + "': ") + what);
  }

  // Refuses keys outside `known`, naming the first such key, and a key given twice (YAML would
  // keep the first silently).
  void only(const YAML::Node& map, const std::string& where, std::set<std::string> known) const {
    if (!map.IsMap()) fail(map, where, "expected a mapping");
    std::set<std::string> seen;
    for (const auto& kv : map) {
      if (!kv.first.IsScalar())
        fail(kv.first, where, "expected a field name, not a list or mapping");
      const std::string key = kv.first.as<std::string>();
      if (!known.contains(key)) fail(kv.first, key, "unknown field in " + where);
      if (!seen.insert(key).second) fail(kv.first, key, "given twice in one " + where);
    }
  }

  // At most one of the keys `kinds` is in `map` (`rule` says why, e.g. "an event does one
  // thing"); a second is an error naming both.
  void at_most_one(const YAML::Node& map, const char* rule,
                   std::initializer_list<const char*> kinds) const {
    const char* found = nullptr;
    for (const char* k : kinds) {
      if (!map[k]) continue;
      if (found) fail(map[k], k, std::string(rule) + "; '" + found + "' is given too");
      found = k;
    }
  }

  // A regular expression, compiled by RE2: matching takes time linear in the text, whatever the
  // pattern (std::regex backtracks — `(z|zz)+y` never returned — and recursed past the stack on
  // a long utterance), and a pattern that does not compile is an error here, with its line.
  std::shared_ptr<const re2::RE2> pattern(const YAML::Node& map, const std::string& key,
                                          const std::string& text) const {
    RE2::Options options;
    options.set_log_errors(false);
    options.set_max_mem(8 << 20);
    auto re = std::make_shared<const RE2>(text, options);
    if (!re->ok()) fail(map[key], key, "not a regular expression: " + re->error());
    return re;
  }

  // The list under `key` (none when it is not given); anything else is an error.
  YAML::Node list(const YAML::Node& map, const std::string& key) const {
    const YAML::Node n = map[key];
    if (n && !n.IsSequence() && !n.IsNull()) fail(n, key, "expected a list");
    return n;
  }

  // A finite number (NaN and infinity are refused, as no field means anything by them).
  double number(const YAML::Node& map, const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, key, "missing");
    return finite(n, key);
  }
  // A finite number in `range`.
  double number(const YAML::Node& map, const std::string& key, const Range& range) const {
    const double v = number(map, key);
    if (!range.holds(v))
      fail(map[key], key, "must be " + range.text() + ", not " + scalar(map[key]));
    return v;
  }

  std::string text(const YAML::Node& map, const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, key, "missing");
    if (!n.IsScalar()) fail(n, key, "expected text");
    return n.as<std::string>();
  }

  std::vector<double> numbers(const YAML::Node& map, const std::string& key,
                              std::size_t count) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, key, "missing");
    if (!n.IsSequence() || n.size() != count) {
      fail(n, key, "expected a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    for (const auto& v : n) out.push_back(finite(v, key));
    return out;
  }
  // `count` finite numbers, each in `range`.
  std::vector<double> numbers(const YAML::Node& map, const std::string& key, std::size_t count,
                              const Range& range) const {
    std::vector<double> out = numbers(map, key, count);
    for (std::size_t i = 0; i < count; ++i) {
      if (!range.holds(out[i])) {
        fail(map[key][i], key, "each must be " + range.text() + ", not " + scalar(map[key][i]));
      }
    }
    return out;
  }

  std::vector<std::string> names(const YAML::Node& map, const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n.IsSequence()) fail(n.IsDefined() ? n : map, key, "expected a list of object ids");
    std::vector<std::string> out;
    for (const auto& v : n) out.push_back(v.as<std::string>());
    return out;
  }

  static std::string scalar(const YAML::Node& n) {
    return n.IsScalar() ? n.Scalar() : "(not text)";
  }
  double finite(const YAML::Node& n, const std::string& key) const {
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected a number, not '" + scalar(n) + "'");
    }
    if (!std::isfinite(v)) fail(n, key, "expected a finite number, not '" + scalar(n) + "'");
    return v;
  }
  const std::string& file() const { return file_; }
  // The file's folder, with its slash ("" for a file in the working directory).
  std::string dir() const { return file_.substr(0, file_.find_last_of('/') + 1); }

 private:
  std::string file_;
};

// The table top's extent: the workcell's table (hal/workcell.hpp).
struct TableTop {
  Range x, y;
};
const TableTop& table_top() {
  static const TableTop top = [] {
    for (const hal::Fixture& f : hal::trisk_workcell()) {
      if (f.name != "table") continue;
      const Eigen::Vector3d c = f.pose.translation();
      return TableTop{{c.x() - f.size.x() / 2, c.x() + f.size.x() / 2, "m"},
                      {c.y() - f.size.y() / 2, c.y() + f.size.y() / 2, "m"}};
    }
    throw LogicError("the workcell has no table");
  }();
  return top;
}

// [x, y] on the table top.
Eigen::Vector2d table_point(const Reader& r, const YAML::Node& map, const std::string& key) {
  const auto at = r.numbers(map, key, 2);
  if (const std::string top = off_table({at[0], at[1]}); !top.empty()) {
    r.fail(map[key], key, "must be on the table: " + top);
  }
  return {at[0], at[1]};
}

ObjectSpec read_object(const Reader& r, const YAML::Node& n) {
  r.only(
      n, "object",
      {"id", "shape", "size", "radius", "length", "color", "mass", "friction", "at", "on", "yaw"});
  ObjectSpec o;
  o.id = r.text(n, "id");
  const std::string shape = r.text(n, "shape");
  if (shape == "box") {
    const auto s = r.numbers(n, "size", 3, kEdge);
    o.shape = Shape::Box;
    o.size = {s[0], s[1], s[2]};
  } else if (shape == "sphere" || shape == "apple") {
    o.shape = shape == "apple" ? Shape::Apple : Shape::Sphere;
    o.size = {r.number(n, "radius", kRadius), 0, 0};
  } else if (shape == "cylinder") {
    o.shape = Shape::Cylinder;
    o.size = {r.number(n, "radius", kRadius), 0, r.number(n, "length", kEdge)};
  } else {
    r.fail(n["shape"], "shape", "expected box, sphere, cylinder or apple, not '" + shape + "'");
  }
  if (n["color"]) o.color = r.text(n, "color");
  if (n["mass"]) o.mass = r.number(n, "mass", kMass);
  if (n["friction"]) o.friction = r.number(n, "friction", kFriction);
  if (n["on"]) {  // resting on another object's top, at its x, y (scene_objects places it)
    if (n["at"]) r.fail(n["at"], "at", "not with 'on': it stands where what it is on stands");
    o.on = r.text(n, "on");
    if (o.on == o.id) r.fail(n["on"], "on", "an object cannot rest on itself");
  } else {
    o.at = table_point(r, n, "at");
  }
  if (n["yaw"]) o.yaw = r.number(n, "yaw", kYaw);
  return o;
}

// An event fires within the run: `at` from 0 to `duration` seconds.
Trigger read_trigger(const Reader& r, const YAML::Node& e, double duration) {
  Trigger t;
  if (e["at"]) {
    t.kind = Trigger::Kind::At;
    t.at_s = r.number(e, "at", Range{0, duration, "s (the run's duration)"});
    return t;
  }
  const YAML::Node w = e["when"];
  if (!w) r.fail(e, "at", "an event needs `at` (seconds) or `when` (a condition)");
  r.only(w, "when", {"hand_near", "within", "lifted", "active", "idle"});
  r.at_most_one(w, "a trigger waits for one thing", {"hand_near", "lifted", "active", "idle"});
  if (w["hand_near"]) {
    t.kind = Trigger::Kind::HandNear;
    t.object = r.text(w, "hand_near");
    t.within_m = r.number(w, "within", kNear);
  } else if (w["lifted"]) {
    t.kind = Trigger::Kind::Lifted;
    t.object = r.text(w, "lifted");
  } else if (w["active"]) {
    t.kind = Trigger::Kind::Active;
    t.cls = r.text(w, "active");
  } else if (w["idle"]) {  // the robot done: no action for S seconds since the event before
    t.kind = Trigger::Kind::Idle;
    t.at_s = r.number(w, "idle", Range{0, duration, "s (the run's duration)", true});
  } else {
    r.fail(w, "when", "expected hand_near, lifted, active or idle");
  }
  if (w["within"] && t.kind != Trigger::Kind::HandNear) {
    r.fail(w["within"], "within", "only hand_near takes it");
  }
  return t;
}

Event read_event(const Reader& r, const YAML::Node& e, double duration) {
  r.only(e, "event",
         {"at", "when", "say", "say_audio", "add_object", "remove_object", "move_object", "swap",
          "push", "fault"});
  r.at_most_one(
      e, "an event does one thing",
      {"say", "say_audio", "add_object", "remove_object", "move_object", "swap", "push", "fault"});
  r.at_most_one(e, "an event has one trigger", {"at", "when"});
  Event ev;
  ev.line = e.Mark().line + 1;
  ev.when = read_trigger(r, e, duration);
  if (e["say"]) {
    ev.kind = Event::Kind::Say;
    ev.text = r.text(e, "say");
  } else if (e["say_audio"]) {
    // What the person says as recorded audio, a WAV file beside the scenario.
    ev.kind = Event::Kind::SayAudio;
    ev.text = r.text(e, "say_audio");  // (the trace names it so, wherever the file is run from)
    ev.audio = ev.text.starts_with('/') ? ev.text : r.dir() + ev.text;
    if (!std::filesystem::is_regular_file(ev.audio)) {
      r.fail(e["say_audio"], "say_audio", "no file " + ev.audio);
    }
  } else if (e["add_object"]) {
    ev.kind = Event::Kind::AddObject;
    ev.object = read_object(r, e["add_object"]);
  } else if (e["remove_object"]) {
    ev.kind = Event::Kind::RemoveObject;
    ev.id = r.text(e, "remove_object");
  } else if (e["move_object"]) {
    const YAML::Node m = e["move_object"];
    r.only(m, "move_object", {"id", "to"});
    ev.kind = Event::Kind::MoveObject;
    ev.id = r.text(m, "id");
    ev.to = table_point(r, m, "to");
  } else if (e["swap"]) {
    const auto ids = r.names(e, "swap");
    if (ids.size() != 2 || ids[0] == ids[1]) {
      r.fail(e["swap"], "swap", "expected two different object ids");
    }
    ev.kind = Event::Kind::Swap;
    ev.id = ids[0];
    ev.other = ids[1];
  } else if (e["push"]) {
    const YAML::Node p = e["push"];
    r.only(p, "push", {"id", "velocity"});
    ev.kind = Event::Kind::Push;
    ev.id = r.text(p, "id");
    const auto v = r.numbers(p, "velocity", 3, kSpeed);
    ev.velocity = {v[0], v[1], v[2]};
  } else if (e["fault"]) {
    const YAML::Node f = e["fault"];
    r.only(f, "fault",
           {"camera_dropout", "noise_burst", "force_spikes", "joint_nan", "joint_frozen", "joint"});
    ev.kind = Event::Kind::Fault;
    r.at_most_one(f, "a fault event injects one fault",
                  {"camera_dropout", "noise_burst", "force_spikes", "joint_nan", "joint_frozen"});
    const auto kind = std::find_if(std::begin(kFaults), std::end(kFaults),
                                   [&](FaultKind k) { return bool(f[fault_name(k)]); });
    if (kind == std::end(kFaults)) {
      r.fail(f, "fault",
             "expected camera_dropout, noise_burst, force_spikes, joint_nan or joint_frozen");
    }
    ev.fault = *kind;
    ev.duration_s = r.number(f, fault_name(*kind), Range{0, duration, "s", true});
    const bool joint = *kind == FaultKind::JointNaN || *kind == FaultKind::JointFrozen;
    if (joint) ev.joint = r.text(f, "joint");
    if (!joint && f["joint"]) r.fail(f["joint"], "joint", "only a joint fault names a joint");
  } else {
    r.fail(e, "event",
           "expected one of say, say_audio, add_object, remove_object, move_object, swap, push, "
           "fault");
  }
  return ev;
}

// `displaced`'s default bounds (m).
constexpr double kDisplacedMin = 0.02, kDisplacedMax = 0.15;
// Why `still` takes neither never nor within.
constexpr const char* kStillWhole =
    "still is judged over the whole run: it takes no never or within (moved, touched or "
    "displaced say that something moved)";

// What each kind of expectation checks and the fields that modify it: a field another kind
// takes is refused with the kind (`max` on relation, `only` on lifted), never silently ignored.
const std::map<std::string, std::set<std::string>>& expectation_kinds() {
  static const std::map<std::string, std::set<std::string>> kinds = {
      {"touched", {"in_order", "only", "within"}},
      {"lifted", {"exactly", "within"}},
      {"held", {"within"}},
      {"distance", {"min", "max", "within"}},
      {"relation", {"within"}},
      {"moved", {"min", "max", "within"}},
      {"said", {"min", "max", "within"}},
      {"belief", {"field", "value", "max", "within"}},  // max: how near a schema tracks it
      {"schemas", {"within"}},
      {"displaced", {"direction", "min", "max", "within"}},
      {"turned", {"min", "max", "within"}},
      {"on_table", {"within"}},
      {"still", {}},
      {"never", {}},  // the expectation inside it says what is checked
  };
  return kinds;
}

// An expectation's keys: one thing checked, and only the fields that kind takes.
void check_expectation_keys(const Reader& r, const YAML::Node& x) {
  std::set<std::string> every;
  for (const auto& [kind, fields] : expectation_kinds()) {
    every.insert(kind);
    every.insert(fields.begin(), fields.end());
  }
  r.only(x, "expectation", every);
  r.at_most_one(x, "an expectation checks one thing",
                {"touched", "lifted", "held", "never", "distance", "relation", "moved", "said",
                 "belief", "schemas", "displaced", "turned", "on_table", "still"});
  for (const auto& [kind, fields] : expectation_kinds()) {
    if (!x[kind]) continue;
    for (const auto& kv : x) {
      const std::string key = kv.first.as<std::string>();
      if (key == kind || fields.contains(key)) continue;
      if (kind == "still" && key == "within") r.fail(kv.first, key, kStillWhole);
      if (kind == "never") {
        r.fail(kv.first, key,
               "never is judged over the whole run: it takes the expectation inside it only");
      }
      r.fail(kv.first, key, kind + " takes no " + key);
    }
  }
  if (x["exactly"] && !x["lifted"].IsSequence()) {
    r.fail(x["exactly"], "exactly", "only a list of lifted ids takes it");
  }
}

// Reads what an expectation about where objects are and what the hand did checks (touched,
// lifted, held, distance, relation); false for another kind.
bool read_hand_and_place(const Reader& r, const YAML::Node& x, Expectation& e) {
  auto one = [&](const char* key, Expectation::Kind k) {
    e.kind = k;
    e.objects = {r.text(x, key)};
  };
  if (x["touched"]) {
    e.kind = Expectation::Kind::Touched;
    e.objects = r.names(x, "touched");
    e.in_order = x["in_order"] && x["in_order"].as<bool>();
    e.only = x["only"] && x["only"].as<bool>();
    if (e.objects.empty() && !e.only) {
      r.fail(x["touched"], "touched", "an empty list is always met (with only: true: nothing)");
    }
  } else if (x["lifted"]) {  // an id, or a list of them: all lifted, or `exactly` N of them
    e.kind = Expectation::Kind::Lifted;
    e.objects = x["lifted"].IsSequence() ? r.names(x, "lifted") : std::vector{r.text(x, "lifted")};
    if (e.objects.empty()) r.fail(x["lifted"], "lifted", "an empty list checks nothing");
    if (x["exactly"]) {
      const double n = r.number(x, "exactly", Range{1, double(e.objects.size()), ""});
      if (n != std::floor(n)) r.fail(x["exactly"], "exactly", "expected a whole number");
      e.exactly = static_cast<std::size_t>(n);
    }
  } else if (x["held"]) {
    one("held", Expectation::Kind::Held);
  } else if (x["distance"]) {
    e.kind = Expectation::Kind::Distance;
    e.objects = r.names(x, "distance");
    if (e.objects.size() != 2 || e.objects[0] == e.objects[1]) {
      r.fail(x["distance"], "distance", "expected two different object ids");
    }
    if (!e.max && !e.min) r.fail(x, "distance", "needs max or min");
  } else if (x["relation"]) {
    const auto parts = r.names(x, "relation");
    static const std::set<std::string> kinds = {"left_of",     "right_of", "behind",
                                                "in_front_of", "beside",   "on"};
    if (parts.size() != 3 || !kinds.contains(parts[1])) {
      r.fail(x["relation"], "relation",
             "expected [object, left_of|right_of|behind|in_front_of|beside|on, object]");
    }
    if (parts[0] == parts[2]) {
      r.fail(x["relation"], "relation", "an object in a relation to itself checks nothing");
    }
    e.kind = Expectation::Kind::Relation;
    e.objects = {parts[0], parts[2]};
    e.relation = parts[1];
  } else {
    return false;
  }
  return true;
}

// Reads what an expectation about how objects moved, what was said and believed checks (moved,
// said, belief, schemas, displaced, turned, on_table, still); false for another kind.
bool read_motion_and_belief(const Reader& r, const YAML::Node& x, Expectation& e) {
  auto one = [&](const char* key, Expectation::Kind k) {
    e.kind = k;
    e.objects = {r.text(x, key)};
  };
  if (x["moved"]) {
    one("moved", Expectation::Kind::Moved);
    if (!e.max && !e.min) r.fail(x, "moved", "needs max or min");
  } else if (x["said"]) {
    e.kind = Expectation::Kind::Said;
    e.pattern = r.text(x, "said");
    e.said = r.pattern(x, "said", e.pattern);
  } else if (x["belief"]) {
    one("belief", Expectation::Kind::Belief);
    e.field = r.text(x, "field");
    e.value = r.text(x, "value");
  } else if (x["schemas"]) {
    e.kind = Expectation::Kind::Schemas;
    const auto range = r.numbers(x, "schemas", 2, Range{0, 1e6, ""});
    if (range[0] != std::floor(range[0]) || range[1] != std::floor(range[1]) ||
        range[0] > range[1]) {
      r.fail(x["schemas"], "schemas", "expected [MIN, MAX], whole numbers, MIN at most MAX");
    }
    e.min = range[0];
    e.max = range[1];
  } else if (x["displaced"]) {  // along a direction from where it started, at the end
    one("displaced", Expectation::Kind::Displaced);
    e.direction = r.text(x, "direction");
    if (!direction_vector(e.direction)) {
      r.fail(x["direction"], "direction",
             "expected left, right, back (away from the robot) or forward (toward it), not '" +
                 e.direction + "'");
    }
    e.min = e.min.value_or(kDisplacedMin);
    e.max = e.max.value_or(kDisplacedMax);
    if (*e.min > *e.max) r.fail(x, "displaced", "its min is more than its max: never met");
  } else if (x["turned"]) {
    one("turned", Expectation::Kind::Turned);
    if (!e.max && !e.min) r.fail(x, "turned", "needs max or min (degrees)");
  } else if (x["on_table"]) {
    one("on_table", Expectation::Kind::OnTable);
  } else if (x["still"]) {
    e.kind = Expectation::Kind::Still;
    if (!x["still"].IsScalar() || x["still"].Scalar() != "true") {
      r.fail(x["still"], "still", "expected true (nothing touched, nothing moved)");
    }
  } else {
    return false;
  }
  return true;
}

Expectation read_expectation(const Reader& r, const YAML::Node& x, bool negated, double duration) {
  check_expectation_keys(r, x);
  if (negated && x["within"]) {
    r.fail(x["within"], "within",
           "never is judged over the whole run: the expectation inside it takes no within");
  }
  Expectation e;
  e.line = x.Mark().line + 1;
  YAML::Emitter out;
  out << YAML::Flow << x;
  e.text = out.c_str();
  if (x["within"]) e.within_s = r.number(x, "within", Range{0, duration, "s (the run's duration)"});
  // A turn is signed, in degrees; every other bound is a distance or a count.
  const Range bounds = x["turned"] ? Range{-180, 180, "degrees"} : Range{0, 1e6, ""};
  if (x["max"]) e.max = r.number(x, "max", bounds);
  if (x["min"]) e.min = r.number(x, "min", bounds);
  if (e.min && e.max && *e.min > *e.max) r.fail(x["min"], "min", "is more than max: never met");
  if (x["never"]) {
    if (negated) r.fail(x["never"], "never", "cannot be nested");
    Expectation inner = read_expectation(r, x["never"], true, duration);
    if (inner.kind == Expectation::Kind::Still) r.fail(x["never"], "still", kStillWhole);
    inner.never = true;
    inner.line = e.line;
    inner.text = e.text;
    return inner;
  }
  if (!read_hand_and_place(r, x, e) && !read_motion_and_belief(r, x, e)) {
    r.fail(x, "expectation",
           "expected one of touched, lifted, held, never, distance, relation, moved, said, belief, "
           "schemas, displaced, turned, on_table, still");
  }
  return e;
}

// board: {tokens: all|large, gap: M, at: [x, y], stacks: [[BOTTOM, …, TOP], …]}
BoardSpec read_board(const Reader& r, const YAML::Node& n) {
  r.only(n, "board", {"tokens", "gap", "at", "stacks"});
  BoardSpec b;
  if (n["tokens"]) {
    const std::string which = r.text(n, "tokens");
    if (which != "all" && which != "large") {
      r.fail(n["tokens"], "tokens", "expected all (20 tokens) or large (the 10 large ones)");
    }
    b.tokens = which == "all" ? BoardSpec::Tokens::All : BoardSpec::Tokens::Large;
  }
  if (n["gap"]) {
    b.gap = r.number(n, "gap", Range{0, 0.1, "m"});
  }
  if (n["at"]) {
    const auto at = r.numbers(n, "at", 2);
    if (!(std::abs(at[0] - 0.45) <= 0.25 && std::abs(at[1]) <= 0.4)) {
      r.fail(n["at"], "at", "the board's centre must be on the table: x 0.2 to 0.7, y -0.4 to 0.4");
    }
    b.at = {at[0], at[1]};
  }
  // Piles of the board's own tokens, each bottom first, each token in at most one of them once.
  std::set<std::string> tokens, piled;
  for (const TokenKind& k : board_tokens(b.tokens)) tokens.insert(k.id());
  for (const YAML::Node& stack : r.list(n, "stacks")) {
    if (!stack.IsSequence() || stack.size() < 2) {
      r.fail(stack, "stacks", "each stack is a list of at least two token ids, bottom first");
    }
    b.stacks.push_back({});
    for (const YAML::Node& id : stack) {
      const std::string token = id.IsScalar() ? id.Scalar() : "";
      if (!tokens.contains(token)) {
        r.fail(id, "stacks",
               "'" + Reader::scalar(id) + "' is not a token of this board (" +
                   (b.tokens == BoardSpec::Tokens::All ? "all 20" : "the 10 large ones") + ")");
      }
      if (!piled.insert(token).second) r.fail(id, "stacks", "'" + token + "' is piled twice");
      b.stacks.back().push_back(token);
    }
  }
  return b;
}

// Every `on` names an object of the scene with a flat top, and no object rests, through others,
// on itself.
void check_resting(const Reader& r, const YAML::Node& objects, const Scenario& s) {
  std::map<std::string, const ObjectSpec*> by_id;
  std::vector<ObjectSpec> tokens;
  if (s.board) {
    for (const TokenKind& k : board_tokens(s.board->tokens)) tokens.push_back(token_object(k));
  }
  for (const ObjectSpec& o : tokens) by_id[o.id] = &o;
  for (const ObjectSpec& o : s.objects) by_id[o.id] = &o;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const ObjectSpec& o = s.objects[i];
    if (o.on.empty()) continue;
    const YAML::Node on = objects[i]["on"];
    const auto base = by_id.find(o.on);
    if (base == by_id.end()) r.fail(on, "on", "no object '" + o.on + "' in the scene");
    if (base->second->shape == Shape::Sphere || base->second->shape == Shape::Apple) {
      r.fail(on, "on", "'" + o.on + "' is round: nothing rests on it");
    }
    std::set<std::string> below = {o.id};
    for (const ObjectSpec* b = base->second; b != nullptr;
         b = b->on.empty() ? nullptr : by_id.at(b->on)) {
      if (!below.insert(b->id).second) {
        r.fail(on, "on", "'" + o.id + "' would rest on itself (through '" + o.on + "')");
      }
      if (!b->on.empty() && !by_id.contains(b->on)) break;  // (its own line says so)
    }
  }
}

// robot: NAME, or {model: NAME, camera: {width, height, rate, noise}}
void read_robot(const Reader& r, const YAML::Node& robot, Scenario& s) {
  s.robot_line = robot.Mark().line + 1;
  if (robot.IsScalar()) {
    s.robot = robot.as<std::string>();
    return;
  }
  r.only(robot, "robot", {"model", "camera"});
  if (robot["model"]) {
    s.robot = r.text(robot, "model");
    s.robot_line = robot["model"].Mark().line + 1;
  }
  const YAML::Node camera = robot["camera"];
  if (!camera) return;
  r.only(camera, "camera", {"width", "height", "rate", "noise"});
  auto pixels = [&](const char* key, int& out) {
    if (!camera[key]) return;
    const double v = r.number(camera, key);
    if (v < 16 || v > 4096 || v != static_cast<int>(v)) {
      r.fail(camera[key], key, "expected a whole number of pixels from 16 to 4096");
    }
    out = static_cast<int>(v);
  };
  pixels("width", s.camera.width);
  pixels("height", s.camera.height);
  if (camera["rate"]) {
    s.camera_rate_hz = r.number(camera, "rate", Range{0.1, 100, "frames a second"});
  }
  if (camera["noise"]) {
    s.camera.pixel_noise = r.number(camera, "noise", kNoise);
  }
}

// A chain of `after:` scenarios is at most this long.
constexpr std::size_t kMaxAfter = 8;

// The file, bounded (a device, FIFO or folder refused, the size limit kept while reading).
std::string read_file(const std::string& path, const ScenarioLimits& limits) {
  try {
    return read_input(path, limits.max_bytes, "the scenario");
  } catch (const InputError& e) {
    throw ScenarioError(e.what());
  }
}

// `before`: the files whose `after:` led here (a cycle or too long a chain is refused).
// The run's settings: name, seed, duration, outcome store, motivations, what "pick up" means.
void read_settings(const Reader& r, const YAML::Node& root, Scenario& s) {
  s.name = root["name"] ? r.text(root, "name") : s.file;
  if (root["seed"]) {
    const double seed = r.number(root, "seed");
    if (seed < 0 || seed != static_cast<double>(static_cast<std::uint32_t>(seed))) {
      r.fail(root["seed"], "seed", "expected a whole number");
    }
    s.seed = static_cast<std::uint32_t>(seed);
  }
  s.duration_s = r.number(root, "duration", kDuration);
  if (root["history"]) s.history = r.text(root, "history");
  if (root["motivations"]) {
    s.motivations.clear();
    for (const std::string& m : r.names(root, "motivations")) {
      if (m != "collision" && m != "curiosity" && m != "social") {
        r.fail(root["motivations"], "motivations",
               "'" + m + "' is not a motivation (collision, curiosity, social)");
      }
      s.motivations.push_back(m);
    }
  }
  if (root["pick_up"]) {
    const std::string meaning = r.text(root, "pick_up");
    if (meaning != "hold" && meaning != "show") {
      r.fail(root["pick_up"], "pick_up", "expected hold or show, not '" + meaning + "'");
    }
    s.pick_up_shows = meaning == "show";
  }
}

// The limits, each named with where it was passed; and every object an event or expectation
// names exists at some point (`ids`: the scene's and those events add).
void check_limits_and_names(const Reader& r, const YAML::Node& root, const Scenario& s,
                            const std::set<std::string>& ids, const ScenarioLimits& limits) {
  const auto at_most = [&](std::size_t n, std::size_t limit, const YAML::Node& where,
                           const char* field, const char* what) {
    if (n > limit) {
      r.fail(where, field,
             std::to_string(n) + " " + what + ", more than the limit of " + std::to_string(limit));
    }
  };
  at_most(ids.size(), limits.max_objects, root["scene"] ? root["scene"] : root["events"], "objects",
          "objects in the scene and added by events");
  at_most(s.events.size(), limits.max_events, root["events"], "events", "events");
  at_most(s.expectations.size(), limits.max_expectations, root["expect"], "expect", "expectations");
  // Every object an event or expectation names must exist at some point.
  auto known = [&](const std::string& id, const YAML::Node& where, const char* field) {
    if (!ids.contains(id))
      r.fail(where, field, "no object '" + id + "' in the scene or added by an event");
  };
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const Event& e = s.events[i];
    const YAML::Node node = root["events"][i];
    for (const std::string* id : {&e.id, &e.other, &e.when.object}) {
      if (!id->empty()) known(*id, node, "id");
    }
    if (!e.object.on.empty()) known(e.object.on, node["add_object"]["on"], "on");
  }
  for (std::size_t i = 0; i < s.expectations.size(); ++i) {
    for (const std::string& id : s.expectations[i].objects) known(id, root["expect"][i], "object");
  }
}

// When every event that adds, removes or moves an object fires at a set time, they are played
// in time order against what is on the table then: adding an object that is there, removing or
// moving one that is not, is refused with the event's line. (Events waiting on the robot fire
// in an order known only when it runs: not checked.)
void check_event_order(const Reader& r, const YAML::Node& root, const Scenario& s) {
  using K = Event::Kind;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const Event& e = s.events[i];
    if (e.kind != K::AddObject && e.kind != K::RemoveObject && e.kind != K::MoveObject &&
        e.kind != K::Swap && e.kind != K::Push) {
      continue;
    }
    if (e.when.kind != Trigger::Kind::At) return;
    order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return s.events[a].when.at_s < s.events[b].when.at_s;
  });
  std::set<std::string> present;
  for (const ObjectSpec& o : s.objects) present.insert(o.id);
  if (s.board) {
    for (const TokenKind& k : board_tokens(s.board->tokens)) present.insert(k.id());
  }
  for (const std::size_t i : order) {
    const Event& e = s.events[i];
    const YAML::Node node = root["events"][i];
    char at[32];
    std::snprintf(at, sizeof at, "%.2f s", e.when.at_s);
    const auto there = [&](const std::string& id) {
      if (!present.contains(id)) r.fail(node, "id", "'" + id + "' is not on the table at " + at);
    };
    if (e.kind == K::AddObject) {
      if (!present.insert(e.object.id).second) {
        r.fail(node, "id",
               "adds '" + e.object.id + "', which is on the table at " + at + " already");
      }
    } else if (e.kind == K::RemoveObject) {
      there(e.id);
      present.erase(e.id);
    } else {
      there(e.id);
      if (e.kind == K::Swap) there(e.other);
    }
  }
}

// YAML tags (`!!str`, `!custom`) would change what a value means in ways the fields do not say:
// refused, with the line.
void refuse_tags(const Reader& r, const YAML::Node& n) {
  if (n.Tag() != "" && n.Tag() != "?" && n.Tag() != "!") {
    r.fail(n, "", "YAML tags (" + n.Tag() + ") are not taken in a scenario");
  }
  if (n.IsSequence()) {
    for (const auto& v : n) refuse_tags(r, v);
  } else if (n.IsMap()) {
    for (const auto& kv : n) {
      refuse_tags(r, kv.first);
      refuse_tags(r, kv.second);
    }
  }
}

Scenario parse(const std::string& text, const std::string& file, std::vector<std::string>& before,
               const ScenarioLimits& limits);

void read_after(const Reader& r, const YAML::Node& root, Scenario& s,
                std::vector<std::string>& before, const ScenarioLimits& limits) {
  const YAML::Node node = root["after"];
  if (root["history"]) {
    r.fail(node, "after",
           "cannot be given with 'history' (the run starts from the database the other scenario "
           "writes)");
  }
  const std::string other = r.text(root, "after");
  const std::string dir = s.file.substr(0, s.file.find_last_of('/') + 1);
  const std::string path = other.starts_with('/') ? other : dir + other;
  std::error_code ec;
  const std::string key = std::filesystem::weakly_canonical(path, ec).string();
  if (std::find(before.begin(), before.end(), key) != before.end()) {
    r.fail(node, "after", "'" + other + "' leads back to this scenario");
  }
  if (before.size() >= kMaxAfter) {
    r.fail(node, "after", "more than " + std::to_string(kMaxAfter) + " scenarios in a chain");
  }
  std::string text;
  try {
    text = read_file(path, limits);
  } catch (const ScenarioError& e) {
    r.fail(node, "after", e.what());
  }
  before.push_back(key);
  auto first = std::make_shared<Scenario>(parse(text, path, before, limits));
  before.pop_back();
  if (first->robot != s.robot) {
    r.fail(node, "after",
           "'" + other + "' runs the robot '" + first->robot + "', this one '" + s.robot + "'");
  }
  s.after = std::move(first);
}

Scenario parse(const std::string& text, const std::string& file, std::vector<std::string>& before,
               const ScenarioLimits& limits) {
  const Reader r(file);
  if (text.size() > limits.max_bytes) {
    throw ScenarioError(file + ": " + std::to_string(text.size()) +
                        " bytes, more than the limit of " + std::to_string(limits.max_bytes) +
                        " for a scenario");
  }
  YAML::Node root;
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1) {
      throw ScenarioError(file + ":" + std::to_string(documents[1].Mark().line + 1) +
                          ": a second YAML document (after ---): a scenario is one document");
    }
    if (!documents.empty()) root = documents.front();
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) +
                        ": not valid YAML: " + e.msg);
  }
  refuse_tags(r, root);
  r.only(root, "scenario",
         {"name", "seed", "duration", "history", "after", "robot", "motivations", "pick_up",
          "scene", "events", "expect"});
  Scenario s;
  s.file = file;
  s.source_hash = fnv1a64(text);
  read_settings(r, root, s);
  if (const YAML::Node robot = root["robot"]) read_robot(r, robot, s);
  if (root["after"]) read_after(r, root, s, before, limits);
  std::set<std::string> ids;
  if (root["scene"]) {
    r.only(root["scene"], "scene", {"objects", "board"});
    for (const auto& o : r.list(root["scene"], "objects")) {
      s.objects.push_back(read_object(r, o));
      if (!ids.insert(s.objects.back().id).second)
        r.fail(o["id"], "id", "repeats an earlier object");
    }
    if (const YAML::Node board = root["scene"]["board"]) {
      s.board = read_board(r, board);
      for (const TokenKind& k : board_tokens(s.board->tokens)) {
        if (!ids.insert(k.id()).second) {
          r.fail(board, "board",
                 "the board's token '" + k.id() + "' is also an object of the scene");
        }
      }
    }
    check_resting(r, root["scene"]["objects"], s);
  }
  for (const auto& e : r.list(root, "events")) {
    s.events.push_back(read_event(r, e, s.duration_s));
    if (s.events.back().kind == Event::Kind::AddObject) ids.insert(s.events.back().object.id);
  }
  for (const auto& x : r.list(root, "expect")) {
    s.expectations.push_back(read_expectation(r, x, false, s.duration_s));
  }
  check_limits_and_names(r, root, s, ids, limits);
  check_event_order(r, root, s);
  return s;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file,
                        const ScenarioLimits& limits) {
  std::error_code ec;
  std::vector<std::string> before = {std::filesystem::weakly_canonical(file, ec).string()};
  try {
    return parse(text, file, before, limits);
  } catch (const YAML::Exception& e) {  // what the checks above did not foresee (fuzzing)
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

std::string off_table(const Eigen::Vector2d& at) {
  const TableTop& top = table_top();
  if (top.x.holds(at.x()) && top.y.holds(at.y())) return {};
  return "x " + top.x.text() + ", y " + top.y.text();
}

std::vector<ObjectSpec> scene_objects(const Scenario& scenario, std::uint32_t seed) {
  std::vector<ObjectSpec> out = scenario.objects;
  if (scenario.board) {
    for (ObjectSpec& o : lay_out_board(*scenario.board, seed)) out.push_back(std::move(o));
  }
  // What rests on another stands on its top, what is under it placed first (the loader refused
  // unknown ids and cycles).
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < out.size(); ++i) index[out[i].id] = i;
  std::vector<bool> placed(out.size(), false);
  const std::function<void(std::size_t)> place = [&](std::size_t i) {
    if (placed[i]) return;
    placed[i] = true;
    if (out[i].on.empty()) return;
    const std::size_t base = index.at(out[i].on);
    place(base);
    out[i] = resting_on(out[i], out[base], out[base].at, out[base].bottom);
  };
  for (std::size_t i = 0; i < out.size(); ++i) place(i);
  return out;
}

bool over_table_top(const Eigen::Vector2d& p) { return off_table(p).empty(); }

std::optional<Eigen::Vector2d> direction_vector(const std::string& name) {
  if (name == "left") return Eigen::Vector2d(0, 1);
  if (name == "right") return Eigen::Vector2d(0, -1);
  if (name == "back") return Eigen::Vector2d(1, 0);
  if (name == "forward") return Eigen::Vector2d(-1, 0);
  return std::nullopt;
}

Scenario load_scenario(const std::string& path, const ScenarioLimits& limits) {
  return parse_scenario(read_file(path, limits), path, limits);
}

}  // namespace osm::sim
