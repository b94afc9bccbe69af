// docs/architecture.md "Design rules", determinism: the trace hash is the regression oracle. A
// golden digest keeps, for one scenario, what is needed to say that its trace changed and roughly
// how without keeping the trace (megabytes): the hash, the number of records of each kind, and the
// running hash at the end of every simulated second (so the first second that differs is known).
//
// A digest is text, one fact per line:
//   hash 1b1e45f40c78541a
//   events 13744
//   platform 5d0c47e2a1b39f70
//   kind history.attribute 9321
//   second 0 8a13…            (the running hash after every record of ticks [0, 100))
//
// `platform` is `platform_probe()`: traces hold doubles printed in full, so a machine whose
// maths library rounds a last bit differently gives another trace. A digest made on a machine
// with another probe cannot be compared (golden_differences says so instead of failing).
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/run_observer.hpp"

namespace osm::sim {

struct TraceDigest {
  std::uint64_t hash = 0;
  std::uint64_t events = 0;
  std::uint64_t platform = 0;
  std::map<std::string, std::uint64_t, std::less<>> kinds;
  std::vector<std::uint64_t> seconds;  // running hash at the end of each simulated second
};

// Builds a digest of a run as its observer, from each event's tick, kind and trace record.
class TraceDigester : public RunObserver {
 public:
  explicit TraceDigester(std::int64_t ticks_per_second = 100);
  void record(const Traced& e) override;
  TraceDigest finish();  // the digest of everything added

 private:
  std::int64_t per_second_;
  TraceDigest d_;
  std::uint64_t running_;
};

// A hash of sin, cos, exp, log, pow, atan2 and sqrt over a fixed set of arguments: equal on two
// machines when their floating-point results agree (and so their traces can).
std::uint64_t platform_probe();

std::string to_text(const TraceDigest& d);
// Throws std::runtime_error naming `where` and the line for a malformed digest.
TraceDigest parse_digest(std::string_view text, const std::string& where);

// Where the golden digest of `scenario` lives: its path below `scenarios_dir` under
// `golden_dir`, `.yaml` replaced by `.golden` (a file outside `scenarios_dir`: its name alone).
std::string golden_path(const std::string& golden_dir, const std::string& scenarios_dir,
                        const std::string& scenario);

// What differs between the golden digest and a new one, as lines for a person: the hashes, the
// first simulated second that differs, and the kinds whose counts changed. Empty when equal.
std::vector<std::string> golden_differences(const TraceDigest& golden, const TraceDigest& now);

}  // namespace osm::sim
