// The `osm` command line's subcommands. Each takes its arguments after the subcommand name and
// returns the process exit status: 0 success, 1 a failed check, 2 bad usage or input.
#pragma once
#include <span>
#include <string_view>

namespace osm::cli {

int demo(std::span<const std::string_view> args);
int run(std::span<const std::string_view> args);
int bench(std::span<const std::string_view> args);
int bench_scheduler(std::span<const std::string_view> args);
int bench_planner(std::span<const std::string_view> args);
int bench_sim(std::span<const std::string_view> args);
int bench_perception(std::span<const std::string_view> args);
int bench_scenario(std::span<const std::string_view> args);
int bench_language(std::span<const std::string_view> args);
int bench_tokens(std::span<const std::string_view> args);
int bench_placement(std::span<const std::string_view> args);
int token_test(std::span<const std::string_view> args);
int corpus(std::span<const std::string_view> args);
int understand(std::span<const std::string_view> args);
int train(std::span<const std::string_view> args);
int golden(std::span<const std::string_view> args);
int replay(std::span<const std::string_view> args);
int soak(std::span<const std::string_view> args);
int listen(std::span<const std::string_view> args);
int speak(std::span<const std::string_view> args);
int bench_speech(std::span<const std::string_view> args);
int bench_trace(std::span<const std::string_view> args);
int sim_node(std::span<const std::string_view> args);

// A benchmark's arguments: --help (prints `usage`, returns 0) or --json (sets `json`); anything
// else is bad usage (returns 2). Returns -1 when the benchmark should run.
int parse_bench_args(std::span<const std::string_view> args, const char* name, const char* usage,
                     bool& json);

// True when args ask for help (-h or --help anywhere).
bool wants_help(std::span<const std::string_view> args);

}  // namespace osm::cli
