// The persistent outcome store (engine/planning/outcome_store.hpp): round trip, crash safety under
// SIGKILL mid-write at 20 points of a long run, and refusal of files that are not outcome stores.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <sqlite3.h>

#include "engine/planning/outcome_store.hpp"

namespace osm {
namespace {

std::string fresh(const std::string& name) {
  const std::string path = ::testing::TempDir() + name;
  for (const char* suffix : {"", "-wal", "-shm"}) std::remove((path + suffix).c_str());
  return path;
}

std::vector<OutcomeKey> tuples(std::string_view color) {
  return {{"Lift", "object", "color", color}, {"Lift", "object", "id", "7"}, {"Lift", {}, {}, {}}};
}

TEST(OutcomeStore, RoundTripAcrossInstances) {
  const std::string path = fresh("roundtrip.osmdb");
  {
    OutcomeStore store(path);
    store.append(tuples("red"), false, 3.0);
    store.append(tuples("red"), true, 2.0);
    store.append(tuples("green"), true, 4.0);
  }
  OutcomeStore again(path);
  EXPECT_EQ(again.outcomes(), 3);
  OutcomeStatistics stats;
  again.load(stats);
  const OutcomeStats* red = stats.find({"Lift", "object", "color", "red"});
  ASSERT_NE(red, nullptr);
  EXPECT_EQ(red->count, 2u);
  EXPECT_EQ(red->successes, 1u);
  EXPECT_DOUBLE_EQ(red->mean_time_s, 2.0);
  EXPECT_EQ(stats.find({"Lift", {}, {}, {}})->count, 3u);
  EXPECT_EQ(stats.find({"Lift", "object", "id", "7"}), nullptr)
      << "schema ids name objects of one run only";
}

// Opens a process that appends outcomes to the store at `path` for ever, reporting each one
// committed on `report` (write(2): unbuffered, so what the parent reads was said before any
// kill), and kills it with SIGKILL once it has reported `after` of them. Returns the count it
// last reported.
long kill_mid_write(const std::string& path, long after) {
  int ready[2];
  if (pipe(ready) != 0) return -1;
  const pid_t child = fork();
  if (child < 0) return -1;
  if (child == 0) {
    close(ready[0]);
    OutcomeStore store(path);
    for (long i = 1;; ++i) {
      store.append(tuples(i % 2 ? "red" : "blue"), i % 3 == 0, 1.0);
      if (write(ready[1], &i, sizeof i) != sizeof i) _exit(3);
    }
  }
  close(ready[1]);
  long committed = 0, n;
  while (committed < after && read(ready[0], &n, sizeof n) == sizeof n) committed = n;
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  while (read(ready[0], &n, sizeof n) == sizeof n) committed = n;  // reported before it died
  close(ready[0]);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL ? committed : -1;
}

std::string integrity(const std::string& path) {
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) return "cannot open";
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &q, nullptr);
  std::string out = sqlite3_step(q) == SQLITE_ROW
                        ? reinterpret_cast<const char*>(sqlite3_column_text(q, 0))
                        : "no answer";
  sqlite3_finalize(q);
  sqlite3_close(db);
  return out;
}

// Crash-safe learning: killed with SIGKILL at 20 random points (seeded) of one long
// run of writes, the store reopens intact every time and holds every outcome the writer had
// been told was committed — and at most the one it was writing besides.
TEST(OutcomeStore, TwentySigkillsMidWriteLoseNoCommittedOutcome) {
  const std::string path = fresh("crash.osmdb");
  { OutcomeStore create(path); }
  std::uint32_t rng = 12345;  // a fixed LCG: the same kill points every run
  std::int64_t held = 0;
  for (int kill_no = 0; kill_no < 20; ++kill_no) {
    rng = rng * 1664525u + 1013904223u;
    const long after = 1 + static_cast<long>(rng >> 24);  // 1 to 256 more outcomes
    const long committed = kill_mid_write(path, after);
    ASSERT_GE(committed, after) << "kill " << kill_no;
    EXPECT_EQ(integrity(path), "ok") << "kill " << kill_no;
    OutcomeStore again(path);
    EXPECT_GE(again.outcomes(), held + committed)
        << "kill " << kill_no << ": a reported outcome lost";
    EXPECT_LE(again.outcomes(), held + committed + 1) << "kill " << kill_no;
    OutcomeStatistics stats;
    again.load(stats);
    EXPECT_EQ(static_cast<std::int64_t>(stats.find({"Lift", {}, {}, {}})->count), again.outcomes());
    held = again.outcomes();
  }
  RecordProperty("outcomes_held_after_20_kills", std::to_string(held));
}

// Why opening the store at `path` was refused ("opened" if it was not).
std::string refusal(const std::string& path) {
  try {
    OutcomeStore store(path);
  } catch (const StoreError& e) {
    return e.what();
  }
  return "opened";
}

TEST(OutcomeStore, GarbageFileIsRefusedNamingIt) {
  const std::string path = fresh("garbage.osmdb");
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>((i * 7919) % 251));
  }
  const std::string what = refusal(path);
  EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
  EXPECT_NE(what.find("not an OSM outcome store"), std::string::npos) << what;
}

// A store whose pages are damaged (here one page overwritten) fails SQLite's integrity check and
// is refused when opened, naming the file — not read from, nor written to.
TEST(OutcomeStore, ADamagedStoreIsRefusedWhenOpened) {
  const std::string path = fresh("damaged.osmdb");
  {
    OutcomeStore store(path);
    for (int i = 0; i < 300; ++i) store.append(tuples(i % 2 ? "red" : "green"), i % 3 == 0, 1.0);
  }
  {
    std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
    file.seekg(0, std::ios::end);
    ASSERT_GT(file.tellg(), std::streamoff{4 * 4096}) << "the store has more than three pages";
    file.seekp(2 * 4096);
    for (int i = 0; i < 4096; ++i) file.put(static_cast<char>((i * 131) % 256));
  }
  const std::string what = refusal(path);
  EXPECT_EQ(what.rfind(path + ": fails SQLite's integrity check (", 0), 0u) << what;
}

TEST(OutcomeStore, ForeignSqliteDatabaseIsRefused) {
  const std::string path = fresh("foreign.osmdb");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE recipes (name TEXT)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_THROW(OutcomeStore store(path), StoreError);
}

}  // namespace
}  // namespace osm
