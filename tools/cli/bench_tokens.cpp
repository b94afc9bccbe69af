// `osm bench tokens`: how well the robot names and touches the tokens of random Token Test boards
// (thesis §5.2) — boards laid out from seeds nobody chose, every token where the board puts it.
//
//  color_accuracy, shape_accuracy, size_accuracy
//                        of all the boards' tokens, the share whose object schema's colour, shape
//                        and size categories the words for the token admit ("large", "red",
//                        "circle"), read at the moment the request is said (after --look
//                        seconds); a token no schema tracks (within 5 cm) counts wrong for all
//                        three
//  reference_accuracy    the share of tokens that the request's noun phrase ("the large red
//                        circle") resolves to at that moment (a full match, unique)
//  location_error_p95_m  95th percentile of the distance from a tracked token to its schema's
//                        location
//  touch_success         of the touch trials (--touches a board, each "Touch the <size> <colour>
//                        <shape>." at a random token, a run of its own), the share in which the
//                        hand touched the named token and nothing else
//  touched_other_rate    the share of trials in which the hand touched any other token
//  sim_s_per_touch       mean simulated seconds from the request to touching the token (trials
//                        that touched it)
//  real_time_factor      simulated seconds over wall seconds, all runs
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "behaviors/trisk.hpp"
#include "engine/belief/reference.hpp"
#include "engine/language/parser.hpp"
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
    "usage: osm bench tokens [--boards N] [--seed S] [--gap M] [--tokens all|large]\n"
    "                        [--touches K] [--look S] [--camera WxH] [--verbose] [--json]\n"
    "\n"
    "Lays out N random Token Test boards (seeds S, S+1, ...; default 20 boards from seed 1,\n"
    "all 20 tokens, 0.02 m between neighbouring circles) and measures, for every token, whether\n"
    "the robot's colour, shape and size categories are right once it has looked (--look seconds,\n"
    "default 3) and where it believes the token is; then K touch trials a board (default 3):\n"
    "\"Touch the <size> <colour> <shape>.\" at a random token, each scored right only if the\n"
    "hand touched that token and nothing else.\n"
    "  --camera WxH  the camera's resolution, 16 to 4096 pixels each way (the robot's own by\n"
    "                default, 640x480)\n"
    "  --verbose  print each token named wrong and each failed trial\n"
    "  --json     print one JSON object instead of a table\n"
    "Exit status: 0 measured, 2 bad usage.\n";

constexpr double kTracksWithin = 0.05;  // m: a schema tracks the token nearest it within this

struct Options {
  int boards = 20, touches = 3;
  int width = sim::RenderConfig{}.width, height = sim::RenderConfig{}.height;
  std::uint32_t seed = 1;
  double look_s = 3;
  sim::BoardSpec board;
  bool verbose = false, json = false;
};

struct Tally {
  int tokens = 0, color = 0, shape = 0, size = 0, referred = 0, missing = 0;
  std::vector<double> location_errors;
  int trials = 0, succeeded = 0, touched_other = 0, hits = 0;
  double touch_s = 0;
  double sim_s = 0, wall_s = 0;
  std::vector<std::string> notes;  // what went wrong, for --verbose
};

const std::string* latest_text(const Schema& s, const std::string& field) {
  const HistoryEntry* e = s.history.latest(field);
  return e ? std::get_if<std::string>(&e->attribute()->value) : nullptr;
}

// Scores the robot's belief about every token of the board against where the board put it.
void score_belief(const Engine& engine, const Parser& parser,
                  const std::vector<sim::ObjectSpec>& board, std::uint32_t seed, Tally& tally) {
  for (const sim::ObjectSpec& o : board) {
    const sim::TokenKind kind = *sim::token_of(o.id);
    ++tally.tokens;
    const Schema* best = nullptr;
    double nearest = kTracksWithin;
    for (const auto& [id, s] : engine.belief().schemas()) {
      if (s.type != SchemaType::Object) continue;
      const HistoryEntry* loc = s.history.latest(behaviors::kLocation);
      const Vector* v = loc ? std::get_if<Vector>(&loc->attribute()->value) : nullptr;
      if (v == nullptr || v->size() < 2) continue;
      const double d = std::hypot((*v)[0] - o.at.x(), (*v)[1] - o.at.y());
      if (d <= nearest) nearest = d, best = &s;
    }
    char where[96];
    std::snprintf(where, sizeof where, "board %u: %s at (%.2f, %.2f)", seed, o.id.c_str(), o.at.x(),
                  o.at.y());
    if (best == nullptr) {
      ++tally.missing;
      tally.notes.push_back(std::string(where) + ": no schema tracks it");
      continue;
    }
    tally.location_errors.push_back(nearest);
    const behaviors::Phrase np = *behaviors::read_phrase(parser, sim::token_phrase(kind));
    std::string wrong;
    for (const DescriptionToken& token : np.tokens) {
      const std::string* v = latest_text(*best, token.field);
      const bool right = v != nullptr && token.admits(*v);
      int& count = token.field == "color"   ? tally.color
                   : token.field == "shape" ? tally.shape
                                            : tally.size;
      count += right;
      if (!right) wrong += " " + token.field + " " + (v ? *v : std::string("none"));
    }
    const ReferentSearch found = find_referent(engine.belief(), np.tokens, np.definite, false);
    tally.referred += found.referent == best->id;
    if (!wrong.empty()) tally.notes.push_back(std::string(where) + ": seen as" + wrong);
  }
}

