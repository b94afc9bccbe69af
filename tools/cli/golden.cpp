// `osm golden check|update [SCENARIO...]`: the golden trace digests of tests/golden/
// (sim/trace_digest.hpp) — check that every scenario's trace is what it was, or accept a
// deliberate change and say what changed.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/base/input_file.hpp"
#include "engine/base/output_file.hpp"
#include "sim/trace_digest.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/scenario_files.hpp"
#include "tools/cli/scenario_setup.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm golden check|update [SCENARIO.yaml|DIR ...] [--dir GOLDEN_DIR]\n"
    "\n"
    "The golden trace digests (hash, records by kind, the running hash at each simulated second)\n"
    "of the scenarios; the scenarios test suite fails when a trace no longer matches its digest.\n"
    "  check    run each scenario and compare its trace with its golden digest\n"
    "  update   run each scenario and write its digest, printing what changed\n"
    "Scenarios: the files and folders named, or every scenario under scenarios/.\n"
    "  --dir GOLDEN_DIR   where the digests are (default: tests/golden of the source tree)\n"
    "Exit status: 0 all match (check) or written (update), 1 a trace differs (check), 2 bad\n"
    "usage, a bad scenario or a digest made on a machine whose floating point differs.\n";

std::vector<std::string> scenario_files(const std::vector<std::string>& named) {
  std::vector<std::string> out;
  for (const std::string& n : named) {
    std::error_code ec;
    if (!std::filesystem::is_directory(n, ec)) {
      out.push_back(n);
      continue;
    }
    const ScenarioFiles found = scenario_files_below(n);
    for (const std::string& why : found.skipped) {
      std::fprintf(stderr, "osm golden: skipped %s\n", why.c_str());
    }
    out.insert(out.end(), found.files.begin(), found.files.end());
  }
  return out;
}

// A path as a person here would type it: relative to the working folder when inside it.
std::string shown(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path rel =
      std::filesystem::path(path).lexically_relative(std::filesystem::current_path(ec));
  return rel.empty() || rel.begin()->string() == ".." ? path : rel.string();
}

// None when there is no digest yet; a digest file that cannot be read is an error.
std::optional<sim::TraceDigest> read_digest(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return std::nullopt;
  return sim::parse_digest(read_input(path, 1 << 20, "the golden digest"), path);
}

sim::TraceDigest digest_of_run(const std::string& file) {
  const sim::Scenario scenario = sim::load_scenario(file);
  sim::RunOptions options;
  static const sim::InstallBehaviors install = trisk_behaviors();  // the models loaded once
  options.install = install;
  options.listen = trisk_listener();
  sim::TraceDigester digester;
  options.observers = {&digester};
  sim::run_scenario(scenario, scenario_model(scenario), options);
  return digester.finish();
}

}  // namespace

int golden(std::span<const std::string_view> args) {
  std::string action;
  std::string dir = std::string(OSM_SOURCE_DIR) + "/tests/golden";
  std::vector<std::string> named;
  Args command("golden", kUsage);
  command.app().add_option("ACTION", action)->required()->check(CLI::IsMember({"check", "update"}));
  command.app().add_option("FILES", named);
  command.app().add_option("--dir", dir);
  if (const std::optional<int> done = command.parse(args)) return *done;
  const bool update = action == "update";
  const std::string scenarios = std::string(OSM_SOURCE_DIR) + "/scenarios";
  if (named.empty()) named.push_back(scenarios);
  int status = 0, changed = 0, files = 0;
  try {
    for (const std::string& file : scenario_files(named)) {
      ++files;
      const std::string path = sim::golden_path(dir, scenarios, file);
      const std::optional<sim::TraceDigest> old = read_digest(path);
      const sim::TraceDigest now = digest_of_run(file);
      if (old && old->platform != now.platform && !update) {
        std::fprintf(stderr,
                     "osm golden: %s was made on a machine whose floating point differs from "
                     "this one's (platform %016llx, here %016llx): it cannot be compared\n",
                     path.c_str(), static_cast<unsigned long long>(old->platform),
                     static_cast<unsigned long long>(now.platform));
        status = 2;
        continue;
      }
      const std::vector<std::string> diff =
          old ? sim::golden_differences(*old, now)
              : std::vector<std::string>{"no golden digest yet (" + shown(path) + ")"};
      if (!diff.empty()) ++changed;
      std::printf("%s %s\n", diff.empty() ? "same   " : (update ? "updated" : "CHANGED"),
                  shown(file).c_str());
      for (const std::string& line : diff) std::printf("    %s\n", line.c_str());
      if (update && !diff.empty()) {
        std::filesystem::create_directories(std::filesystem::path(path).parent_path());
        try {
          write_whole(path, "# the golden trace digest of " +
                                std::filesystem::path(file).filename().string() +
                                " (osm golden update)\n" + sim::to_text(now));
        } catch (const std::exception& e) {
          std::fprintf(stderr, "osm golden: %s\n", e.what());
          return 2;
        }
      }
      if (!update && !diff.empty() && status == 0) status = 1;
    }
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "osm golden: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "osm golden: %s\n", e.what());
    return 2;
  }
  std::printf("%d scenarios, %d %s\n", files, changed, update ? "updated" : "changed");
  return status;
}

}  // namespace osm::cli
