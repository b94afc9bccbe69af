// Running a scenario — see scenario_run.hpp.
#include "sim/scenario_run.hpp"

#include <re2/re2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string_view>

#include <unistd.h>

#include "engine/engine.hpp"
#include "engine/outcome_store.hpp"
#include "engine/planning.hpp"
#include "sim/scenario_world.hpp"

namespace osm::sim {
namespace {

constexpr double kLiftedAbove = 0.03;   // m above where it came to rest
constexpr double kTracksWithin = 0.05;  // m: a schema tracks the object nearest it within this

std::string fmt(double v, int digits = 3) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string stamp(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "[%8.2f s] ", t);
  return buf;
}

// What the run has seen so far, for triggers and expectations.
struct Watch {
  const GroundTruth& truth;
  Engine& engine;
  std::map<std::string, Eigen::Vector3d> start;  // where each object first came to rest
  std::map<std::string, double> highest;         // highest z above its rest
  std::vector<std::string> touched;              // first touches, in order
  std::vector<double> touched_at;                // ... and when (simulated seconds)

  std::optional<Eigen::Vector3d> where(const std::string& id) const {
    const GroundTruth::Object* o = truth.object(id);
    if (o == nullptr) return std::nullopt;
    return o->at;
  }
  bool lifted(const std::string& id) const {
    auto it = highest.find(id);
    return it != highest.end() && it->second > kLiftedAbove;
  }
  void observe(double now_s) {
    for (const GroundTruth::Object& o : truth.objects) {
      if (!start.contains(o.id)) start[o.id] = o.at;
      highest[o.id] = std::max(highest[o.id], o.at.z() - start[o.id].z());
    }
    for (const std::string& id : truth.hand_contacts) {
      if (std::find(touched.begin(), touched.end(), id) == touched.end()) {
        touched.push_back(id);
        touched_at.push_back(now_s);
      }
    }
  }
};

// Whether the expectation's condition holds now, and what was observed.
bool holds(const Expectation& x, const Watch& w, std::string& observed) {
  using K = Expectation::Kind;
  auto in_range = [&](double v) { return (!x.max || v <= *x.max) && (!x.min || v >= *x.min); };
  switch (x.kind) {
    case K::Touched: {
      observed = "touched [";
      for (std::size_t i = 0; i < w.touched.size(); ++i) observed += (i ? ", " : "") + w.touched[i];
      observed += "]";
      std::vector<std::string> firsts;
      for (const std::string& id : w.touched) {
        if (std::find(x.objects.begin(), x.objects.end(), id) != x.objects.end())
          firsts.push_back(id);
        else if (x.only)
          return false;
      }
      if (firsts.size() != x.objects.size()) return false;
      return !x.in_order || firsts == x.objects;
    }
    case K::Lifted: {
      const auto it = w.highest.find(x.objects[0]);
      observed = "highest " + fmt(it == w.highest.end() ? 0 : it->second) + " m above rest";
      return w.lifted(x.objects[0]);
    }
    case K::Held: {
      const auto at = w.where(x.objects[0]);
      const auto& hc = w.truth.hand_contacts;
      const bool in_hand = std::find(hc.begin(), hc.end(), x.objects[0]) != hc.end();
      const double up = at ? at->z() - w.start.at(x.objects[0]).z() : 0;
      observed =
          std::string(in_hand ? "in the hand" : "not in the hand") + ", " + fmt(up) + " m up";
      return in_hand && up > kLiftedAbove;
    }
    case K::Distance: {
      const auto a = w.where(x.objects[0]), b = w.where(x.objects[1]);
      if (!a || !b) return observed = "an object is gone", false;
      const double d = (*a - *b).head<2>().norm();
      observed = "distance " + fmt(d) + " m";
      return in_range(d);
    }
    case K::Relation: {
      const auto a = w.where(x.objects[0]), b = w.where(x.objects[1]);
      if (!a || !b) return observed = "an object is gone", false;
      const Eigen::Vector3d d = *a - *b;  // x away from the robot, y to its left
      observed = "offset (" + fmt(d.x()) + ", " + fmt(d.y()) + ", " + fmt(d.z()) + ") m";
      if (x.relation == "left_of") return d.y() > 0.03 && std::abs(d.y()) > std::abs(d.x());
      if (x.relation == "right_of") return d.y() < -0.03 && std::abs(d.y()) > std::abs(d.x());
      if (x.relation == "behind") return d.x() > 0.03 && std::abs(d.x()) > std::abs(d.y());
      if (x.relation == "in_front_of") return d.x() < -0.03 && std::abs(d.x()) > std::abs(d.y());
      if (x.relation == "beside") return d.head<2>().norm() < 0.2 && std::abs(d.z()) < 0.03;
      return d.z() > 0.02 && d.head<2>().norm() < 0.05;  // on
    }
    case K::Moved: {
      const auto a = w.where(x.objects[0]);
      if (!a) return observed = "the object is gone", false;
      const double d = (*a - w.start.at(x.objects[0])).head<2>().norm();
      observed = "moved " + fmt(d) + " m";
      return in_range(d);
    }
    case K::Said: {
      const auto& said = w.truth.spoken;
      observed = said.empty() ? "said nothing" : "last said \"" + said.back() + "\"";
      const auto times = std::count_if(
          said.begin(), said.end(), [&](const std::string& s) { return RE2::PartialMatch(s, *x.said); });
      if (!x.min && !x.max) return times > 0;
      observed += ", " + std::to_string(times) + " times in all";
      return in_range(static_cast<double>(times));
    }
    case K::Belief: {
      const auto at = w.where(x.objects[0]);
      const Schema* best = nullptr;
      double nearest = x.max.value_or(kTracksWithin);
      for (const auto& [id, s] : w.engine.belief().schemas()) {
        if (s.type != SchemaType::Object) continue;
        const HistoryEntry* loc = s.history.latest("location");
        const Vector* v = loc ? std::get_if<Vector>(&loc->attribute()->value) : nullptr;
        if (!at || !v || v->size() < 2) continue;
        const double d = std::hypot((*v)[0] - at->x(), (*v)[1] - at->y());
        if (d <= nearest) nearest = d, best = &s;
      }
      if (best == nullptr) return observed = "no object schema tracks it", false;
      const HistoryEntry* e = best->history.latest(x.field);
      const std::string* value = e ? std::get_if<std::string>(&e->attribute()->value) : nullptr;
      observed = "schema " + std::to_string(best->id) + " has " + x.field + " = " +
                 (value ? *value : std::string("nothing"));
      return value && *value == x.value;
    }
    case K::Schemas: {
      const auto n =
          std::count_if(w.engine.belief().schemas().begin(), w.engine.belief().schemas().end(),
                        [](const auto& kv) { return kv.second.type == SchemaType::Object; });
      observed = std::to_string(n) + " object schemas";
      return in_range(static_cast<double>(n));
    }
  }
  return false;
}

// An `active:` trigger names one of the robot's behavior classes, or it could never fire.
void check_triggers(const Scenario& s, const BehaviorRegistry& classes) {
  for (const Event& e : s.events) {
    if (e.when.kind != Trigger::Kind::Active || classes.find(e.when.cls) != nullptr) continue;
    throw ScenarioError(s.file + ":" + std::to_string(e.line) + ": field 'active': no behavior class '" +
                        e.when.cls + "' in the robot, so the event could never fire");
  }
}

bool triggered(const Trigger& t, const Watch& w, double now_s) {
  switch (t.kind) {
    case Trigger::Kind::At: return now_s >= t.at_s;
    case Trigger::Kind::HandNear: {
      const auto at = w.where(t.object);
      return at && (w.truth.tool - *at).norm() <= t.within_m;
    }
    case Trigger::Kind::Lifted: return w.lifted(t.object);
    case Trigger::Kind::Active: return w.engine.has_active(t.cls);
  }
  return false;
}

std::string describe(const Event& e) {
  switch (e.kind) {
    case Event::Kind::Say: return "say \"" + e.text + "\"";
    case Event::Kind::SayAudio: return "say_audio " + e.text;
    case Event::Kind::AddObject: return "add_object " + e.object.id;
    case Event::Kind::RemoveObject: return "remove_object " + e.id;
    case Event::Kind::MoveObject: return "move_object " + e.id;
    case Event::Kind::Swap: return "swap " + e.id + " " + e.other;
    case Event::Kind::Push: return "push " + e.id;
    case Event::Kind::Fault:
      return std::string("fault ") + fault_name(e.fault) + (e.joint.empty() ? "" : " " + e.joint) +
             " " + fmt(e.duration_s, 1) + " s";
  }
  return "?";
}

}  // namespace

