// The persistent outcome store (engine/outcome_store.hpp): round trip, crash safety under
// SIGKILL mid-write, and refusal of files that are not outcome stores.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <sqlite3.h>

#include "engine/outcome_store.hpp"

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

TEST(OutcomeStore, SigkillMidWriteLosesNoCommittedOutcome) {
  const std::string path = fresh("crash.osmdb");
  { OutcomeStore create(path); }
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(ready[0]);
    OutcomeStore store(path);
    for (long i = 0;; ++i) {
      store.append(tuples(i % 2 ? "red" : "blue"), i % 3 == 0, 1.0);
      // Report each committed outcome; the parent kills us at some point after 200.
      if (write(ready[1], &i, sizeof i) != sizeof i) _exit(3);
    }
  }
  close(ready[1]);
  long committed = -1, n;
  while (read(ready[0], &n, sizeof n) == sizeof n) {
    committed = n;
    if (committed >= 200) break;
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  while (read(ready[0], &n, sizeof n) == sizeof n) committed = n;  // reported before it died
  close(ready[0]);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_GE(committed, 200);

  OutcomeStore again(path);
  EXPECT_GE(again.outcomes(), committed + 1) << "every reported outcome was committed";
  EXPECT_LE(again.outcomes(), committed + 2) << "at most the one being written besides";
  OutcomeStatistics stats;
  again.load(stats);
  EXPECT_EQ(static_cast<std::int64_t>(stats.find({"Lift", {}, {}, {}})->count), again.outcomes());
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &q, nullptr);
  ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(q, 0)), "ok");
  sqlite3_finalize(q);
  sqlite3_close(db);
}

TEST(OutcomeStore, GarbageFileIsRefusedNamingIt) {
  const std::string path = fresh("garbage.osmdb");
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>((i * 7919) % 251));
  }
  try {
    OutcomeStore store(path);
    FAIL() << "expected a StoreError";
  } catch (const StoreError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_NE(what.find("not an OSM outcome store"), std::string::npos) << what;
  }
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
