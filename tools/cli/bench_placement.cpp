// `osm bench placement`: how well the robot puts one token in a relation to another on random
// Token Test boards (thesis §4.9 "put X to the left of Y", §5.2 Part V) — boards laid out from
// seeds nobody chose, full (20 tokens) and sparse (the 10 large) in turn, and for each board and
// each relation a pair of tokens drawn from the seed: "Put <A> <relation> <B>." said after the
// robot has looked, one run each, judged as the scenarios judge a `relation` expectation.
//
//  success           per relation and in all: the share of runs that end with A in the relation
//                    to B (the judge's definition) and nothing off the table
//  miss_p50_m, miss_p95_m
//                    how far A ended from where the relation would hold (0 where it holds): for
//                    `on`, how far its centre is past 5 cm from B's, or its height outside 2-7 cm
//                    above B's; for `beside`, past 20 cm, or its height more than 3 cm from B's
//                    (on something else); for a direction, how far it falls short of being 3 cm
//                    that way of B and more that way than across
//  apart_p50_m, apart_p95_m
//                    per relation, how far apart A's and B's centres ended on the table, of the
//                    runs that placed A (people asking for "next to" allow 12-13 cm)
//  carries           CarryTo processes started; failed_carries_per_100 those that ended failed
//                    (the hand lost the token on the way, or could not go on), per 100
//  fell_off          tokens that fell off the table, all runs
//  sim_s_per_placement  mean simulated seconds from the request to the end of the robot's last
//                    request (its plan root), of the runs that placed A
//  real_time_factor  simulated seconds over wall seconds, all runs
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "behaviors/class_names.hpp"
#include "sim/board.hpp"
#include "sim/scenario_run.hpp"
#include "sim/token_trial.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/data.hpp"
#include "tools/cli/scenario_setup.hpp"
#include "tools/cli/timing.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm bench placement [--boards N] [--seed S] [--relations LIST] [--patience S]\n"
    "                           [--verbose] [--json]\n"
    "\n"
    "Lays out N random Token Test boards (seeds S, S+1, ...; default 20 boards from seed 1;\n"
    "full and sparse in turn) and on each, for every relation (on, beside, behind, in front of,\n"
    "to the left of, to the right of), asks \"Put <A> <relation> <B>.\" of a pair drawn from the\n"
    "seed, one run each (--patience seconds after the request, default 60). Per relation: the\n"
    "share placed (the scenarios' `relation` judgement, nothing off the table), how far A ended\n"
    "from where the relation holds (p50, p95); in all: carries and failed carries per 100,\n"
    "tokens off the table, simulated seconds per placement, the real-time factor.\n"
    "  --relations LIST  only these, comma-separated: on, beside, behind, in_front_of, left_of,\n"
    "                    right_of (default all)\n"
    "  --verbose  print each run that failed\n"
    "  --json     print one JSON object instead of a table\n"
    "Exit status: 0 measured, 2 bad usage.\n";

struct Relation {
  const char* name;   // as the judge names it (sim/scenario.hpp's `relation`)
  const char* words;  // as said
};
constexpr std::array<Relation, 6> kRelations = {{{"on", "on"},
                                                 {"beside", "beside"},
                                                 {"behind", "behind"},
                                                 {"in_front_of", "in front of"},
                                                 {"left_of", "to the left of"},
                                                 {"right_of", "to the right of"}}};

struct Options {
  std::vector<std::string> relations;  // none: all
  int boards = 20;
  std::uint32_t seed = 1;
  double look_s = 3, patience_s = 60;
  bool verbose = false, json = false;
};

struct PerRelation {
  int runs = 0, placed = 0;
  std::vector<double> miss;
  std::vector<double> apart;  // the centres' distance on the table, of the runs placed
};

struct Tally {
  std::map<std::string, PerRelation> by;
  int carries = 0, failed_carries = 0, fell = 0, placed = 0;
  double placement_s = 0, sim_s = 0, wall_s = 0;
  std::vector<std::string> notes;
};

// How far `d` (A's centre from B's, m) is from holding `relation`: 0 where it holds.
double miss_of(const std::string& relation, const Eigen::Vector3d& d) {
  const double across = d.head<2>().norm();
  if (relation == "on") return std::max({0.0, across - 0.05, 0.02 - d.z(), d.z() - 0.07});
  if (relation == "beside") return std::max({0.0, across - 0.2, std::abs(d.z()) - 0.03});
  const Eigen::Vector2d way = *sim::direction_vector(relation == "left_of"    ? "left"
                                                     : relation == "right_of" ? "right"
                                                     : relation == "behind"   ? "back"
                                                                              : "forward");
  const double along = d.head<2>().dot(way);
  const double aside = std::abs(d.x() * way.y() - d.y() * way.x());
  return std::max({0.0, 0.03 - along, aside - along});
}

