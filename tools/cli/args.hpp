// A subcommand's command line through CLI11 (Debian's libcli11-dev): the subcommand declares
// its options and positionals on `app()`, then parse() decides the way every `osm` subcommand
// does — `-h`/`--help` prints the subcommand's usage text (ours, written for people, not
// CLI11's) and exits 0; bad usage says what is wrong as "osm NAME: …", then the usage, on
// stderr, and exits 2.
#pragma once
#include <CLI/CLI.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace osm::cli {

class Args {
 public:
  Args(std::string name, const char* usage);
  CLI::App& app() { return app_; }
  // Nothing: the arguments were read into the app's variables; else the exit status.
  std::optional<int> parse(std::span<const std::string_view> args);
  // Bad usage found after parsing (options that do not go together): says so, exit status 2.
  int refuse(const std::string& why) const;

 private:
  std::string name_;
  const char* usage_;
  CLI::App app_;
};

// Checks for an option's value: a whole number at least `least`; a number above 0; a number
// from `lo` to `hi`. Each says what it takes and what it got.
CLI::Validator at_least(long long least);
CLI::Validator positive();
CLI::Validator within(double lo, double hi);

}  // namespace osm::cli
