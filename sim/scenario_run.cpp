// Running a scenario — see scenario_run.hpp.
#include "sim/scenario_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string_view>

#include <unistd.h>

#include "engine/core/engine.hpp"
#include "engine/planning/outcome_store.hpp"
#include "engine/planning/planning.hpp"
#include "sim/judge.hpp"
#include "sim/scenario_world.hpp"

namespace osm::sim {
namespace {

std::string stamp(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "[%8.2f s] ", t);
  return buf;
}

// An `active:` trigger names one of the robot's behavior classes, or it could never fire.
void check_triggers(const Scenario& s, const BehaviorRegistry& classes) {
  for (const Event& e : s.events) {
    if (e.when.kind != Trigger::Kind::Active || classes.find(e.when.cls) != nullptr) continue;
    throw ScenarioError(s.file + ":" + std::to_string(e.line) +
                        ": field 'active': no behavior class '" + e.when.cls +
                        "' in the robot, so the event could never fire");
  }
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
             " " + fixed(e.duration_s, 1) + " s";
  }
  return "?";
}

}  // namespace

std::optional<std::string> narrative(Tick at, const TraceEvent& event, SimTime tick) {
  switch (kind_of(event)) {
    case EventKind::PlanSupported:
    case EventKind::PlanAttached:
    case EventKind::PlanDiscarded:
    case EventKind::PlanUnplannable:
    case EventKind::PlanRootEnded:
    case EventKind::HistoryOutcome:
    case EventKind::SchemaCreated:
    case EventKind::SchemaMerged:
    case EventKind::SchemaDeleted:
    case EventKind::SchemaResolved: break;
    default: return std::nullopt;
  }
  const std::string fields = fields_text(event);
  const double t = static_cast<double>(at) * static_cast<double>(tick) / 1e6;
  return stamp(t) + std::string(name(kind_of(event))) + (fields.empty() ? "" : " " + fields);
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
  const auto tell = [&](auto call) {
    for (RunObserver* o : options.observers) call(*o);
  };
  const auto narrate = [&](const std::string& line) {
    tell([&](RunObserver& o) { o.narrate(line); });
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
  if (!options.observers.empty()) {
    engine.trace().listen([&, tick = engine.tick_period()](const Traced& e) {
      tell([&](RunObserver& o) { o.record(e); });
      if (auto line = narrative(e.tick, e.event, tick)) narrate(*line);
    });
  }
  engine.attach(&world->body());
  std::unique_ptr<OutcomeStore> store;
  if (!store_path.empty()) store = std::make_unique<OutcomeStore>(store_path);
  Planning planning(engine);
  planning.attach(store.get());

  engine.trace().emit(
      0, events::ScenarioStart{
             .name = scenario.name,
             .source = scenario.source_hash,
             .seed = seed,
             .after = scenario.after ? std::optional(scenario.after->source_hash) : std::nullopt,
             .outcomes = store ? store->outcomes() : 0});
  if (scenario.pick_up_shows) engine.set_parameter(kPickUpShows, 1.0);
  if (options.install) {
    behaviors = options.install(engine, planning, *world, scenario);
    check_triggers(scenario, engine.classes());
  }
  narrate(stamp(0) + "scenario " + scenario.name + " (seed " + std::to_string(seed) + ", " +
          fixed(scenario.duration_s, 1) + " s)");

  Judge judge(scenario, world->truth(), engine);
  std::vector<std::optional<double>> fired(scenario.events.size());  // when each fired
  std::size_t said = 0;
  Tick last_frame = -1;
  const auto ticks = static_cast<Tick>(
      std::llround(scenario.duration_s * 1e6 / static_cast<double>(engine.tick_period())));
  const Tick per_second = std::max<Tick>(1, 1'000'000 / engine.tick_period());
  for (Tick t = 0; t < ticks; ++t) {
    const double now_s = static_cast<double>(engine.sim_time()) / 1e6;
    judge.observe(now_s);
    for (std::size_t i = 0; i < scenario.events.size(); ++i) {
      const Event& e = scenario.events[i];
      const std::optional<double> previous = i == 0 ? std::optional<double>(0.0) : fired[i - 1];
      if (fired[i] || !judge.triggered(e.when, now_s, previous)) continue;
      fired[i] = now_s;
      engine.trace().emit(engine.now(), events::ScenarioEvent{.line = e.line, .what = describe(e)});
      narrate(stamp(now_s) + (e.kind == Event::Kind::Say ? "person says \"" + e.text + "\""
                                                         : "event: " + describe(e)));
      std::string heard;
      if (e.kind == Event::Kind::SayAudio) {
        heard = options.listen(e.audio);
        engine.trace().emit(engine.now(), events::SpeechRecognized{.words = heard});
        narrate(stamp(now_s) + "person says (heard from audio) \"" + heard + "\"");
      }
      world->fire(i, heard, now_s);
    }
    engine.tick();
    const double after_s = static_cast<double>(engine.sim_time()) / 1e6;
    if (engine.trace().bytes() > options.max_trace_bytes) {
      throw RunLimitError(scenario.file + ": the trace passed the limit of " +
                          std::to_string(options.max_trace_bytes >> 20) + " MB at " +
                          fixed(now_s, 2) + " s (osm run --max-trace-mb)");
    }
    judge.observe(after_s);
    const hal::Robot robot = world->robot();
    tell([&](RunObserver& o) { o.ticked(engine, robot); });
    if (!options.frames.empty() || !options.observers.empty()) {
      if (const hal::Frame* f = robot.camera.frame(last_frame)) {
        last_frame = f->taken;
        tell([&](RunObserver& o) { o.frame(engine, *f, robot.camera.intrinsics()); });
        char name[32];
        std::snprintf(name, sizeof name, "/frame-%06lld.png", static_cast<long long>(f->taken));
        if (!options.frames.empty() && !write_png(*f, options.frames + name)) {
          throw std::runtime_error("cannot write " + options.frames + name);
        }
      }
    }
    if ((t + 1) % per_second == 0) {
      const double at_s = static_cast<double>(t + 1) / per_second;
      tell([&](RunObserver& o) { o.progress(at_s, scenario.duration_s); });
    }
    const auto& spoken = world->truth().spoken;
    for (; said < spoken.size(); ++said) {
      engine.trace().emit(engine.now(), events::SpeechOut{.text = spoken[said]});
      tell([&](RunObserver& o) { o.said(spoken[said], now_s); });
      narrate(stamp(now_s) + "robot says \"" + spoken[said] + "\"");
    }
    judge.check(after_s);
  }

  RunReport report;
  report.fell = judge.falls();
  for (const Fall& f : report.fell) narrate(stamp(f.at_s) + f.id + " fell off the table");
  report.results = judge.results();
  for (const ExpectationResult& r : report.results) {
    const std::string line = std::string(r.met ? "met     " : "FAILED  ") + scenario.file + ":" +
                             std::to_string(r.expectation->line) + " " + r.expectation->text +
                             " — " + r.observed;
    narrate(line);
    tell([&](RunObserver& o) { o.expectation(r, line); });
  }
  {
    std::int64_t met = 0;
    for (const auto& r : report.results) met += r.met;
    engine.trace().emit(
        engine.now(),
        events::ScenarioEnd{.physics = world->truth().physics,
                            .met = met,
                            .expectations = static_cast<std::int64_t>(report.results.size())});
  }
  report.trace_hash = engine.trace().hash();
  report.trace_events = engine.trace().events();
  report.said = world->truth().spoken;
  report.touched = judge.touches();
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
  // The earlier runs with their own seeds, traced nowhere, narrated only: what they write is the
  // start.
  const ScratchStore scratch;
  struct NarrateOnly : RunObserver {
    const std::vector<RunObserver*>* to = nullptr;
    void narrate(const std::string& line) override {
      for (RunObserver* o : *to) o->narrate(line);
    }
  } narrate_only;
  narrate_only.to = &options.observers;
  RunOptions quiet = options;
  quiet.seed.reset();
  quiet.trace = nullptr;
  quiet.frames.clear();
  quiet.observers = {&narrate_only};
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
