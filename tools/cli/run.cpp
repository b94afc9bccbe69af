// `osm run FILE.yaml`: run a scenario with the simulated Trisk and check its expectations (a
// folder: tools/cli/batch.hpp).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "engine/base/output_file.hpp"
#include "sim/scenario_run.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/bag.hpp"
#include "tools/cli/batch.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/ros.hpp"
#include "tools/cli/scenario_setup.hpp"
#include "tools/cli/speech.hpp"
#include "tools/cli/trace_header.hpp"
#include "tools/report/overlay.hpp"
#include "tools/report/report.hpp"
#include "tools/report/video.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm run FILE.yaml [--trace FILE] [--seed N] [--frames DIR] [--report DIR]\n"
    "                        [--video FILE.mp4] [--speak DIR] [--bag FILE.bag] [--quiet]\n"
    "                        [--progress]\n"
    "                        [--hal sim|ros [--topics FILE] [--sim-node child|external]\n"
    "                         [--ros-wait-ms N]]\n"
    "       osm run DIR [--jobs N] [--junit FILE] [--seed N] [--shard K/N]\n"
    "\n"
    "Runs a scenario (README.md \"Scenarios\") and checks its expectations against the\n"
    "simulated world and the robot's belief. Prints a narrative of what happens.\n"
    "  --trace FILE   write the JSON Lines trace to FILE (its first line a header naming the\n"
    "                 scenario, seed and build, for osm replay); written beside FILE and\n"
    "                 renamed over it once whole, so a failed run leaves FILE as it was\n"
    "  --seed N       override the scenario's seed\n"
    "  --frames DIR   write every camera frame to DIR as PNG (made if missing)\n"
    "  --quiet        print only the results\n"
    "  --progress     print '@progress SIM_S DURATION_S' once per simulated second, each\n"
    "                 unmet expectation again as '@failed LINE' and the last line as\n"
    "                 '@summary LINE' (what osm run DIR reads of each run)\n"
    "  --max-objects N, --max-scenario-kb N, --max-trace-mb N\n"
    "                 limits (default 100 objects, 1024 KB, 512 MB; at most 1048576 KB and\n"
    "                 1048576 MB): a scenario past one is\n"
    "                 refused, a run whose trace passes it stops, each with exit status 2\n"
    "  --report DIR   write an HTML report of the run to DIR/index.html (frames in DIR/frames,\n"
    "                 the run's video in DIR/video.mp4)\n"
    "  --video FILE   write the camera view with the belief overlay as an H.264 MP4 video\n"
    "  --speak DIR    speak each of the robot's utterances with espeak-ng into\n"
    "                 DIR/said-NNN-SECONDSs.wav (made if missing)\n"
    "  --bag FILE     record the run as a ROS 1 bag on simulated time: the readings on the\n"
    "                 driver's topics, the commands sent, /tf, the belief's object schemas as\n"
    "                 markers on /osm/belief, speech, the planner's events on /rosout\n"
    "                 (docs/ros.md; a build with ROS). --bag-images compressed (JPEG on\n"
    "                 IMAGE/compressed, the default), raw or none; --bag-image-rate HZ the\n"
    "                 most images a simulated second (default: every frame)\n"
    "  --hal ros      the engine here, the simulator in another process: the robot's readings\n"
    "                 and commands over ROS topics, in lockstep, the same trace as --hal sim\n"
    "                 (the default: both in this process). Needs a ROS master (ROS_MASTER_URI;\n"
    "                 docs/ros.md). --topics FILE names the topics (default hal/ros/topics.yaml);\n"
    "                 --sim-node external uses an osm sim-node already running (else one is\n"
    "                 started and stopped); --ros-wait-ms N bounds each tick's wait (10000)\n"
    "With a folder, runs every scenario below it, each in its own process, with a progress bar\n"
    "and a summary table (pass, FAIL, ERROR or the signal that ended a run; sim seconds, wall\n"
    "seconds, real-time factor):\n"
    "  --jobs N       run N scenarios at once (default 1)\n"
    "  --junit FILE   also write the results as JUnit XML\n"
    "  --shard K/N    run only the K-th of N slices of the scenarios, of about equal simulated\n"
    "                 time and the same on every machine: N CI jobs with 1/N ... N/N run each\n"
    "                 scenario once, and their JUnit files merge\n"
    "Exit status: 0 every expectation met, 1 some failed, 2 a bad scenario, a run the physics\n"
    "or a limit stopped, an output that could not be written whole, or bad usage.\n";

// The narrative (only the results when quiet) and the progress lines, on standard output.
struct Terminal : sim::RunObserver {
  Terminal(bool q, bool p) : quiet(q), progressing(p) {}
  void narrate(const std::string& line) override {
    if (!quiet) std::printf("%s\n", line.c_str());
  }
  // With --progress (a batch run's child), an unmet one is also told as `@failed LINE`.
  void expectation(const sim::ExpectationResult& result, const std::string& line) override {
    if (quiet) std::printf("%s\n", line.c_str());  // else narrated
    if (progressing && !result.met) std::printf("@failed %s\n", line.c_str());
  }
  void progress(double now_s, double duration_s) override {
    if (!progressing) return;
    std::printf("@progress %.0f %.1f\n", now_s, duration_s);
    std::fflush(stdout);
  }
  bool quiet, progressing;
};