std::optional<std::string> narrative(std::string_view record, SimTime tick) {
  static constexpr std::string_view kShown[] = {
      "plan.supported",  "plan.attached",  "plan.discarded", "plan.unplannable", "plan.root_ended",
      "history.outcome", "schema.created", "schema.merged",  "schema.deleted",   "schema.resolved"};
  const std::size_t ev = record.find(",\"ev\":\"");
  if (record.rfind("{\"t\":", 0) != 0 || ev == std::string_view::npos) return std::nullopt;
  const std::size_t kind_at = ev + 7, kind_end = record.find('"', kind_at);
  const std::string_view kind = record.substr(kind_at, kind_end - kind_at);
  if (std::find(std::begin(kShown), std::end(kShown), kind) == std::end(kShown)) {
    return std::nullopt;
  }
  const double t = std::strtod(std::string(record.substr(5, ev - 5)).c_str(), nullptr) *
                   static_cast<double>(tick) / 1e6;
  std::string_view rest = record.substr(kind_end + 1);
  while (!rest.empty() && (rest.back() == '\n' || rest.back() == '}')) rest.remove_suffix(1);
  if (!rest.empty() && rest.front() == ',') rest.remove_prefix(1);
  return stamp(t) + std::string(kind) + (rest.empty() ? "" : " " + std::string(rest));
}

