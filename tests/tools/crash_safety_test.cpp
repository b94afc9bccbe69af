// Crash-safe learning: `osm run` of a long scenario that learns (its outcome store a
// `history:` file) is killed with SIGKILL at 20 random points (seeded simulated seconds, read
// from its --progress lines), and after every kill the store opens again — a short run on it
// starts, and its trace says how many outcomes it remembers — never fewer than before. (That no
// committed outcome is lost at all is OutcomeStore.TwentySigkillsMidWriteLoseNoCommittedOutcome.)
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "osm_process.hpp"

namespace {

using osm_tools_test::osm;
using osm_tools_test::slurp;
using osm_tools_test::write_temp;

// Runs `osm run FILE --quiet --progress` and kills it once it reports `second` simulated seconds.
// Returns whether it was killed (rather than ending first).
bool kill_at(const std::string& file, int second) {
  int out[2];
  if (pipe(out) != 0) return false;
  const pid_t child = fork();
  if (child < 0) return false;
  if (child == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    close(out[1]);
    const char* bin = std::getenv("OSM_BIN");
    execl(bin, bin, "run", file.c_str(), "--quiet", "--progress", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  std::FILE* in = fdopen(out[0], "r");
  char line[256];
  bool killed = false;
  while (std::fgets(line, sizeof line, in) != nullptr) {
    double now = 0, of = 0;
    if (std::sscanf(line, "@progress %lf %lf", &now, &of) == 2 && now >= second) {
      kill(child, SIGKILL);
      killed = true;
      break;
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  std::fclose(in);
  return killed && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// How many outcomes a run on the store starts from (its trace's scenario.start record).
long remembered(const std::string& probe) {
  const std::string trace = ::testing::TempDir() + "osm_crash_probe.trace";
  const auto r = osm("run --quiet --trace " + trace + " " + probe);
  if (r.status != 0) {
    ADD_FAILURE() << "the store did not open again: " << r.out;
    return -1;
  }
  const std::string text = slurp(trace);
  const std::size_t at = text.find("\"outcomes\":");
  return at == std::string::npos ? -1 : std::stol(text.substr(at + 11));
}

TEST(CrashSafety, TwentyKillsOfALearningRunLoseNothingItHadLearned) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "20 runs of up to 40 simulated seconds: the debug build only (the sanitizer "
                  "build runs OutcomeStore.TwentySigkillsMidWriteLoseNoCommittedOutcome)";
#endif
  const std::string dir = ::testing::TempDir();
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(dir + "osm_crash.osmdb" + suffix);
  }
  std::string scenario = slurp(std::string(OSM_SOURCE_DIR) + "/scenarios/thesis/interaction1_explore.yaml");
  scenario.insert(scenario.find("duration:"), "history: osm_crash.osmdb\n");
  const std::string run = write_temp("osm_crash_run.yaml", scenario);
  const std::string probe =
      write_temp("osm_crash_probe.yaml", "duration: 0.1\nhistory: osm_crash.osmdb\n");
  std::uint32_t rng = 2026;  // the kill points: simulated seconds 2 to 39, the same every run
  long before = 0;
  int killed = 0;
  for (int i = 0; i < 20; ++i) {
    rng = rng * 1664525u + 1013904223u;
    const int second = 2 + static_cast<int>((rng >> 16) % 38);
    killed += kill_at(run, second);
    const long now = remembered(probe);
    EXPECT_GE(now, before) << "kill " << i << " at " << second << " s";
    before = now;
  }
  EXPECT_EQ(killed, 20);
  EXPECT_GT(before, 0) << "the runs learned something before they were killed";
  RecordProperty("outcomes_remembered_after_20_kills", std::to_string(before));
}

}  // namespace