// The report and the video, the belief overlay drawn once a frame for both.
struct Pictures : sim::RunObserver {
  void record(const Traced& e) override {
    if (report) report->record(e);
  }
  void frame(const Engine& e, const hal::Frame& f, const hal::Intrinsics& k) override {
    if (!report && !video) return;
    const cv::Mat overlaid = report::belief_overlay(e, f, k);
    if (report) report->frame(f.taken, overlaid);
    if (video) video->write(overlaid);
  }
  std::optional<report::Report> report;
  std::optional<report::OverlayVideo> video;
};

// What `osm run FILE` was asked.
struct RunRequest {
  std::string file, trace_path, frames, report_dir, video_path, speak_dir, bag_path;
  BagImages bag_images;
  std::optional<std::uint32_t> seed;
  bool quiet = false, progress = false;
  RosOptions ros;
  sim::ScenarioLimits limits;
  std::uint64_t max_trace_bytes = 0;
};

// A path as the file it names (links followed, `.` and `..` gone), whether it exists or not.
std::string same_file(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

// An output that would overwrite an input (the scenario, a scenario it comes after, an outcome
// store one of them names) or another output: what to say, before anything is written.
std::optional<std::string> clash(const RunRequest& r, const sim::Scenario& scenario) {
  std::vector<std::pair<std::string, std::string>> inputs;  // (the file, what it is)
  for (const sim::Scenario* s = &scenario; s != nullptr; s = s->after.get()) {
    inputs.emplace_back(same_file(s->file), s == &scenario
                                                ? "the scenario file"
                                                : "the scenario " + s->file + " comes after");
    if (!s->history.empty()) {
      const std::string dir = s->file.substr(0, s->file.find_last_of('/') + 1);
      inputs.emplace_back(same_file(s->history.front() == '/' ? s->history : dir + s->history),
                          "the outcome store " + s->history);
    }
  }
  std::vector<std::pair<std::string, std::string>> outputs;  // (the file, its option)
  for (const auto& [path, option] :
       {std::pair{&r.trace_path, "--trace"}, {&r.bag_path, "--bag"}, {&r.video_path, "--video"}}) {
    if (path->empty()) continue;
    const std::string file = same_file(*path);
    for (const auto& [input, what] : inputs) {
      if (file == input) return std::string(option) + " " + *path + " is " + what;
    }
    for (const auto& [earlier, other] : outputs) {
      if (file == earlier)
        return std::string(option) + " " + *path + " is " + other + "'s file too";
    }
    outputs.emplace_back(file, option);
  }
  return std::nullopt;
}

// The trace file (its header written; renamed over --trace FILE once written whole) and the
// folders asked for; an exit status if one cannot be made or an output would overwrite an input.
std::optional<int> open_outputs(const RunRequest& r, const sim::Scenario& scenario,
                                std::optional<OutputFile>& trace) {
  if (const std::optional<std::string> why = clash(r, scenario)) {
    std::fprintf(stderr, "osm run: %s; it would be overwritten\n", why->c_str());
    return 2;
  }
  if (!r.trace_path.empty()) {
    trace.emplace(r.trace_path);
    std::fputs(header_line({r.file, hex64(scenario.source_hash), r.seed.value_or(scenario.seed),
                            build_id()})
                   .c_str(),
               trace->get());
  }
  for (const std::string& dir : {r.frames, r.speak_dir}) {
    if (dir.empty()) continue;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
      std::fprintf(stderr, "osm run: cannot make the folder %s\n", dir.c_str());
      return 2;
    }
  }
  return std::nullopt;
}