// The carries of a run: CarryTo processes started, and those that ended failed.
struct Carries : sim::RunObserver {
  void record(const Traced& e) override {
    if (const auto* c = std::get_if<events::ProcessCreated>(&e.event)) {
      if (c->cls == behaviors::kCarryTo) carrying.insert(c->pid), ++started;
    } else if (const auto* f = std::get_if<events::ProcessFinished>(&e.event)) {
      if (carrying.erase(f->pid) > 0 && !f->ok) ++failed;
    }
  }
  std::set<ProcessId> carrying;
  int started = 0, failed = 0;
};

// When the robot was last done with a request: the end of the social motivation's last root.
struct LastRequest : sim::RunObserver {
  void record(const Traced& e) override {
    if (const auto* r = std::get_if<events::PlanRootEnded>(&e.event);
        r && r->motivation == "social") {
      at = e.tick;
    }
  }
  void ticked(const Engine& engine, const hal::Robot&) override {
    tick_s = static_cast<double>(engine.tick_period()) / 1e6;
  }
  double at_s() const { return static_cast<double>(at) * tick_s; }
  Tick at = 0;
  double tick_s = 0;
};

void place(const Options& opt, const hal::RobotModel& model, std::uint32_t seed,
           const sim::BoardSpec& board, const Relation& relation, const sim::TokenKind& a,
           const sim::TokenKind& b, Tally& tally) {
  sim::TokenTrial trial = sim::touch_trial(board, seed, {a});
  trial.look_s = opt.look_s;
  trial.patience_s = opt.patience_s;
  trial.say =
      "Put " + sim::token_phrase(a) + " " + relation.words + " " + sim::token_phrase(b) + ".";
  sim::Scenario s = sim::trial_scenario(trial);
  s.name = "bench-placement";
  sim::Expectation related;
  related.kind = sim::Expectation::Kind::Relation;
  related.objects = {a.id(), b.id()};
  related.relation = relation.name;
  related.text = trial.say;
  s.expectations = {related};

  sim::RunOptions run;
  static const sim::InstallBehaviors install = trisk_behaviors();  // the models loaded once
  run.install = install;
  Carries carries;
  LastRequest last;
  run.observers = {&carries, &last};
  const Clock::time_point start = Clock::now();
  const sim::RunReport report = sim::run_scenario(s, model, run);
  tally.wall_s += elapsed_ns(start) / 1e9;
  tally.sim_s += s.duration_s;

  tally.carries += carries.started;
  tally.failed_carries += carries.failed;
  tally.fell += static_cast<int>(report.fell.size());
  PerRelation& r = tally.by[relation.name];
  ++r.runs;
  const sim::GroundTruth::Object* at_a = nullptr;
  const sim::GroundTruth::Object* at_b = nullptr;
  for (const sim::GroundTruth::Object& o : report.rest) {
    if (o.id == a.id()) at_a = &o;
    if (o.id == b.id()) at_b = &o;
  }
  const bool placed = report.all_met() && report.fell.empty();
  r.miss.push_back(at_a && at_b ? miss_of(relation.name, at_a->at - at_b->at) : 1.0);
  if (placed) {
    ++r.placed;
    if (at_a && at_b) r.apart.push_back((at_a->at - at_b->at).head<2>().norm());
    ++tally.placed;
    tally.placement_s += last.at_s() - opt.look_s;
  } else {
    tally.notes.push_back("board " + std::to_string(seed) + ": \"" + trial.say +
                          "\": " + report.results.front().observed +
                          (report.fell.empty() ? "" : ", " + report.fell.front().id + " fell") +
                          "; said \"" + (report.said.empty() ? "" : report.said.back()) + "\"");
  }
}

bool asked(const Options& opt, const Relation& r) {
  return opt.relations.empty() ||
         std::find(opt.relations.begin(), opt.relations.end(), r.name) != opt.relations.end();
}

double share(int n, int of) { return of > 0 ? static_cast<double>(n) / of : 0.0; }

double percentile(std::vector<double> v, int p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, v.size() * static_cast<std::size_t>(p) / 100)];
}

}  // namespace