bool RunReport::all_met() const {
  return std::all_of(results.begin(), results.end(), [](const auto& r) { return r.met; });
}

namespace {

// The outcome database a chain of `after:` runs shares: a fresh file in the temporary folder,
// removed (with SQLite's journal files) when the chain ends, so every run of the chain starts
// from the same database and nothing outside is touched.
class ScratchStore {
 public:
  ScratchStore() {
    static int made = 0;
    path_ = (std::filesystem::temp_directory_path() /
             ("osm-outcomes-" + std::to_string(::getpid()) + "-" + std::to_string(++made) + ".db"))
                .string();
    remove();
  }
  ~ScratchStore() { remove(); }
  ScratchStore(const ScratchStore&) = delete;
  ScratchStore& operator=(const ScratchStore&) = delete;
  const std::string& path() const { return path_; }

 private:
  void remove() const {
    std::error_code ec;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"})
      std::filesystem::remove(path_ + suffix, ec);
  }
  std::string path_;
};

// One run, its outcomes going to the store at `store` (none if empty).
RunReport run_one(const Scenario& scenario, const hal::RobotModel& model, const RunOptions& options,
                  const std::string& store_path) {
  const std::uint32_t seed = options.seed.value_or(scenario.seed);
  auto narrate = [&](const std::string& line) {
    if (options.narrate) options.narrate(line);
  };

  const hal::JointNames joints = hal::joint_names(model);
  for (const Event& e : scenario.events) {
    if (e.kind == Event::Kind::SayAudio && !options.listen) {
      throw ScenarioError(scenario.file + ":" + std::to_string(e.line) +
                          ": field 'say_audio': this build has no speech recognizer (meson "
                          "option speech; tools/setup.sh installs pocketsphinx)");
    }
    const auto senses = [&](const std::vector<std::string>& names) {
      return std::find(names.begin(), names.end(), e.joint) != names.end();
    };
    if (e.kind == Event::Kind::Fault && !e.joint.empty() && !senses(joints.arm) &&
        !senses(joints.hand) && !senses(joints.neck)) {
      throw ScenarioError(scenario.file + ":" + std::to_string(e.line) +
                          ": field 'joint': no joint '" + e.joint +
                          "' in the arm, the hand or the neck of " + scenario.robot);
    }
  }
  // The world outlives the engine (Engine::attach), and the behaviors do: its processes use
  // them to the end.
  const std::unique_ptr<ScenarioWorld> world =
      options.world ? options.world(scenario, model, seed)
                    : std::make_unique<SimulatedWorld>(scenario, model, seed);
  std::shared_ptr<void> behaviors;
  Engine engine;
  engine.trace().write_to(options.trace);
  if (options.narrate || options.record) {
    engine.trace().listen([&options, tick = engine.tick_period()](std::string_view record) {
      if (options.record) options.record(record);
      if (!options.narrate) return;
      if (auto line = narrative(record, tick)) options.narrate(*line);
    });
  }
  engine.attach(&world->body());
  std::unique_ptr<OutcomeStore> store;
  if (!store_path.empty()) store = std::make_unique<OutcomeStore>(store_path);
  Planning planning(engine);
  planning.attach(store.get());

  {
    Trace::Record start = engine.trace().event(0, "scenario.start");
    start.str("name", scenario.name).str("source", hex64(scenario.source_hash)).num("seed", seed);
    if (scenario.after) start.str("after", hex64(scenario.after->source_hash));
    start.num("outcomes", store ? store->outcomes() : 0);  // what the robot remembers
  }
  if (options.install) {
    behaviors = options.install(engine, planning, *world, scenario);
    check_triggers(scenario, engine.classes());
  }
  narrate(stamp(0) + "scenario " + scenario.name + " (seed " + std::to_string(seed) + ", " +
          fmt(scenario.duration_s, 1) + " s)");

  Watch watch{world->truth(), engine, {}, {}, {}, {}};
  std::vector<bool> fired(scenario.events.size(), false);
  std::vector<bool> seen(scenario.expectations.size(), false);  // held at some point in window
  std::vector<std::string> observed(scenario.expectations.size());
  std::size_t said = 0;
  Tick last_frame = -1;
  const auto ticks = static_cast<Tick>(
      std::llround(scenario.duration_s * 1e6 / static_cast<double>(engine.tick_period())));
  const Tick per_second = std::max<Tick>(1, 1'000'000 / engine.tick_period());
  for (Tick t = 0; t < ticks; ++t) {
    const double now_s = static_cast<double>(engine.sim_time()) / 1e6;
    watch.observe(now_s);
    for (std::size_t i = 0; i < scenario.events.size(); ++i) {
      const Event& e = scenario.events[i];
      if (fired[i] || !triggered(e.when, watch, now_s)) continue;
      fired[i] = true;
      engine.trace()
          .event(engine.now(), "scenario.event")
          .num("line", e.line)
          .str("what", describe(e));
      narrate(stamp(now_s) + (e.kind == Event::Kind::Say ? "person says \"" + e.text + "\""
                                                         : "event: " + describe(e)));
      std::string heard;
      if (e.kind == Event::Kind::SayAudio) {
        heard = options.listen(e.audio);
        engine.trace().event(engine.now(), "speech.recognized").str("words", heard);
        narrate(stamp(now_s) + "person says (heard from audio) \"" + heard + "\"");
      }
      world->fire(i, heard, now_s);
    }
    engine.tick();
    const double after_s = static_cast<double>(engine.sim_time()) / 1e6;
    if (engine.trace().bytes() > options.max_trace_bytes) {
      throw RunLimitError(scenario.file + ": the trace passed the limit of " +
                          std::to_string(options.max_trace_bytes >> 20) + " MB at " +
                          fmt(now_s, 2) + " s (osm run --max-trace-mb)");
    }
    watch.observe(after_s);
    if (!options.frames.empty() || options.frame) {
      const hal::CameraDevice& camera = world->robot().camera;
      if (const hal::Frame* f = camera.frame(last_frame)) {
        last_frame = f->taken;
        if (options.frame) options.frame(engine, *f, camera.intrinsics());
        char name[32];
        std::snprintf(name, sizeof name, "/frame-%06lld.png", static_cast<long long>(f->taken));
        if (!options.frames.empty() && !write_png(*f, options.frames + name)) {
          throw std::runtime_error("cannot write " + options.frames + name);
        }
      }
    }
    if (options.progress && (t + 1) % per_second == 0) {
      options.progress(static_cast<double>(t + 1) / per_second, scenario.duration_s);
    }
    const auto& spoken = world->truth().spoken;
    for (; said < spoken.size(); ++said) {
      engine.trace().event(engine.now(), "speech.out").str("text", spoken[said]);
      if (options.speak) options.speak(spoken[said], now_s);
      narrate(stamp(now_s) + "robot says \"" + spoken[said] + "\"");
    }
    for (std::size_t i = 0; i < scenario.expectations.size(); ++i) {
      const Expectation& x = scenario.expectations[i];
      const bool in_window = x.never || (x.within_s && after_s <= *x.within_s + 1e-9);
      if (!in_window || seen[i]) continue;
      std::string what;
      if (holds(x, watch, what)) {
        seen[i] = true;
        observed[i] = what + " at " + fmt(after_s, 2) + " s";
      }
    }
  }

  RunReport report;
  for (std::size_t i = 0; i < scenario.expectations.size(); ++i) {
    const Expectation& x = scenario.expectations[i];
    ExpectationResult r{&x, false, {}};
    std::string now_what;
    if (x.never) {
      r.met = !seen[i];
      r.observed = seen[i] ? observed[i] : "never: " + (holds(x, watch, now_what), now_what);
    } else if (x.within_s) {
      r.met = seen[i];
      r.observed = seen[i] ? observed[i]
                           : (holds(x, watch, now_what), now_what) + " (by " + fmt(*x.within_s, 1) +
                                 " s: not met)";
    } else {
      r.met = holds(x, watch, now_what);
      r.observed = now_what + " at the end";
    }
    narrate(std::string(r.met ? "met     " : "FAILED  ") + scenario.file + ":" +
            std::to_string(x.line) + " " + x.text + " — " + r.observed);
    report.results.push_back(std::move(r));
  }
  {
    const std::string state = hex64(world->truth().physics);
    std::int64_t met = 0;
    for (const auto& r : report.results) met += r.met;
    engine.trace()
        .event(engine.now(), "scenario.end")
        .str("physics", state)
        .num("met", met)
        .num("expectations", static_cast<std::int64_t>(report.results.size()));
  }
  report.trace_hash = engine.trace().hash();
  report.trace_events = engine.trace().events();
  report.said = world->truth().spoken;
  for (std::size_t i = 0; i < watch.touched.size(); ++i) {
    report.touched.push_back({watch.touched[i], watch.touched_at[i]});
  }
  return report;
}

}  // namespace