// One touch trial: a fresh run of the board with the request said after the look.
void touch_trial(const Options& opt, const hal::RobotModel& model, const Parser& parser,
                 std::uint32_t seed, const sim::TokenKind& target, bool score_looking,
                 Tally& tally) {
  sim::TokenTrial trial = sim::touch_trial(opt.board, seed, {target});
  trial.look_s = opt.look_s;
  sim::Scenario s = sim::trial_scenario(trial);
  s.name = "bench-tokens";
  s.camera.width = opt.width;
  s.camera.height = opt.height;
  const std::vector<sim::ObjectSpec> board = sim::lay_out_board(opt.board, seed);

  sim::RunOptions run;
  static const sim::InstallBehaviors install = trisk_behaviors();  // the models loaded once
  run.install = install;
  // The belief scored once, at the first frame after the looking time.
  struct Score : sim::RunObserver {
    Score(double at_s, const Parser& l, const std::vector<sim::ObjectSpec>& b, std::uint32_t s,
          Tally& t, bool skip)
        : look_s(at_s), parser(l), board(b), seed(s), tally(t), scored(skip) {}
    void frame(const Engine& engine, const hal::Frame&, const hal::Intrinsics&) override {
      if (scored || static_cast<double>(engine.sim_time()) / 1e6 < look_s) return;
      scored = true;
      score_belief(engine, parser, board, seed, tally);
    }
    const double look_s;
    const Parser& parser;
    const std::vector<sim::ObjectSpec>& board;
    const std::uint32_t seed;
    Tally& tally;
    bool scored;
  } score(opt.look_s, parser, board, seed, tally, !score_looking);
  run.observers = {&score};
  const Clock::time_point start = Clock::now();
  const sim::RunReport report = sim::run_scenario(s, model, run);
  tally.wall_s += elapsed_ns(start) / 1e9;
  tally.sim_s += s.duration_s;

  ++tally.trials;
  const std::string id = target.id();
  bool hit = false, other = false;
  std::string touched;
  for (const auto& t : report.touched) {
    touched += (touched.empty() ? "" : ", ") + t.id;
    if (t.id == id && !hit) {
      hit = true;
      ++tally.hits;
      tally.touch_s += t.at_s - opt.look_s;
    }
    other = other || t.id != id;
  }
  tally.touched_other += other;
  tally.succeeded += hit && !other;
  if (!hit || other) {
    tally.notes.push_back("board " + std::to_string(seed) + ": \"" + trial.say + "\" touched [" +
                          touched + "], said \"" +
                          (report.said.empty() ? std::string() : report.said.back()) + "\"");
  }
}

// The arguments into `o`; the first one that is not understood, or out of range, in `bad`.
double share(int n, int of) { return of > 0 ? static_cast<double>(n) / of : 0.0; }

}  // namespace

