// `osm bench`: the engine's benchmarks, one subcommand each.
#include <cstdio>

#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm bench BENCHMARK [--json]\n"
    "\n"
    "benchmarks:\n"
    "  scheduler   process ticks against the virtual-call floor, child calls, arbitration\n"
    "  planner     planner cycles at 10, 100 and 1000 object schemas; predictions at 1e3 and\n"
    "              1e6 stored outcomes\n"
    "  sim         physics per simulated second, camera frames, and the real-time factor of a\n"
    "              scripted pick-and-place through the HAL\n"
    "  perception  segmenting a ten-object frame at 320x240 and 640x480; the vision behaviors'\n"
    "              cost per simulated second\n"
    "  scenario    FILE.yaml: a scenario run's real-time factor and where its time goes\n"
    "  language    parsing utterances of 5, 15 and 40 words; resolving a noun phrase among\n"
    "              100 object schemas\n"
    "  tokens      random Token Test boards: whether every token is named right, and touch\n"
    "              trials scored right only if the named token alone was touched\n"
    "  placement   random Token Test boards: \"put A <relation> B\" for every relation, the\n"
    "              share placed, how far off, carries failed, tokens off the table\n"
    "  speech      the Token Test's utterances spoken by espeak-ng and decoded by pocketsphinx:\n"
    "              the share heard exactly, decoding time per second of audio\n"
    "  trace       a trace record written by the engine and by a JSON library, and read back\n"
    "\n"
    "osm bench BENCHMARK --help tells what each figure means.\n";

}  // namespace

int parse_bench_args(std::span<const std::string_view> args, const char* name, const char* usage,
                     bool& json) {
  Args command(std::string("bench ") + name, usage);
  command.app().add_flag("--json", json);
  return command.parse(args).value_or(-1);
}

int bench(std::span<const std::string_view> args) {
  if (args.empty() || ((args[0] == "--help" || args[0] == "-h"))) {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::span<const std::string_view> rest = args.subspan(1);
  if (args[0] == "scheduler") return bench_scheduler(rest);
  if (args[0] == "planner") return bench_planner(rest);
  if (args[0] == "sim") return bench_sim(rest);
  if (args[0] == "perception") return bench_perception(rest);
  if (args[0] == "scenario") return bench_scenario(rest);
  if (args[0] == "language") return bench_language(rest);
  if (args[0] == "tokens") return bench_tokens(rest);
  if (args[0] == "placement") return bench_placement(rest);
  if (args[0] == "speech") return bench_speech(rest);
  if (args[0] == "trace") return bench_trace(rest);
  std::fprintf(stderr, "osm bench: unknown benchmark '%.*s'\n\n%s",
               static_cast<int>(args[0].size()), args[0].data(), kUsage);
  return 2;
}

}  // namespace osm::cli
