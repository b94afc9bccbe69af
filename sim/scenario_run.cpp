// Running a scenario — see scenario_run.hpp.
#include "sim/scenario_run.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string_view>

#include <unistd.h>

#include "engine/base/partial_files.hpp"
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
// removed (with SQLite's journal files) when the chain ends — or when a signal ends the process —
// so every run of the chain starts from the same database and nothing outside is touched.
class ScratchStore {
 public:
  ScratchStore() {
    static int made = 0;
    path_ = (std::filesystem::temp_directory_path() /
             ("osm-outcomes-" + std::to_string(::getpid()) + "-" + std::to_string(++made) + ".db"))
                .string();
    remove();
    for (const char* suffix : kFiles) {
      partial_.push_back(std::make_unique<PartialFile>(path_ + suffix));
    }
  }
  ~ScratchStore() { remove(); }
  ScratchStore(const ScratchStore&) = delete;
  ScratchStore& operator=(const ScratchStore&) = delete;
  const std::string& path() const { return path_; }

 private:
  static constexpr std::array<const char*, 4> kFiles = {"", "-wal", "-shm", "-journal"};
  void remove() const {
    std::error_code ec;
    for (const char* suffix : kFiles) std::filesystem::remove(path_ + suffix, ec);
  }
  std::string path_;
  std::vector<std::unique_ptr<PartialFile>> partial_;  // its files, removed if a signal ends it
};

