// `osm bench scenario FILE`: what a scenario run costs, and where the time goes.
//
//  real_time_factor   simulated seconds per wall second for the whole run
//  wall_s, sim_s      the run's wall time and simulated time (with the scenarios it runs after)
//  physics_share      the share of the wall time in the physics (the body's actuate half:
//                     the arm's, hand's and neck's host processes and the ODE steps)
//  render_share       ... in sensing (the host processes' reads and rendering camera frames)
//  perception_share   ... in the vision processes (segmentation, visual trackers, mean shift,
//                     categorisers, coordinate transforms, the arm's projection)
//  engine_share       ... in the rest of the tick: the scheduler, the planning perspective and
//                     every other behavior process
//  setup_share        ... outside the ticks: building the scene and the behaviors (training
//                     the colour models), the runner's events, checks and trace
//  met                expectations met, of `expectations`
#include <cstdio>
#include <set>
#include <string>

#include "behaviors/class_names.hpp"
#include "sim/scenario_run.hpp"
#include "sim/trisk.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/scenario_setup.hpp"
#include "tools/cli/timing.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm bench scenario FILE.yaml [--json]\n"
    "\n"
    "Runs the scenario with the Trisk behaviors and reports its real-time factor and the\n"
    "shares of the wall time spent in physics, sensing and rendering, the vision processes,\n"
    "the rest of the tick (the engine) and outside the ticks (setup, the runner's checks).\n"
    "  --json   print one JSON object instead of a table\n"
    "Exit status: 0 measured (whatever the expectations), 2 a bad scenario or bad usage.\n";

// The simulated body with each half of the tick timed, and the time between them (the engine's
// part of the tick: priorities, arbitration and every process's turn).
class TimedBody : public Body {
 public:
  explicit TimedBody(Body& body) : body_(body) {}
  void sense(Tick now) override {
    const Clock::time_point t = Clock::now();
    body_.sense(now);
    sensed_ = Clock::now();
    sense_ns += elapsed_ns(t);
  }
  void actuate(Tick now) override {
    inside_ns += elapsed_ns(sensed_);
    const Clock::time_point t = Clock::now();
    body_.actuate(now);
    actuate_ns += elapsed_ns(t);
  }
  double sense_ns = 0, actuate_ns = 0, inside_ns = 0;

 private:
  Body& body_;
  Clock::time_point sensed_;
};

// The time each vision process takes at its turn in the tick.
class VisionTimer : public ResumeObserver {
 public:
  void before(const Process& p) override {
    timing_ = kVision.contains(p.cls->name);
    if (timing_) start_ = Clock::now();
  }
  void after(const Process&) override {
    if (timing_) ns += elapsed_ns(start_);
  }
  double ns = 0;

 private:
  static inline const std::set<std::string> kVision = {
      behaviors::kSegmentation,     behaviors::kVisualTracker,    behaviors::kMeanShift,
      behaviors::kColorCategorizer, behaviors::kShapeCategorizer, behaviors::kCoordinateTransform,
      behaviors::kArmProjection};
  bool timing_ = false;
  Clock::time_point start_;
};

}  // namespace

int bench_scenario(std::span<const std::string_view> args) {
  std::string file;
  bool json = false;
  Args command("bench scenario", kUsage);
  command.app().add_option("FILE", file)->required();
  command.app().add_flag("--json", json);
  if (const std::optional<int> done = command.parse(args)) return *done;
  try {
    const sim::Scenario scenario = sim::load_scenario(file);
    const hal::RobotModel model = scenario_model(scenario);
    std::vector<std::unique_ptr<TimedBody>> timed;  // one per run (a scenario's `after:` runs too)
    VisionTimer vision;
    sim::RunOptions options;
    options.listen = trisk_listener();
    const sim::InstallBehaviors install = trisk_behaviors();
    options.install = [&](Engine& engine, Planning& planning, sim::ScenarioWorld& world,
                          const sim::Scenario& s) {
      timed.push_back(std::make_unique<TimedBody>(world.body()));
      engine.attach(timed.back().get());
      engine.observe(&vision);
      return install(engine, planning, world, s);
    };
    const Clock::time_point start = Clock::now();
    const sim::RunReport report = sim::run_scenario(scenario, model, options);
    const double wall_ns = elapsed_ns(start);
    const double wall_s = wall_ns / 1e9;
    double sim_s = 0;
    for (const sim::Scenario* s = &scenario; s != nullptr; s = s->after.get())
      sim_s += s->duration_s;
    const double rtf = sim_s / wall_s;
    double actuate_ns = 0, sense_ns = 0, inside_ns = 0;
    for (const auto& t : timed) {
      actuate_ns += t->actuate_ns;
      sense_ns += t->sense_ns;
      inside_ns += t->inside_ns;
    }
    const double physics = actuate_ns / wall_ns, render = sense_ns / wall_ns;
    const double perception = vision.ns / wall_ns;
    const double engine = inside_ns / wall_ns - perception;
    const double setup = 1.0 - physics - render - perception - engine;
    std::size_t met = 0;
    for (const auto& r : report.results) met += r.met;
    if (json) {
      std::printf(
          "{\"scenario\": \"%s\", \"real_time_factor\": %.2f, \"wall_s\": %.3f, \"sim_s\": %.1f, "
          "\"physics_share\": %.3f, \"render_share\": %.3f, \"perception_share\": %.3f, "
          "\"engine_share\": %.3f, \"setup_share\": %.3f, \"met\": %zu, \"expectations\": "
          "%zu}\n",
          scenario.name.c_str(), rtf, wall_s, sim_s, physics, render, perception, engine, setup,
          met, report.results.size());
    } else {
      std::printf("scenario          %s (%zu of %zu expectations met)\n", scenario.name.c_str(),
                  met, report.results.size());
      std::printf("real-time factor  %8.2f (%.1f s simulated in %.2f s)\n", rtf, sim_s, wall_s);
      std::printf("physics           %7.1f %%\n", 100 * physics);
      std::printf("sensing, render   %7.1f %%\n", 100 * render);
      std::printf("perception        %7.1f %%\n", 100 * perception);
      std::printf("engine            %7.1f %%\n", 100 * engine);
      std::printf("setup, runner     %7.1f %%\n", 100 * setup);
    }
    return 0;
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "osm bench scenario: %s\n", e.what());
    return 2;
  }
}

}  // namespace osm::cli