int bench_tokens(std::span<const std::string_view> args) {
  Options opt;
  std::string camera, tokens = "all";
  Args command("bench tokens", kUsage);
  CLI::App& app = command.app();
  app.add_flag("--json", opt.json);
  app.add_flag("--verbose", opt.verbose);
  app.add_option("--boards", opt.boards)->check(at_least(1));
  app.add_option("--touches", opt.touches)->check(CLI::Range(0, 20));
  app.add_option("--seed", opt.seed)->check(at_least(0));
  app.add_option("--camera", camera);
  app.add_option("--look", opt.look_s)->check(within(0.5, 60));
  app.add_option("--gap", opt.board.gap)->check(within(0, 0.1));
  app.add_option("--tokens", tokens)->check(CLI::IsMember({"all", "large"}));
  if (const std::optional<int> done = command.parse(args)) return *done;
  if (!camera.empty()) {
    char rest = 0;
    const bool read = std::sscanf(camera.c_str(), "%dx%d%c", &opt.width, &opt.height, &rest) == 2;
    if (!read || opt.width < 16 || opt.width > 4096 || opt.height < 16 || opt.height > 4096) {
      return command.refuse("--camera takes WIDTHxHEIGHT, each 16 to 4096 pixels, not '" + camera +
                            "'");
    }
  }
  opt.board.tokens = tokens == "all" ? sim::BoardSpec::Tokens::All : sim::BoardSpec::Tokens::Large;
  const hal::RobotModel model = hal::RobotModel::load(model_path());
  const Parser parser(Grammar::load(behaviors_dir() + "/language/grammar.cfg"),
                      Lexicon::load(behaviors_dir() + "/language/lexicon.txt"));
  const std::vector<sim::TokenKind> kinds = sim::board_tokens(opt.board.tokens);
  Tally tally;
  for (int b = 0; b < opt.boards; ++b) {
    const std::uint32_t seed = opt.seed + static_cast<std::uint32_t>(b);
    std::vector<sim::TokenKind> targets = kinds;
    std::mt19937_64 rng(seed);
    for (std::size_t i = targets.size() - 1; i > 0; --i) {
      std::swap(targets[i], targets[static_cast<std::size_t>(rng() % (i + 1))]);
    }
    targets.resize(std::min<std::size_t>(targets.size(), static_cast<std::size_t>(opt.touches)));
    if (targets.empty()) targets.push_back(kinds.front());  // the looking is scored in a run
    for (std::size_t k = 0; k < targets.size(); ++k) {
      touch_trial(opt, model, parser, seed, targets[k], k == 0, tally);
    }
    if (opt.touches == 0) tally.trials = tally.succeeded = tally.touched_other = tally.hits = 0;
    if (!opt.json) {
      std::fprintf(stderr, "\rboard %d of %d", b + 1, opt.boards);
      std::fflush(stderr);
    }
  }
  if (!opt.json) std::fputc('\n', stderr);
  std::vector<double>& errors = tally.location_errors;
  std::sort(errors.begin(), errors.end());
  const double p95 =
      errors.empty() ? 0.0 : errors[std::min(errors.size() - 1, errors.size() * 95 / 100)];
  const double rtf = tally.sim_s / tally.wall_s;
  const double per_touch = tally.hits > 0 ? tally.touch_s / tally.hits : 0.0;
  if (opt.verbose) {
    for (const std::string& n : tally.notes) std::fprintf(stderr, "%s\n", n.c_str());
  }
  if (opt.json) {
    std::printf(
        "{\"boards\": %d, \"seed\": %u, \"gap_m\": %.3f, \"tokens\": %d, \"color_accuracy\": %.4f, "
        "\"shape_accuracy\": %.4f, \"size_accuracy\": %.4f, \"reference_accuracy\": %.4f, "
        "\"missing\": %d, \"location_error_p95_m\": %.4f, \"touch_trials\": %d, "
        "\"touch_success\": %.4f, \"touched_other_rate\": %.4f, \"sim_s_per_touch\": %.2f, "
        "\"real_time_factor\": %.2f, \"wall_s\": %.1f}\n",
        opt.boards, opt.seed, opt.board.gap, tally.tokens, share(tally.color, tally.tokens),
        share(tally.shape, tally.tokens), share(tally.size, tally.tokens),
        share(tally.referred, tally.tokens), tally.missing, p95, tally.trials,
        share(tally.succeeded, tally.trials), share(tally.touched_other, tally.trials), per_touch,
        rtf, tally.wall_s);
  } else {
    std::printf("boards            %d (seeds %u-%u), gap %.3f m, %d tokens\n", opt.boards, opt.seed,
                opt.seed + static_cast<std::uint32_t>(opt.boards) - 1, opt.board.gap, tally.tokens);
    std::printf("colour right      %6.1f %%\n", 100 * share(tally.color, tally.tokens));
    std::printf("shape right       %6.1f %%\n", 100 * share(tally.shape, tally.tokens));
    std::printf("size right        %6.1f %%\n", 100 * share(tally.size, tally.tokens));
    std::printf("phrase resolves   %6.1f %%\n", 100 * share(tally.referred, tally.tokens));
    std::printf("not tracked       %d\n", tally.missing);
    std::printf("location p95      %6.3f m\n", p95);
    std::printf("touches right     %6.1f %% of %d\n", 100 * share(tally.succeeded, tally.trials),
                tally.trials);
    std::printf("touched another   %6.1f %%\n", 100 * share(tally.touched_other, tally.trials));
    std::printf("s per touch       %6.2f simulated\n", per_touch);
    std::printf("real-time factor  %6.2f (%.0f s simulated in %.1f s)\n", rtf, tally.sim_s,
                tally.wall_s);
  }
  return 0;
}

}  // namespace osm::cli