// One scenario, run as asked; the exit status.
int run_file(const RunRequest& r) {
  try {
    const sim::Scenario scenario = sim::load_scenario(r.file, r.limits);
    const hal::RobotModel model = scenario_model(scenario);
    std::optional<OutputFile> trace;
    if (const std::optional<int> refused = open_outputs(r, scenario, trace)) return *refused;
    sim::RunOptions options;
    options.seed = r.seed;
    options.max_trace_bytes = r.max_trace_bytes;
    options.frames = r.frames;
    options.install = trisk_behaviors();
    options.listen = trisk_listener();
    options.trace = trace ? trace->get() : nullptr;
    Terminal terminal(r.quiet, r.progress);
    Pictures pictures;
    if (!r.report_dir.empty())
      pictures.report.emplace(r.report_dir, scenario, options.seed.value_or(scenario.seed));
    if (!r.video_path.empty()) pictures.video.emplace(r.video_path, scenario.camera_rate_hz);
    options.observers = {&terminal, &pictures};
    std::unique_ptr<sim::RunObserver> speaking;
    if (!r.speak_dir.empty()) {
      speaking = speaker(r.speak_dir);
      if (!speaking) {
        std::fputs("osm run: --speak: this osm was built without speech (meson option speech)\n",
                   stderr);
        return 2;
      }
      options.observers.push_back(speaking.get());
    }
    std::unique_ptr<RunBag> bag;
    if (!r.bag_path.empty()) {
      bag = record_bag(r.bag_path, model, r.ros.topics, r.bag_images);
      if (!bag) return 2;
      options.observers.push_back(bag->observer());
    }
    std::optional<RosRun> over_ros;
    if (r.ros.on) {
      over_ros.emplace(r.ros);
      options.world = over_ros->worlds();
      options.observers.push_back(over_ros->observer());
    }
    const sim::RunReport report = sim::run_scenario(scenario, model, options);
    if (pictures.report) pictures.report->finish(report);
    if (pictures.video) pictures.video->finish();  // a video not written whole: exit 2
    if (bag && !bag->finish()) return 2;
    // A trace that could not be written whole (a full disk, /dev/full) is an error, not a pass,
    // and leaves what was at its path before.
    if (trace) {
      try {
        trace->commit();
      } catch (const std::exception& e) {
        std::fprintf(stderr, "osm run: writing the trace failed: %s\n", e.what());
        return 2;
      }
    }
    std::size_t met = 0;
    for (const auto& x : report.results) met += x.met;
    std::printf("%s%zu of %zu expectations met; %llu trace events, trace hash %016llx\n",
                r.progress ? "@summary " : "", met, report.results.size(),
                static_cast<unsigned long long>(report.trace_events),
                static_cast<unsigned long long>(report.trace_hash));
    return report.all_met() ? 0 : 1;
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "osm run: %s\n", e.what());
    return 2;
  } catch (const sim::RunLimitError& e) {
    std::fprintf(stderr, "osm run: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "osm run: %s: %s\n", r.file.c_str(), e.what());
    return 2;
  }
}

}  // namespace

int run(std::span<const std::string_view> args) {
  RunRequest r;
  BatchOptions batch;
  std::size_t max_scenario_kb = r.limits.max_bytes >> 10;
  std::uint64_t max_trace_mb = sim::RunOptions{}.max_trace_bytes >> 20;
  std::string hal = "sim", sim_node = "child";
  Args command("run", kUsage);
  CLI::App& app = command.app();
  app.add_option("FILE", r.file)->required();
  app.add_flag("--quiet", r.quiet);
  app.add_flag("--progress", r.progress);
  app.add_option("--trace", r.trace_path);
  app.add_option("--frames", r.frames);
  app.add_option("--speak", r.speak_dir);
  app.add_option("--report", r.report_dir);
  app.add_option("--video", r.video_path);
  app.add_option("--bag", r.bag_path);
  app.add_option("--bag-images", r.bag_images.kind)
      ->check(CLI::IsMember({"compressed", "raw", "none"}));
  app.add_option("--bag-image-rate", r.bag_images.rate_hz)->check(positive());
  app.add_option("--hal", hal)->check(CLI::IsMember({"sim", "ros"}));
  app.add_option("--topics", r.ros.topics);
  app.add_option("--sim-node", sim_node)->check(CLI::IsMember({"child", "external"}));
  app.add_option("--ros-wait-ms", r.ros.wait_ms)->check(at_least(1));
  app.add_option("--junit", batch.junit);
  app.add_option("--seed", r.seed)->check(at_least(0));
  app.add_option("--max-objects", r.limits.max_objects)->check(at_least(1));
  // (Bounded so that the byte counts they make fit: 1 GiB of scenario, 1 TiB of trace.)
  app.add_option("--max-scenario-kb", max_scenario_kb)->check(within(1, 1 << 20));
  app.add_option("--max-trace-mb", max_trace_mb)->check(within(1, 1 << 20));
  app.add_option("--jobs", batch.jobs)->check(at_least(1));
  std::string shard;
  app.add_option("--shard", shard);
  if (const std::optional<int> done = command.parse(args)) return *done;
  r.ros.on = hal == "ros";
  r.ros.external_sim = sim_node == "external";
  r.limits.max_bytes = max_scenario_kb << 10;
  r.max_trace_bytes = max_trace_mb << 20;
  std::error_code ec;
  const bool folder = std::filesystem::is_directory(r.file, ec);
  if (!shard.empty()) {
    char rest = 0;
    if (std::sscanf(shard.c_str(), "%d/%d%c", &batch.shard, &batch.shards, &rest) != 2 ||
        batch.shards < 1 || batch.shards > 100'000 || batch.shard < 1 ||
        batch.shard > batch.shards) {
      return command.refuse("--shard: expected K/N with 1 <= K <= N (e.g. 2/3), not '" + shard +
                            "'");
    }
    if (!folder) return command.refuse("--shard is for a folder of scenarios");
  }
  if (!folder) return run_file(r);
  if (!r.trace_path.empty() || !r.frames.empty() || !r.report_dir.empty() ||
      !r.video_path.empty() || !r.speak_dir.empty() || !r.bag_path.empty() || r.ros.on) {
    return command.refuse(
        "--trace, --frames, --report, --video, --speak, --bag and --hal ros are for one "
        "scenario, not a folder");
  }
  batch.seed = r.seed;
  return run_batch(r.file, batch);
}

}  // namespace osm::cli
