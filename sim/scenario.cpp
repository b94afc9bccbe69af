// Loading scenario files — see scenario.hpp.
#include "sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include "engine/trace.hpp"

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

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& what) const {
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw ScenarioError(file_ + ":" + std::to_string(line) + ": " +
                        (field.empty() ? "" : "field '" + field + "': ") + what);
  }

  // Refuses keys outside `known`, naming the first such key.
  void only(const YAML::Node& map, const std::string& where, std::set<std::string> known) const {
    if (!map.IsMap()) fail(map, where, "expected a mapping");
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, where, "expected a field name, not a list or mapping");
      const std::string key = kv.first.as<std::string>();
      if (!known.contains(key)) fail(kv.first, key, "unknown field in " + where);
    }
  }

  double number(const YAML::Node& map, const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, key, "missing");
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected a number, not '" + scalar(n) + "'");
    }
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
    for (const auto& v : n) {
      try {
        out.push_back(v.as<double>());
      } catch (const YAML::Exception&) {
        fail(v, key, "expected a number, not '" + scalar(v) + "'");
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
  const std::string& file() const { return file_; }
  // The file's folder, with its slash ("" for a file in the working directory).
  std::string dir() const { return file_.substr(0, file_.find_last_of('/') + 1); }

 private:
  std::string file_;
};

ObjectSpec read_object(const Reader& r, const YAML::Node& n) {
  r.only(n, "object",
         {"id", "shape", "size", "radius", "length", "color", "mass", "friction", "at", "yaw"});
  ObjectSpec o;
  o.id = r.text(n, "id");
  const std::string shape = r.text(n, "shape");
  if (shape == "box") {
    const auto s = r.numbers(n, "size", 3);
    o.shape = Shape::Box;
    o.size = {s[0], s[1], s[2]};
  } else if (shape == "sphere" || shape == "apple") {
    o.shape = shape == "apple" ? Shape::Apple : Shape::Sphere;
    o.size = {r.number(n, "radius"), 0, 0};
  } else if (shape == "cylinder") {
    o.shape = Shape::Cylinder;
    o.size = {r.number(n, "radius"), 0, r.number(n, "length")};
  } else {
    r.fail(n["shape"], "shape", "expected box, sphere, cylinder or apple, not '" + shape + "'");
  }
  if (n["color"]) o.color = r.text(n, "color");
  if (n["mass"]) o.mass = r.number(n, "mass");
  if (o.mass <= 0) r.fail(n["mass"], "mass", "must be positive");
  if (n["friction"]) o.friction = r.number(n, "friction");
  const auto at = r.numbers(n, "at", 2);
  o.at = {at[0], at[1]};
  if (n["yaw"]) o.yaw = r.number(n, "yaw");
  return o;
}

Trigger read_trigger(const Reader& r, const YAML::Node& e) {
  Trigger t;
  if (e["at"]) {
    t.kind = Trigger::Kind::At;
    t.at_s = r.number(e, "at");
    return t;
  }
  const YAML::Node w = e["when"];
  if (!w) r.fail(e, "at", "an event needs `at` (seconds) or `when` (a condition)");
  r.only(w, "when", {"hand_near", "within", "lifted", "active"});
  if (w["hand_near"]) {
    t.kind = Trigger::Kind::HandNear;
    t.object = r.text(w, "hand_near");
    t.within_m = r.number(w, "within");
  } else if (w["lifted"]) {
    t.kind = Trigger::Kind::Lifted;
    t.object = r.text(w, "lifted");
  } else if (w["active"]) {
    t.kind = Trigger::Kind::Active;
    t.cls = r.text(w, "active");
  } else {
    r.fail(w, "when", "expected hand_near, lifted or active");
  }
  return t;
}

Event read_event(const Reader& r, const YAML::Node& e) {
  r.only(
      e, "event",
      {"at", "when", "say", "say_audio", "add_object", "remove_object", "move_object", "swap",
       "push", "fault"});
  Event ev;
  ev.line = e.Mark().line + 1;
  ev.when = read_trigger(r, e);
  if (e["say"]) {
    ev.kind = Event::Kind::Say;
    ev.text = r.text(e, "say");
  } else if (e["say_audio"]) {
    // What the person says as recorded audio, a WAV file beside the scenario (issue 9).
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
    const auto to = r.numbers(m, "to", 2);
    ev.to = {to[0], to[1]};
  } else if (e["swap"]) {
    const auto ids = r.names(e, "swap");
    if (ids.size() != 2) r.fail(e["swap"], "swap", "expected two object ids");
    ev.kind = Event::Kind::Swap;
    ev.id = ids[0];
    ev.other = ids[1];
  } else if (e["push"]) {
    const YAML::Node p = e["push"];
    r.only(p, "push", {"id", "velocity"});
    ev.kind = Event::Kind::Push;
    ev.id = r.text(p, "id");
    const auto v = r.numbers(p, "velocity", 3);
    ev.velocity = {v[0], v[1], v[2]};
  } else if (e["fault"]) {
    const YAML::Node f = e["fault"];
    r.only(f, "fault",
           {"camera_dropout", "noise_burst", "force_spikes", "joint_nan", "joint_frozen", "joint"});
    ev.kind = Event::Kind::Fault;
    const auto kind = std::find_if(std::begin(kFaults), std::end(kFaults),
                                   [&](FaultKind k) { return bool(f[fault_name(k)]); });
    if (kind == std::end(kFaults)) {
      r.fail(f, "fault",
             "expected camera_dropout, noise_burst, force_spikes, joint_nan or joint_frozen");
    }
    ev.fault = *kind;
    ev.duration_s = r.number(f, fault_name(*kind));
    if (ev.duration_s <= 0) r.fail(f[fault_name(*kind)], fault_name(*kind), "must be positive");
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

Expectation read_expectation(const Reader& r, const YAML::Node& x, bool negated) {
  r.only(x, "expectation",
         {"touched", "in_order", "only", "lifted", "held", "never", "distance", "relation", "moved",
          "said", "belief", "field", "value", "schemas", "max", "min", "within"});
  Expectation e;
  e.line = x.Mark().line + 1;
  YAML::Emitter out;
  out << YAML::Flow << x;
  e.text = out.c_str();
  if (x["within"]) e.within_s = r.number(x, "within");
  if (x["max"]) e.max = r.number(x, "max");
  if (x["min"]) e.min = r.number(x, "min");
  if (x["never"]) {
    if (negated) r.fail(x["never"], "never", "cannot be nested");
    Expectation inner = read_expectation(r, x["never"], true);
    inner.never = true;
    inner.line = e.line;
    inner.text = e.text;
    return inner;
  }
  auto one = [&](const char* key, Expectation::Kind k) {
    e.kind = k;
    e.objects = {r.text(x, key)};
  };
  if (x["touched"]) {
    e.kind = Expectation::Kind::Touched;
    e.objects = r.names(x, "touched");
    e.in_order = x["in_order"] && x["in_order"].as<bool>();
    e.only = x["only"] && x["only"].as<bool>();
  } else if (x["lifted"]) {
    one("lifted", Expectation::Kind::Lifted);
  } else if (x["held"]) {
    one("held", Expectation::Kind::Held);
  } else if (x["distance"]) {
    e.kind = Expectation::Kind::Distance;
    e.objects = r.names(x, "distance");
    if (e.objects.size() != 2) r.fail(x["distance"], "distance", "expected two object ids");
    if (!e.max && !e.min) r.fail(x, "distance", "needs max or min");
  } else if (x["relation"]) {
    const auto parts = r.names(x, "relation");
    static const std::set<std::string> kinds = {"left_of",     "right_of", "behind",
                                                "in_front_of", "beside",   "on"};
    if (parts.size() != 3 || !kinds.contains(parts[1])) {
      r.fail(x["relation"], "relation",
             "expected [object, left_of|right_of|behind|in_front_of|beside|on, object]");
    }
    e.kind = Expectation::Kind::Relation;
    e.objects = {parts[0], parts[2]};
    e.relation = parts[1];
  } else if (x["moved"]) {
    one("moved", Expectation::Kind::Moved);
    if (!e.max && !e.min) r.fail(x, "moved", "needs max or min");
  } else if (x["said"]) {
    e.kind = Expectation::Kind::Said;
    e.pattern = r.text(x, "said");
  } else if (x["belief"]) {
    one("belief", Expectation::Kind::Belief);
    e.field = r.text(x, "field");
    e.value = r.text(x, "value");
  } else if (x["schemas"]) {
    e.kind = Expectation::Kind::Schemas;
    const auto range = r.numbers(x, "schemas", 2);
    e.min = range[0];
    e.max = range[1];
  } else {
    r.fail(x, "expectation",
           "expected one of touched, lifted, held, never, distance, relation, moved, said, belief, "
           "schemas");
  }
  return e;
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
    s.camera_rate_hz = r.number(camera, "rate");
    if (s.camera_rate_hz <= 0 || s.camera_rate_hz > 100) {
      r.fail(camera["rate"], "rate", "frames a second: more than 0, at most 100 (one a tick)");
    }
  }
  if (camera["noise"]) {
    s.camera.pixel_noise = r.number(camera, "noise");
    if (s.camera.pixel_noise < 0) r.fail(camera["noise"], "noise", "must not be negative");
  }
}

// A chain of `after:` scenarios is at most this long.
constexpr std::size_t kMaxAfter = 8;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot read the scenario");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `before`: the files whose `after:` led here (a cycle or too long a chain is refused).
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
    text = read_file(path);
  } catch (const ScenarioError&) {
    r.fail(node, "after", "cannot read the scenario '" + path + "'");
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
    throw ScenarioError(file + ": " + std::to_string(text.size()) + " bytes, more than the limit of " +
                        std::to_string(limits.max_bytes) + " for a scenario");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) +
                        ": not valid YAML: " + e.msg);
  }
  r.only(root, "scenario",
         {"name", "seed", "duration", "history", "after", "robot", "motivations", "scene", "events",
          "expect"});
  Scenario s;
  s.file = file;
  s.source_hash = fnv1a64(text);
  s.name = root["name"] ? r.text(root, "name") : file;
  if (root["seed"]) {
    const double seed = r.number(root, "seed");
    if (seed < 0 || seed != static_cast<double>(static_cast<std::uint32_t>(seed))) {
      r.fail(root["seed"], "seed", "expected a whole number");
    }
    s.seed = static_cast<std::uint32_t>(seed);
  }
  s.duration_s = r.number(root, "duration");
  if (s.duration_s <= 0) r.fail(root["duration"], "duration", "must be positive");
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
  if (const YAML::Node robot = root["robot"]) read_robot(r, robot, s);
  if (root["after"]) read_after(r, root, s, before, limits);
  std::set<std::string> ids;
  if (root["scene"]) {
    r.only(root["scene"], "scene", {"objects"});
    for (const auto& o : root["scene"]["objects"]) {
      s.objects.push_back(read_object(r, o));
      if (!ids.insert(s.objects.back().id).second)
        r.fail(o["id"], "id", "repeats an earlier object");
    }
  }
  for (const auto& e : root["events"]) {
    s.events.push_back(read_event(r, e));
    if (s.events.back().kind == Event::Kind::AddObject) ids.insert(s.events.back().object.id);
  }
  for (const auto& x : root["expect"]) s.expectations.push_back(read_expectation(r, x, false));
  // issue 10: the limits, each named with where it was passed.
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
  at_most(s.expectations.size(), limits.max_expectations, root["expect"], "expect",
          "expectations");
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
  }
  for (std::size_t i = 0; i < s.expectations.size(); ++i) {
    for (const std::string& id : s.expectations[i].objects) known(id, root["expect"][i], "object");
  }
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

Scenario load_scenario(const std::string& path, const ScenarioLimits& limits) {
  return parse_scenario(read_file(path), path, limits);
}

}  // namespace osm::sim
