// `osm run DIR`: every scenario below a folder, in parallel processes — see batch.cpp.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace osm::cli {

struct BatchOptions {
  int jobs = 1;                        // scenarios run at once, each in its own process
  std::optional<std::uint32_t> seed;   // overrides every scenario's
  std::string junit;                   // a JUnit XML file to write, if named
};

// Runs them, prints the summary table; the exit status: 0 all passed, 1 one failed, 2 one could
// not run (a bad scenario) or a file could not be written.
int run_batch(const std::string& dir, const BatchOptions& options);

}  // namespace osm::cli
