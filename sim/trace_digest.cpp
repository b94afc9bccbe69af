// The golden digest of a trace; see trace_digest.hpp.
#include "sim/trace_digest.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "engine/base/errors.hpp"
#include "engine/trace/trace.hpp"

namespace osm::sim {
TraceDigester::TraceDigester(std::int64_t ticks_per_second)
    : per_second_(ticks_per_second), running_(fnv1a64({})) {}

void TraceDigester::record(const Traced& e) {
  if (e.tick >= 0) {
    const auto second = static_cast<std::size_t>(e.tick / per_second_);
    while (d_.seconds.size() < second) d_.seconds.push_back(running_);
    const std::string_view kind = name(kind_of(e.event));
    auto it = d_.kinds.find(kind);
    if (it == d_.kinds.end()) it = d_.kinds.emplace(std::string(kind), 0).first;
    ++it->second;
  }
  running_ = fnv1a64(e.record, running_);
  ++d_.events;
}

TraceDigest TraceDigester::finish() {
  TraceDigest out = d_;
  out.seconds.push_back(running_);
  out.hash = running_;
  out.platform = platform_probe();
  return out;
}

std::uint64_t platform_probe() {
  std::uint64_t h = fnv1a64({});
  auto mix = [&h](double v) {
    char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    h = fnv1a64(std::string_view(bytes, sizeof bytes), h);
  };
  // A fixed walk over arguments of every size the simulation meets (volatile: computed here, at
  // run time, by the library the program runs with).
  volatile double x = 0.1234567;
  for (int i = 0; i < 4000; ++i) {
    const double a = x * (1 + i % 97) - 3.0 * (i % 7), b = 0.37 + 1e-3 * i;
    mix(std::sin(a));
    mix(std::cos(a));
    mix(std::exp(a / 8));
    mix(std::log(b));
    mix(std::pow(b, a / 10));
    mix(std::atan2(a, b));
    mix(std::sqrt(b));
    x = x + 0.7071067811865476;
  }
  return h;
}

std::string to_text(const TraceDigest& d) {
  std::string out = "hash " + hex64(d.hash) + "\nevents " + std::to_string(d.events) +
                    "\nplatform " + hex64(d.platform) + "\n";
  for (const auto& [kind, n] : d.kinds) out += "kind " + kind + " " + std::to_string(n) + "\n";
  for (std::size_t i = 0; i < d.seconds.size(); ++i) {
    out += "second " + std::to_string(i) + " " + hex64(d.seconds[i]) + "\n";
  }
  return out;
}

TraceDigest parse_digest(std::string_view text, const std::string& where) {
  TraceDigest d;
  int line = 0;
  bool has_hash = false;
  while (!text.empty()) {
    ++line;
    const std::size_t nl = text.find('\n');
    std::string_view l = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    if (l.empty() || l.front() == '#') continue;
    const auto fail = [&](const char* what) {
      throw RuntimeError(where + ":" + std::to_string(line) + ": " + what);
    };
    const std::size_t sp = l.find(' ');
    if (sp == std::string_view::npos) fail("expected 'FIELD VALUE'");
    const std::string_view field = l.substr(0, sp), rest = l.substr(sp + 1);
    const auto number = [&](std::string_view v, int base) {
      std::uint64_t n = 0;
      const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), n, base);
      if (ec != std::errc() || p != v.data() + v.size()) fail("expected a number");
      return n;
    };
    const auto split = [&] {
      const std::size_t s2 = rest.rfind(' ');
      if (s2 == std::string_view::npos) fail("expected two values");
      return std::pair{rest.substr(0, s2), rest.substr(s2 + 1)};
    };
    if (field == "hash") {
      d.hash = number(rest, 16);
      has_hash = true;
    } else if (field == "events") {
      d.events = number(rest, 10);
    } else if (field == "platform") {
      d.platform = number(rest, 16);
    } else if (field == "kind") {
      const auto [kind, n] = split();
      d.kinds[std::string(kind)] = number(n, 10);
    } else if (field == "second") {
      const auto [i, h] = split();
      if (number(i, 10) != d.seconds.size()) fail("seconds out of order");
      d.seconds.push_back(number(h, 16));
    } else {
      fail("unknown field");
    }
  }
  if (!has_hash) throw RuntimeError(where + ": no 'hash' line");
  return d;
}

std::string golden_path(const std::string& golden_dir, const std::string& scenarios_dir,
                        const std::string& scenario) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(scenario, ec);
  const fs::path base = fs::weakly_canonical(scenarios_dir, ec);
  fs::path rel = file.lexically_relative(base);
  if (rel.empty() || *rel.begin() == "..") rel = file.filename();
  return (fs::path(golden_dir) / rel.replace_extension(".golden")).string();
}

std::vector<std::string> golden_differences(const TraceDigest& golden, const TraceDigest& now) {
  std::vector<std::string> out;
  if (golden.hash == now.hash) return out;
  out.push_back("trace hash " + hex64(golden.hash) + " -> " + hex64(now.hash) + ", " +
                std::to_string(golden.events) + " -> " + std::to_string(now.events) + " records");
  std::size_t s = 0;
  while (s < golden.seconds.size() && s < now.seconds.size() &&
         golden.seconds[s] == now.seconds[s]) {
    ++s;
  }
  out.push_back("first differs between " + std::to_string(s) + " s and " + std::to_string(s + 1) +
                " s of simulated time");
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>, std::less<>> counts;
  for (const auto& [k, n] : golden.kinds) counts[k].first = n;
  for (const auto& [k, n] : now.kinds) counts[k].second = n;
  for (const auto& [k, n] : counts) {
    if (n.first == n.second) continue;
    const auto delta = static_cast<long long>(n.second) - static_cast<long long>(n.first);
    out.push_back("  " + k + ": " + std::to_string(n.first) + " -> " + std::to_string(n.second) +
                  " (" + (delta > 0 ? "+" : "") + std::to_string(delta) + ")");
  }
  return out;
}

}  // namespace osm::sim