RunReport run_scenario(const Scenario& scenario, const hal::RobotModel& model,
                       const RunOptions& options) {
  std::vector<const Scenario*> first;  // the `after:` chain, the earliest last
  for (const Scenario* s = scenario.after.get(); s != nullptr; s = s->after.get())
    first.push_back(s);
  if (first.empty()) {
    std::string store;
    if (!scenario.history.empty()) {
      const std::string dir = scenario.file.substr(0, scenario.file.find_last_of('/') + 1);
      store = scenario.history.front() == '/' ? scenario.history : dir + scenario.history;
    }
    return run_one(scenario, model, options, store);
  }
  // The earlier runs with their own seeds, traced nowhere: what they write is the start.
  const ScratchStore scratch;
  RunOptions quiet = options;
  quiet.seed.reset();
  quiet.trace = nullptr;
  quiet.frames.clear();
  quiet.record = nullptr;
  quiet.frame = nullptr;
  quiet.progress = nullptr;
  std::vector<ExpectationResult> earlier;
  for (auto s = first.rbegin(); s != first.rend(); ++s) {
    RunReport r = run_one(**s, model, quiet, scratch.path());
    earlier.insert(earlier.end(), r.results.begin(), r.results.end());
  }
  RunReport report = run_one(scenario, model, options, scratch.path());
  report.results.insert(report.results.begin(), earlier.begin(), earlier.end());
  return report;
}

}  // namespace osm::sim
