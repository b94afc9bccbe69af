// `osm soak --hours H`: a long run — the curiosity and collision motivations with
// objects put on the table and taken away at random (seeded) times for H simulated hours, as one
// generated scenario on the scenario runner. Every --every simulated minutes it prints the
// process's resident memory, the live processes and schemas, and the interaction histories'
// entries (schemas', unbound processes' and plan-fragment classes'), so that growth shows.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "sim/scenario_run.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/scenario_setup.hpp"

#include <unistd.h>

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm soak [--hours H] [--seed N] [--every MINUTES] [--json]\n"
    "\n"
    "Runs the robot for H simulated hours (default 1, at most 1000) with curiosity: objects are\n"
    "put on the table and taken away at random times (seeded), and every MINUTES (default 10,\n"
    "0.01 to 60000) of simulated time it prints resident memory (MB), live processes, schemas\n"
    "and history entries.\n"
    "Exit status: 0 the run ended, 2 bad usage.\n";

double rss_mb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  long pages = 0, resident = 0;
  if (f != nullptr) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

std::size_t history_entries(const Engine& engine) {
  const BeliefContext& b = engine.belief();
  std::size_t n = 0;
  for (const auto& [id, s] : b.schemas()) n += s.history.size();
  for (const auto& [pid, h] : b.unbound_histories()) n += h.size();
  return n;
}

// The soak's world: two blocks to start with; then, every 40 to 160 s, an object is put at a
// free place on the table or (when there are three or more) one is taken away.
sim::Scenario soak_scenario(double hours, std::uint32_t seed) {
  sim::Scenario s;
  s.file = "(osm soak)";
  s.name = "soak";
  s.seed = seed;
  s.duration_s = hours * 3600;
  s.motivations = {"collision", "curiosity"};
  std::mt19937 rng(seed);
  const char* colors[] = {"red", "green", "blue", "yellow", "white"};
  std::vector<std::pair<std::string, Eigen::Vector2d>> on_table;  // where each was put
  int made = 0;
  auto object = [&] {
    sim::ObjectSpec o;
    o.id = "soak_" + std::to_string(made++);
    const int shape = static_cast<int>(rng() % 3);
    o.shape = shape == 0 ? sim::Shape::Box : shape == 1 ? sim::Shape::Sphere : sim::Shape::Cylinder;
    o.size = shape == 0   ? Eigen::Vector3d::Constant(0.05)
             : shape == 1 ? Eigen::Vector3d(0.03, 0, 0)
                          : Eigen::Vector3d(0.03, 0, 0.03);
    o.color = colors[rng() % 5];
    o.mass = 0.08;
    // A free place: 10 cm from where every other was put (the robot moves them little).
    for (int tries = 0; tries < 100; ++tries) {
      const double x = 0.38 + 0.2 * std::uniform_real_distribution<double>(0, 1)(rng);
      const double y = -0.18 + 0.36 * std::uniform_real_distribution<double>(0, 1)(rng);
      o.at = {x, y};
      if (std::all_of(on_table.begin(), on_table.end(),
                      [&](const auto& other) { return (other.second - o.at).norm() > 0.1; })) {
        break;
      }
    }
    return o;
  };
  for (int i = 0; i < 2; ++i) {
    s.objects.push_back(object());
    s.objects.back().at = {0.45, i == 0 ? -0.12 : 0.12};
    on_table.emplace_back(s.objects.back().id, s.objects.back().at);
  }
  for (double t = 60; t < s.duration_s; t += std::uniform_real_distribution<double>(40, 160)(rng)) {
    sim::Event e;
    e.when.at_s = t;
    if (on_table.size() >= 3 || (on_table.size() >= 1 && rng() % 3 == 0)) {
      const std::size_t k = rng() % on_table.size();
      e.kind = sim::Event::Kind::RemoveObject;
      e.id = on_table[k].first;
      on_table.erase(on_table.begin() + static_cast<std::ptrdiff_t>(k));
    } else {
      e.kind = sim::Event::Kind::AddObject;
      e.object = object();
      on_table.emplace_back(e.object.id, e.object.at);
    }
    s.events.push_back(e);
  }
  return s;
}

}  // namespace

// A soak is at most this long: its events (one every 100 s on average) are made before it runs.
constexpr double kMaxHours = 1000;

int soak(std::span<const std::string_view> args) {
  double hours = 1, every_min = 10;
  std::uint32_t seed = 1;
  bool json = false;
  Args command("soak", kUsage);
  command.app().add_option("--hours", hours)->check(within(0.001, kMaxHours));
  command.app().add_option("--every", every_min)->check(within(0.01, 60000));
  command.app().add_option("--seed", seed)->check(at_least(1));
  command.app().add_flag("--json", json);
  if (const std::optional<int> done = command.parse(args)) return *done;
  const sim::Scenario scenario = soak_scenario(hours, seed);
  sim::RunOptions options;
  options.install = trisk_behaviors();
  options.max_trace_bytes = ~std::uint64_t{0};  // hashed only, never kept
  // Every `every` ticks: the engine's size.
  struct Sample : sim::RunObserver {
    Sample(Tick e, bool j) : every(e), json(j) {}
    void ticked(const Engine& engine, const hal::Robot&) override {
      if (engine.now() < next) return;
      next += every;
      std::size_t objects = 0;
      for (const auto& [id, s] : engine.belief().schemas()) objects += s.type == SchemaType::Object;
      const double minutes = static_cast<double>(engine.now()) / 6000.0;
      if (json) {
        std::printf(
            "%s{\"sim_min\": %.1f, \"rss_mb\": %.1f, \"processes\": %zu, \"schemas\": "
            "%zu, \"object_schemas\": %zu, \"history_entries\": %zu}\n",
            engine.now() <= 1 ? " " : ",", minutes, rss_mb(), engine.live_processes(),
            engine.belief().schemas().size(), objects, history_entries(engine));
      } else {
        std::printf(
            "%7.1f min  rss %7.1f MB  processes %5zu  schemas %4zu (objects %2zu)  "
            "history entries %9zu\n",
            minutes, rss_mb(), engine.live_processes(), engine.belief().schemas().size(), objects,
            history_entries(engine));
      }
      std::fflush(stdout);
    }
    const Tick every;
    const bool json;
    Tick next = 0;
  } sample(static_cast<Tick>(every_min * 60 * 100), json);
  options.observers = {&sample};
  if (json) std::printf("[\n");
  const sim::RunReport report = sim::run_scenario(scenario, scenario_model(scenario), options);
  if (json) std::printf("]\n");
  std::fprintf(stderr,
               "osm soak: %.2f simulated hours, %llu trace records, robot said %zu things\n", hours,
               static_cast<unsigned long long>(report.trace_events), report.said.size());
  return 0;
}

}  // namespace osm::cli
