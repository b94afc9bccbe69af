// The `osm` command line's subcommands. Each takes its arguments after the subcommand name and
// returns the process exit status: 0 success, 1 a failed check, 2 bad usage or input.
#pragma once
#include <span>
#include <string_view>

namespace osm::cli {

int demo(std::span<const std::string_view> args);
int bench(std::span<const std::string_view> args);

// True when args ask for help (-h or --help anywhere).
bool wants_help(std::span<const std::string_view> args);

}  // namespace osm::cli
