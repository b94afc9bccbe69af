// The persistent outcome store — see outcome_store.hpp.
#include "engine/planning/outcome_store.hpp"

#include <sqlite3.h>

namespace osm {
namespace {

constexpr std::int64_t kApplicationId = 0x4F534D31;  // "OSM1"

struct Statement {
  sqlite3_stmt* s = nullptr;
  ~Statement() { sqlite3_finalize(s); }
};

}  // namespace

void OutcomeStore::fail(const std::string& what) const {
  throw StoreError(path_ + ": " + what + (db_ ? std::string(": ") + sqlite3_errmsg(db_) : ""));
}

void OutcomeStore::exec(const char* sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw StoreError(path_ + ": " + message);
  }
}

OutcomeStore::OutcomeStore(std::string path) : path_(std::move(path)) {
  try {
    if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
        SQLITE_OK) {
      fail("cannot open the outcome store");
    }
    sqlite3_busy_timeout(db_, 2000);
    // The first read tells a garbage file ("file is not a database") from a database.
    std::int64_t app = 0, table_count = 0;
    {
      Statement probe, tables;
      if (sqlite3_prepare_v2(db_, "PRAGMA application_id", -1, &probe.s, nullptr) != SQLITE_OK ||
          sqlite3_step(probe.s) != SQLITE_ROW) {
        fail("not an OSM outcome store");
      }
      app = sqlite3_column_int64(probe.s, 0);
      if (sqlite3_prepare_v2(db_, "SELECT count(*) FROM sqlite_master", -1, &tables.s, nullptr) !=
              SQLITE_OK ||
          sqlite3_step(tables.s) != SQLITE_ROW) {
        fail("cannot read the schema");
      }
      table_count = sqlite3_column_int64(tables.s, 0);
    }
    if (app != kApplicationId && (app != 0 || table_count != 0)) {
      throw StoreError(path_ + ": an SQLite database, but not an OSM outcome store");
    }
    // A damaged store is refused before anything is learnt from it or written to it, and one
    // that cannot be written (SQLite opens a write-protected file read-only) now, not at the
    // first outcome seconds into a run.
    {
      Statement check;
      if (sqlite3_prepare_v2(db_, "PRAGMA quick_check", -1, &check.s, nullptr) != SQLITE_OK) {
        fail("cannot check the store");
      }
      const bool row = sqlite3_step(check.s) == SQLITE_ROW;
      const auto* text = row ? sqlite3_column_text(check.s, 0) : nullptr;
      const std::string verdict = text ? reinterpret_cast<const char*>(text) : sqlite3_errmsg(db_);
      if (verdict != "ok") {
        throw StoreError(path_ + ": fails SQLite's integrity check (" + verdict + ")");
      }
    }
    if (sqlite3_db_readonly(db_, "main") == 1) {
      throw StoreError(path_ + ": cannot be written (the file is read-only)");
    }
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=FULL");
    if (app == 0) {
      exec(
          "BEGIN IMMEDIATE;"
          "CREATE TABLE outcome (id INTEGER PRIMARY KEY, class TEXT NOT NULL,"
          "  success INTEGER NOT NULL, elapsed_s REAL NOT NULL);"
          "CREATE TABLE outcome_tuple (outcome INTEGER NOT NULL REFERENCES outcome(id),"
          "  slot TEXT NOT NULL, field TEXT NOT NULL, value TEXT NOT NULL);"
          "PRAGMA application_id=1330859313;"
          "PRAGMA user_version=1;"
          "COMMIT;");
    }
    if (sqlite3_prepare_v2(db_, "INSERT INTO outcome (class, success, elapsed_s) VALUES (?,?,?)",
                           -1, &insert_outcome_, nullptr) != SQLITE_OK ||
        sqlite3_prepare_v2(db_,
                           "INSERT INTO outcome_tuple (outcome, slot, field, value) "
                           "VALUES (?,?,?,?)",
                           -1, &insert_tuple_, nullptr) != SQLITE_OK) {
      fail("unexpected tables");
    }
  } catch (...) {
    sqlite3_finalize(insert_outcome_);
    sqlite3_finalize(insert_tuple_);
    sqlite3_close(db_);
    throw;
  }
}

OutcomeStore::~OutcomeStore() {
  sqlite3_finalize(insert_outcome_);
  sqlite3_finalize(insert_tuple_);
  sqlite3_close(db_);
}

void OutcomeStore::append(std::span<const OutcomeKey> tuples, bool success, double elapsed_s) {
  if (tuples.empty()) return;
  auto text = [](sqlite3_stmt* s, int i, std::string_view v) {
    // An empty view may have no data pointer, which SQLite would take for NULL.
    sqlite3_bind_text(s, i, v.empty() ? "" : v.data(), static_cast<int>(v.size()),
                      SQLITE_TRANSIENT);
  };
  exec("BEGIN IMMEDIATE");
  try {
    sqlite3_reset(insert_outcome_);
    text(insert_outcome_, 1, tuples.front().cls);
    sqlite3_bind_int(insert_outcome_, 2, success ? 1 : 0);
    sqlite3_bind_double(insert_outcome_, 3, elapsed_s);
    if (sqlite3_step(insert_outcome_) != SQLITE_DONE) fail("cannot write an outcome");
    const sqlite3_int64 id = sqlite3_last_insert_rowid(db_);
    for (const OutcomeKey& k : tuples) {
      if (k.field == "id") continue;
      sqlite3_reset(insert_tuple_);
      sqlite3_bind_int64(insert_tuple_, 1, id);
      text(insert_tuple_, 2, k.slot);
      text(insert_tuple_, 3, k.field);
      text(insert_tuple_, 4, k.value);
      if (sqlite3_step(insert_tuple_) != SQLITE_DONE) fail("cannot write an outcome tuple");
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void OutcomeStore::load(OutcomeStatistics& into) const {
  Statement q;
  if (sqlite3_prepare_v2(db_,
                         "SELECT o.class, t.slot, t.field, t.value, o.success, o.elapsed_s "
                         "FROM outcome_tuple t JOIN outcome o ON o.id = t.outcome "
                         "ORDER BY t.rowid",
                         -1, &q.s, nullptr) != SQLITE_OK) {
    fail("cannot read outcomes");
  }
  auto column = [&](int i) {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(q.s, i));
    return std::string_view(p ? p : "", static_cast<std::size_t>(sqlite3_column_bytes(q.s, i)));
  };
  int rc;
  while ((rc = sqlite3_step(q.s)) == SQLITE_ROW) {
    into.add({column(0), column(1), column(2), column(3)}, sqlite3_column_int(q.s, 4) != 0,
             sqlite3_column_double(q.s, 5));
  }
  if (rc != SQLITE_DONE) fail("cannot read outcomes");
}

std::int64_t OutcomeStore::outcomes() const {
  Statement q;
  sqlite3_prepare_v2(db_, "SELECT count(*) FROM outcome", -1, &q.s, nullptr);
  if (sqlite3_step(q.s) != SQLITE_ROW) fail("cannot count outcomes");
  return sqlite3_column_int64(q.s, 0);
}

}  // namespace osm
