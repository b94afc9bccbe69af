// A subcommand's command line through CLI11 — see args.hpp.
#include "tools/cli/args.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "tools/cli/commands.hpp"

namespace osm::cli {

Args::Args(std::string name, const char* usage)
    : name_(std::move(name)), usage_(usage), app_("osm " + name_) {
  app_.set_help_flag();  // our usage text instead (parse())
  app_.allow_extras(false);
}

std::optional<int> Args::parse(std::span<const std::string_view> args) {
  if (wants_help(args)) {
    std::fputs(usage_, stdout);
    return 0;
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 reads from the back
  try {
    app_.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return refuse(e.what());
  }
  return std::nullopt;
}

int Args::refuse(const std::string& why) const {
  std::fprintf(stderr, "osm %s: %s\n\n%s", name_.c_str(), why.c_str(), usage_);
  return 2;
}

CLI::Validator at_least(long long least) {
  return CLI::Validator(
      [least](std::string& v) -> std::string {
        long long n = 0;
        std::size_t used = 0;
        try {
          n = std::stoll(v, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != v.size()) return "takes a whole number, not '" + v + "'";
        if (n < least) return "must be at least " + std::to_string(least) + ", not " + v;
        return {};
      },
      "INT>=" + std::to_string(least));
}

namespace {

// `v` as a number, or nothing (and `why` says so).
std::optional<double> number(const std::string& v, std::string& why) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size() || !std::isfinite(x)) {
    why = "takes a number, not '" + v + "'";
    return std::nullopt;
  }
  return x;
}

std::string shown(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", x);
  return text;
}

}  // namespace

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        std::string why;
        const std::optional<double> x = number(v, why);
        if (!x) return why;
        return *x > 0 ? std::string() : "must be above 0, not " + v;
      },
      "NUMBER>0");
}

CLI::Validator within(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) -> std::string {
        std::string why;
        const std::optional<double> x = number(v, why);
        if (!x) return why;
        if (*x >= lo && *x <= hi) return {};
        return "must be from " + shown(lo) + " to " + shown(hi) + ", not " + v;
      },
      "NUMBER in [" + shown(lo) + ", " + shown(hi) + "]");
}

}  // namespace osm::cli
