// `osm`: the command line of the Object Schema Model engine.
#include <csignal>
#include <cstdio>
#include <exception>
#include <new>
#include <string_view>
#include <vector>

#include "engine/base/partial_files.hpp"
#include "tools/cli/commands.hpp"

namespace {

constexpr const char* kUsage =
    "usage: osm SUBCOMMAND [ARGS...]\n"
    "\n"
    "subcommands:\n"
    "  run      run a scenario file (or every one in a folder) with the simulated robot and\n"
    "           check its expectations\n"
    "  replay   run a trace's scenario again and check that the trace is the same\n"
    "  golden   check or update the golden trace digests of the scenarios\n"
    "  token-test  give the simulated robot the Token Test and score it\n"
    "  understand  what the robot makes of utterances, without running the body\n"
    "  corpus      give the simulated robot a corpus of what people say and score it\n"
    "  soak     run for hours with objects coming and going, printing memory and counts\n"
    "  demo     run the engine demo and narrate what every behavior process does\n"
    "  bench    measure the engine (osm bench scheduler --json)\n"
    "  train    make a training file (osm train colors for the segmenter)\n"
    "  listen   print the words the speech recognizer hears in WAV recordings\n"
    "  speak    speak a sentence into a WAV file\n"
    "  sim-node run the simulator as a ROS node, for osm run --hal ros (docs/ros.md)\n"
    "\n"
    "osm SUBCOMMAND --help shows a subcommand's options.\n";

// The subcommand's exit status.
int dispatch(std::string_view command, std::span<const std::string_view> rest) {
  if (command == "demo") return osm::cli::demo(rest);
  if (command == "run") return osm::cli::run(rest);
  if (command == "bench") return osm::cli::bench(rest);
  if (command == "train") return osm::cli::train(rest);
  if (command == "golden") return osm::cli::golden(rest);
  if (command == "token-test") return osm::cli::token_test(rest);
  if (command == "understand") return osm::cli::understand(rest);
  if (command == "corpus") return osm::cli::corpus(rest);
  if (command == "replay") return osm::cli::replay(rest);
  if (command == "soak") return osm::cli::soak(rest);
  if (command == "listen") return osm::cli::listen(rest);
  if (command == "speak") return osm::cli::speak(rest);
  if (command == "sim-node") return osm::cli::sim_node(rest);
  std::fprintf(stderr, "osm: unknown subcommand '%.*s'\n\n%s", static_cast<int>(command.size()),
               command.data(), kUsage);
  return 2;
}

void say_failure(std::string_view command, const char* what) {
  std::fprintf(stderr, "osm %.*s: %s\n", static_cast<int>(command.size()), command.data(), what);
}

}  // namespace

// Every error a subcommand does not answer itself ends here as "osm NAME: what went wrong" and
// exit status 2 — the input or the environment (a file system error, memory, a library's
// exception) — never `terminate`; 1 is kept for a failed check.
int main(int argc, char** argv) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string_view command = args.front();
  const std::span<const std::string_view> rest(args.data() + 1, args.size() - 1);
  if (command == "-h" || command == "--help" || command == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  // Past `ulimit -f` a write fails (EFBIG) and the writer says so, instead of the signal ending
  // the process with its output half written.
  std::signal(SIGXFSZ, SIG_IGN);
  // Interrupted, no output is left half written beside its target.
  osm::remove_partial_files_on_signals();
  try {
    return dispatch(command, rest);
  } catch (const std::bad_alloc&) {
    say_failure(command, "out of memory (an input asked for more than this machine has)");
  } catch (const std::exception& e) {
    say_failure(command, e.what());
  } catch (...) {
    say_failure(command, "an unexpected error");
  }
  return 2;
}

bool osm::cli::wants_help(std::span<const std::string_view> args) {
  for (std::string_view a : args) {
    if (a == "-h" || a == "--help") return true;
  }
  return false;
}
