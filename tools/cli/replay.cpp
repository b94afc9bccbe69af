// `osm replay TRACE`: runs the scenario named in a trace's header (tools/cli/trace_header.hpp)
// again with its seed and checks, record by record, that the new trace is the recorded one; on
// divergence it prints the first record that differs, its tick, and the records before it.
#include <cstdio>
#include <deque>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/base/input_file.hpp"
#include "engine/trace/trace_reader.hpp"
#include "sim/scenario_run.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/scenario_setup.hpp"
#include "tools/cli/trace_header.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm replay TRACE [--scenario FILE] [--context N]\n"
    "\n"
    "Runs the scenario named in the header of TRACE (a trace `osm run --trace` wrote) with the\n"
    "same seed and compares the new trace with it record by record. An outcome store the\n"
    "scenario names is read from a private copy: replaying never writes it.\n"
    "  --scenario FILE   the scenario file, if it is no longer where the header says (without\n"
    "                    it, a scenario of that name beside TRACE is taken)\n"
    "  --context N       how many records before a divergence to print (default 5)\n"
    "Exit status: 0 the same trace, 1 it diverges, 2 bad usage, an unreadable trace or a\n"
    "scenario that changed since the trace was made.\n";

constexpr double kTicksPerSecond = 100;

// A trace is at most this large (a Token Test board's is a few megabytes).
constexpr std::size_t kMaxTraceBytes = 1u << 30;

// The first difference between the recorded trace and the new one.
struct Divergence {
  std::size_t index = 0;           // the record's position, from 1
  std::string recorded, replayed;  // either empty where that trace had ended
  std::deque<std::string> before;  // the records before it, the same in both
};

std::string tick_of(const std::string& record) {
  const auto r = TraceRecord::parse(record);
  if (!r || r->tick() < 0) return "no tick";
  char buf[64];
  std::snprintf(buf, sizeof buf, "tick %lld, %.2f s", static_cast<long long>(r->tick()),
                static_cast<double>(r->tick()) / kTicksPerSecond);
  return buf;
}

// Each record of the new run against the recorded one, up to the first that differs.
struct Comparison : sim::RunObserver {
  Comparison(const std::vector<std::string>& r, std::size_t c) : recorded(r), context(c) {}
  void record(const Traced& e) override {
    if (diverged) return;
    const std::string_view r = e.record;
    const std::string_view line = r.substr(0, r.size() - (r.ends_with('\n') ? 1 : 0));
    if (same < recorded.size() && recorded[same] == line) {
      window.emplace_back(line);
      if (window.size() > context) window.pop_front();
      ++same;
      return;
    }
    diverged = Divergence{same + 1, same < recorded.size() ? recorded[same] : "", std::string(line),
                          window};
  }
  const std::vector<std::string>& recorded;
  const std::size_t context;
  std::size_t same = 0;            // records the same so far
  std::deque<std::string> window;  // the last `context` of them
  std::optional<Divergence> diverged;
};

// The scenario a trace's header names, as written when it resolves from here; otherwise
// relative to the trace's folder, or beside the trace (a trace moved with its scenario, or
// replayed from another folder than the run's).
std::string recorded_scenario(const std::string& recorded, const std::string& trace_path) {
  namespace fs = std::filesystem;
  if (fs::exists(recorded)) return recorded;
  const fs::path folder = fs::path(trace_path).parent_path();
  for (const fs::path& candidate : {folder / recorded, folder / fs::path(recorded).filename()}) {
    if (fs::exists(candidate)) return candidate.string();
  }
  return recorded;  // the load names it as missing
}

}  // namespace

int replay(std::span<const std::string_view> args) {
  std::string trace_path, scenario_path;
  std::size_t context = 5;
  Args command("replay", kUsage);
  command.app().add_option("TRACE", trace_path)->required();
  command.app().add_option("--scenario", scenario_path);
  command.app().add_option("--context", context)->check(at_least(0));
  if (const std::optional<int> done = command.parse(args)) return *done;
  std::istringstream in;
  try {
    in.str(read_input(trace_path, kMaxTraceBytes, "the trace"));
  } catch (const InputError& e) {
    std::fprintf(stderr, "osm replay: %s\n", e.what());
    return 2;
  }
  std::string first;
  std::getline(in, first);
  const std::optional<TraceHeader> header = parse_header(first);
  if (!header) {
    std::fprintf(stderr,
                 "osm replay: %s:1: not a trace header (a trace written by osm run --trace "
                 "starts with one)\n",
                 trace_path.c_str());
    return 2;
  }
  std::vector<std::string> recorded;
  for (std::string line; std::getline(in, line);) recorded.push_back(std::move(line));
  if (scenario_path.empty()) scenario_path = recorded_scenario(header->scenario, trace_path);
  try {
    const sim::Scenario scenario = sim::load_scenario(scenario_path);
    const std::string source = hex64(scenario.source_hash);
    if (header->source != source) {
      std::fprintf(stderr,
                   "osm replay: %s has changed since the trace was made (source %s, now %s)\n",
                   scenario_path.c_str(), header->source.c_str(), source.c_str());
      return 2;
    }
    if (header->build != build_id()) {
      std::fprintf(stderr, "osm replay: note: the trace was made by build '%s', this is '%s'\n",
                   header->build.c_str(), build_id().c_str());
    }
    sim::RunOptions options;
    options.seed = header->seed;
    options.install = trisk_behaviors();
    options.listen = trisk_listener();
    Comparison compare(recorded, context);
    options.observers = {&compare};
    options.private_store = true;  // the scenario's store is read, never written
    sim::run_scenario(scenario, scenario_model(scenario), options);
    const std::size_t n = compare.same;
    std::optional<Divergence>& diverged = compare.diverged;
    if (!diverged && n < recorded.size()) {
      diverged = Divergence{n + 1, recorded[n], "", compare.window};
    }
    if (!diverged) {
      std::printf("osm replay: the same %zu records\n", n);
      return 0;
    }
    const Divergence& d = *diverged;
    std::printf("osm replay: the trace diverges at record %zu (%s):\n", d.index,
                tick_of(d.recorded.empty() ? d.replayed : d.recorded).c_str());
    std::printf("  recorded: %s\n", d.recorded.empty() ? "(the trace ends)" : d.recorded.c_str());
    std::printf("  replayed: %s\n", d.replayed.empty() ? "(the run ends)" : d.replayed.c_str());
    if (!d.before.empty()) {
      std::printf("the %zu records before it, the same in both:\n", d.before.size());
      for (const std::string& b : d.before) std::printf("  %s\n", b.c_str());
    }
    return 1;
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "osm replay: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "osm replay: %s: %s\n", scenario_path.c_str(), e.what());
    return 2;
  }
}

}  // namespace osm::cli
