// `osm run DIR`: every scenario below a folder, in parallel processes — see batch.cpp.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace osm::cli {

struct BatchOptions {
  int jobs = 1;                       // scenarios run at once, each in its own process
  std::optional<std::uint32_t> seed;  // overrides every scenario's
  std::string junit;                  // a JUnit XML file to write, if named
  // --shard K/N: only the K-th (1…N) of N slices of the scenarios (below), for a CI matrix.
  int shard = 1, shards = 1;
};

// The scenarios' files cut into `shards` slices of about equal simulated time — the longest
// first, each to the slice with the least so far (ties: the lower slice; the files in their
// order) — and the `shard`-th of them (1-based), in the files' order. The same files give the
// same slices on every machine; together the slices hold every file once.
std::vector<std::string> shard_of(const std::vector<std::string>& files,
                                  const std::vector<double>& durations_s, int shard, int shards);

// Runs them, prints the summary table; the exit status: 0 all passed, 1 one failed, 2 one could
// not run (a bad scenario) or a file could not be written.
int run_batch(const std::string& dir, const BatchOptions& options);

}  // namespace osm::cli
