// `osm run FILE.yaml`: run a scenario with the simulated Trisk and check its expectations.
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/scenario_run.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/scenario_setup.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm run FILE.yaml [--trace FILE] [--seed N] [--frames DIR] [--quiet]\n"
    "\n"
    "Runs a scenario (README.md \"Scenarios\") and checks its expectations against the\n"
    "simulated world and the robot's belief. Prints a narrative of what happens.\n"
    "  --trace FILE   write the JSON Lines trace to FILE\n"
    "  --seed N       override the scenario's seed\n"
    "  --frames DIR   write every camera frame to DIR as PNG (made if missing)\n"
    "  --quiet        print only the results\n"
    "Exit status: 0 every expectation met, 1 some failed, 2 a bad scenario or bad usage.\n";

}  // namespace

int run(std::span<const std::string_view> args) {
  if (wants_help(args)) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  std::string file, trace_path, frames;
  std::optional<std::uint32_t> seed;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--quiet") {
      quiet = true;
    } else if (args[i] == "--trace" && i + 1 < args.size()) {
      trace_path = args[++i];
    } else if (args[i] == "--frames" && i + 1 < args.size()) {
      frames = args[++i];
    } else if (args[i] == "--seed" && i + 1 < args.size()) {
      const std::string_view v = args[++i];
      std::uint32_t n = 0;
      auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
      if (ec != std::errc() || end != v.data() + v.size()) {
        std::fprintf(stderr, "osm run: --seed takes a whole number, not '%.*s'\n",
                     static_cast<int>(v.size()), v.data());
        return 2;
      }
      seed = n;
    } else if (file.empty() && !args[i].starts_with("-")) {
      file = args[i];
    } else {
      std::fprintf(stderr, "osm run: unexpected argument '%.*s'\n\n%s",
                   static_cast<int>(args[i].size()), args[i].data(), kUsage);
      return 2;
    }
  }
  if (file.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  try {
    const sim::Scenario scenario = sim::load_scenario(file);
    const hal::RobotModel model = scenario_model(scenario);
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> trace(nullptr, &std::fclose);
    if (!trace_path.empty()) {
      trace.reset(std::fopen(trace_path.c_str(), "w"));
      if (!trace) {
        std::fprintf(stderr, "osm run: cannot write %s\n", trace_path.c_str());
        return 2;
      }
    }
    if (!frames.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(frames, ec);
      if (ec || !std::filesystem::is_directory(frames)) {
        std::fprintf(stderr, "osm run: cannot make the folder %s\n", frames.c_str());
        return 2;
      }
    }
    sim::RunOptions options;
    options.seed = seed;
    options.frames = frames;
    options.install = trisk_behaviors();
    options.trace = trace.get();
    options.narrate = [&](const std::string& line) {
      const bool result = line.starts_with("met ") || line.starts_with("FAILED");
      if (!quiet || result) std::printf("%s\n", line.c_str());
    };
    const sim::RunReport report = sim::run_scenario(scenario, model, options);
    std::size_t met = 0;
    for (const auto& r : report.results) met += r.met;
    std::printf("%zu of %zu expectations met; %llu trace events, trace hash %016llx\n", met,
                report.results.size(), static_cast<unsigned long long>(report.trace_events),
                static_cast<unsigned long long>(report.trace_hash));
    return report.all_met() ? 0 : 1;
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "osm run: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "osm run: %s: %s\n", file.c_str(), e.what());
    return 2;
  }
}

}  // namespace osm::cli