// The world of a run (the simulator in this process unless the options make another), once the
// scenario is known to be one it can run: no audio without a recognizer, no fault on a joint the
// robot lacks.
std::unique_ptr<ScenarioWorld> make_world(const Scenario& scenario, const hal::RobotModel& model,
                                          const RunOptions& options, std::uint32_t seed) {
  const bool listens = static_cast<bool>(options.listen);
  const hal::JointNames joints = hal::joint_names(model);
  for (const Event& e : scenario.events) {
    if (e.kind == Event::Kind::SayAudio && !listens) {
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
  return options.world ? options.world(scenario, model, seed)
                       : std::make_unique<SimulatedWorld>(scenario, model, seed);
}

// Every camera frame written to a folder as PNG (RunOptions::frames).
class FrameWriter : public RunObserver {
 public:
  explicit FrameWriter(std::string dir) : dir_(std::move(dir)) {}
  void frame(const Engine&, const hal::Frame& f, const hal::Intrinsics&) override {
    char name[32];
    std::snprintf(name, sizeof name, "/frame-%06lld.png", static_cast<long long>(f.taken));
    if (!write_png(f, dir_ + name)) throw RuntimeError("cannot write " + dir_ + name);
  }

 private:
  std::string dir_;
};

// One run in its stages: prepared (the scenario checked, the world, the engine, the behaviors,
// the judge), stepped a tick at a time (events fired, the engine ticked, the observers told,
// the expectations checked), finished (the results). Its outcomes go to the store at
// `store_path` (none if empty).
class ScenarioRun {
 public:
  ScenarioRun(const Scenario& scenario, const hal::RobotModel& model, const RunOptions& options,
              const std::string& store_path);
  Tick ticks() const { return ticks_; }
  void step(Tick t);
  RunReport finish();

 private:
  template <class Call>
  void tell(Call call) {
    for (RunObserver* o : observers_) call(*o);
  }
  void narrate(const std::string& line) {
    tell([&](RunObserver& o) { o.narrate(line); });
  }
  void fire_events(double now_s);
  void tell_tick(Tick t, double now_s);

  const Scenario& scenario_;
  const RunOptions& options_;
  const std::uint32_t seed_;
  std::optional<FrameWriter> frames_;
  std::vector<RunObserver*> observers_;  // the options' and the frame writer
  // The world outlives the engine (Engine::attach), and the behaviors do: its processes use
  // them to the end.
  std::unique_ptr<ScenarioWorld> world_;
  std::shared_ptr<void> behaviors_;
  Engine engine_;
  std::unique_ptr<OutcomeStore> store_;
  std::optional<Planning> planning_;
  std::optional<Judge> judge_;
  std::vector<std::optional<double>> fired_;  // when each event fired
  std::size_t said_ = 0;
  Tick last_frame_ = -1;
  Tick ticks_ = 0;
};

ScenarioRun::ScenarioRun(const Scenario& scenario, const hal::RobotModel& model,
                         const RunOptions& options, const std::string& store_path)
    : scenario_(scenario),
      options_(options),
      seed_(options.seed.value_or(scenario.seed)),
      observers_(options.observers),
      world_(make_world(scenario, model, options, seed_)),
      fired_(scenario.events.size()) {
  if (!options.frames.empty()) observers_.push_back(&frames_.emplace(options.frames));
  engine_.trace().write_to(options.trace);
  if (!observers_.empty()) {
    engine_.trace().listen([this, tick = engine_.tick_period()](const Traced& e) {
      tell([&](RunObserver& o) { o.record(e); });
      if (auto line = narrative(e.tick, e.event, tick)) narrate(*line);
    });
  }
  engine_.attach(&world_->body());
  if (!store_path.empty()) store_ = std::make_unique<OutcomeStore>(store_path);
  planning_.emplace(engine_);  // once the trace is watched: it defines the planner's classes
  planning_->attach(store_.get());
  engine_.trace().emit(
      0, events::ScenarioStart{
             .name = scenario.name,
             .source = scenario.source_hash,
             .seed = seed_,
             .after = scenario.after ? std::optional(scenario.after->source_hash) : std::nullopt,
             .outcomes = store_ ? store_->outcomes() : 0});
  if (options.install) {
    behaviors_ = options.install(engine_, *planning_, *world_, scenario);
    check_triggers(scenario, engine_.classes());
  }
  narrate(stamp(0) + "scenario " + scenario.name + " (seed " + std::to_string(seed_) + ", " +
          fixed(scenario.duration_s, 1) + " s)");
  judge_.emplace(scenario, world_->truth(), engine_);
  ticks_ = static_cast<Tick>(
      std::llround(scenario.duration_s * 1e6 / static_cast<double>(engine_.tick_period())));
}

void ScenarioRun::fire_events(double now_s) {
  for (std::size_t i = 0; i < scenario_.events.size(); ++i) {
    const Event& e = scenario_.events[i];
    const std::optional<double> previous = i == 0 ? std::optional<double>(0.0) : fired_[i - 1];
    if (fired_[i] || !judge_->triggered(e.when, now_s, previous)) continue;
    fired_[i] = now_s;
    engine_.trace().emit(engine_.now(), events::ScenarioEvent{.line = e.line, .what = describe(e)});
    narrate(stamp(now_s) + (e.kind == Event::Kind::Say ? "person says \"" + e.text + "\""
                                                       : "event: " + describe(e)));
    std::string heard;
    if (e.kind == Event::Kind::SayAudio) {
      heard = options_.listen(e.audio);
      engine_.trace().emit(engine_.now(), events::SpeechRecognized{.words = heard});
      narrate(stamp(now_s) + "person says (heard from audio) \"" + heard + "\"");
    }
    world_->fire(i, heard, now_s);
  }
}

// What the observers see after a tick: the robot, a new camera frame, the progress, the speech.
void ScenarioRun::tell_tick(Tick t, double now_s) {
  const hal::Robot robot = world_->robot();
  tell([&](RunObserver& o) { o.ticked(engine_, robot); });
  if (!observers_.empty()) {
    if (const hal::Frame* f = robot.camera.frame(last_frame_)) {
      last_frame_ = f->taken;
      tell([&](RunObserver& o) { o.frame(engine_, *f, robot.camera.intrinsics()); });
    }
  }
  const Tick per_second = std::max<Tick>(1, 1'000'000 / engine_.tick_period());
  if ((t + 1) % per_second == 0) {
    const double at_s = static_cast<double>(t + 1) / static_cast<double>(per_second);
    tell([&](RunObserver& o) { o.progress(at_s, scenario_.duration_s); });
  }
  const auto& spoken = world_->truth().spoken;
  for (; said_ < spoken.size(); ++said_) {
    engine_.trace().emit(engine_.now(), events::SpeechOut{.text = spoken[said_]});
    tell([&](RunObserver& o) { o.said(spoken[said_], now_s); });
    narrate(stamp(now_s) + "robot says \"" + spoken[said_] + "\"");
  }
}

void ScenarioRun::step(Tick t) {
  const double now_s = static_cast<double>(engine_.sim_time()) / 1e6;
  judge_->observe(now_s);
  fire_events(now_s);
  engine_.tick();
  const double after_s = static_cast<double>(engine_.sim_time()) / 1e6;
  if (engine_.trace().bytes() > options_.max_trace_bytes) {
    throw RunLimitError(scenario_.file + ": the trace passed the limit of " +
                        std::to_string(options_.max_trace_bytes >> 20) + " MB at " +
                        fixed(now_s, 2) + " s (osm run --max-trace-mb)");
  }
  judge_->observe(after_s);
  tell_tick(t, now_s);
  judge_->check(after_s);
}

RunReport ScenarioRun::finish() {
  RunReport report;
  report.fell = judge_->falls();
  for (const Fall& f : report.fell) narrate(stamp(f.at_s) + f.id + " fell off the table");
  report.results = judge_->results();
  for (const ExpectationResult& r : report.results) {
    const std::string line = std::string(r.met ? "met     " : "FAILED  ") + scenario_.file + ":" +
                             std::to_string(r.expectation->line) + " " + r.expectation->text +
                             " — " + r.observed;
    narrate(line);
    tell([&](RunObserver& o) { o.expectation(r, line); });
  }
  std::int64_t met = 0;
  for (const auto& r : report.results) met += r.met;
  engine_.trace().emit(
      engine_.now(),
      events::ScenarioEnd{.physics = world_->truth().physics,
                          .met = met,
                          .expectations = static_cast<std::int64_t>(report.results.size())});
  report.trace_hash = engine_.trace().hash();
  report.trace_events = engine_.trace().events();
  report.said = world_->truth().spoken;
  report.touched = judge_->touches();
  report.rest = world_->truth().objects;
  return report;
}

RunReport run_one(const Scenario& scenario, const hal::RobotModel& model, const RunOptions& options,
                  const std::string& store_path) {
  ScenarioRun run(scenario, model, options, store_path);
  for (Tick t = 0; t < run.ticks(); ++t) run.step(t);
  return run.finish();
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
    if (!options.private_store || store.empty()) return run_one(scenario, model, options, store);
    const ScratchStore copy;
    std::error_code ec;
    if (std::filesystem::exists(store, ec)) {
      std::filesystem::copy_file(store, copy.path(), ec);
      if (ec) throw RuntimeError(store + ": cannot copy the outcome store: " + ec.message());
    }
    return run_one(scenario, model, options, copy.path());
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