int bench_placement(std::span<const std::string_view> args) {
  Options opt;
  Args command("bench placement", kUsage);
  CLI::App& app = command.app();
  app.add_flag("--json", opt.json);
  app.add_flag("--verbose", opt.verbose);
  app.add_option("--boards", opt.boards)->check(at_least(1));
  app.add_option("--seed", opt.seed)->check(at_least(0));
  app.add_option("--patience", opt.patience_s)->check(within(10, 600));
  std::vector<std::string> names;
  for (const Relation& r : kRelations) names.push_back(r.name);
  app.add_option("--relations", opt.relations)->delimiter(',')->check(CLI::IsMember(names));
  if (const std::optional<int> done = command.parse(args)) return *done;
  const hal::RobotModel model = hal::RobotModel::load(model_path());
  Tally tally;
  for (int n = 0; n < opt.boards; ++n) {
    const std::uint32_t seed = opt.seed + static_cast<std::uint32_t>(n);
    sim::BoardSpec board;
    board.tokens = n % 2 == 0 ? sim::BoardSpec::Tokens::All : sim::BoardSpec::Tokens::Large;
    const std::vector<sim::TokenKind> kinds = sim::board_tokens(board.tokens);
    std::mt19937_64 rng(seed);
    for (const Relation& relation : kRelations) {
      const std::size_t i = rng() % kinds.size();  // drawn for every relation: the same pairs
      const std::size_t j = (i + 1 + rng() % (kinds.size() - 1)) % kinds.size();
      if (!asked(opt, relation)) continue;
      place(opt, model, seed, board, relation, kinds[i], kinds[j], tally);
    }
    if (!opt.json) {
      std::fprintf(stderr, "\rboard %d of %d", n + 1, opt.boards);
      std::fflush(stderr);
    }
  }
  if (!opt.json) std::fputc('\n', stderr);
  if (opt.verbose) {
    for (const std::string& n : tally.notes) std::fprintf(stderr, "%s\n", n.c_str());
  }
  int runs = 0;
  std::vector<double> all_miss;
  for (const auto& [name, r] : tally.by) {
    runs += r.runs;
    all_miss.insert(all_miss.end(), r.miss.begin(), r.miss.end());
  }
  const double rtf = tally.sim_s / tally.wall_s;
  const double per_placement = tally.placed > 0 ? tally.placement_s / tally.placed : 0.0;
  const double failed_per_100 = 100 * share(tally.failed_carries, tally.carries);
  if (opt.json) {
    std::printf("{\"boards\": %d, \"seed\": %u, \"runs\": %d, \"relations\": {", opt.boards,
                opt.seed, runs);
    bool first = true;
    for (const Relation& relation : kRelations) {
      if (!asked(opt, relation)) continue;
      const PerRelation& r = tally.by[relation.name];
      std::printf(
          "%s\"%s\": {\"runs\": %d, \"success\": %.4f, \"miss_p50_m\": %.4f, "
          "\"miss_p95_m\": %.4f, \"apart_p50_m\": %.4f, \"apart_p95_m\": %.4f}",
          first ? "" : ", ", relation.name, r.runs, share(r.placed, r.runs), percentile(r.miss, 50),
          percentile(r.miss, 95), percentile(r.apart, 50), percentile(r.apart, 95));
      first = false;
    }
    std::printf(
        "}, \"success\": %.4f, \"miss_p50_m\": %.4f, \"miss_p95_m\": %.4f, "
        "\"carries\": %d, \"failed_carries_per_100\": %.2f, \"fell_off\": %d, "
        "\"sim_s_per_placement\": %.2f, \"real_time_factor\": %.2f, \"wall_s\": %.1f}\n",
        share(tally.placed, runs), percentile(all_miss, 50), percentile(all_miss, 95),
        tally.carries, failed_per_100, tally.fell, per_placement, rtf, tally.wall_s);
    return 0;
  }
  std::printf("boards            %d (seeds %u-%u, full and sparse in turn), %d runs\n", opt.boards,
              opt.seed, opt.seed + static_cast<std::uint32_t>(opt.boards) - 1, runs);
  for (const Relation& relation : kRelations) {
    if (!asked(opt, relation)) continue;
    const PerRelation& r = tally.by[relation.name];
    std::printf(
        "%-16s  %6.1f %% of %d placed, miss p50 %.3f m, p95 %.3f m; apart p50 %.3f m, "
        "p95 %.3f m\n",
        relation.words, 100 * share(r.placed, r.runs), r.runs, percentile(r.miss, 50),
        percentile(r.miss, 95), percentile(r.apart, 50), percentile(r.apart, 95));
  }
  std::printf("all               %6.1f %% placed\n", 100 * share(tally.placed, runs));
  std::printf("carries           %d, %.1f failed per 100\n", tally.carries, failed_per_100);
  std::printf("off the table     %d\n", tally.fell);
  std::printf("s per placement   %6.2f simulated\n", per_placement);
  std::printf("real-time factor  %6.2f (%.0f s simulated in %.1f s)\n", rtf, tally.sim_s,
              tally.wall_s);
  return 0;
}

}  // namespace osm::cli
