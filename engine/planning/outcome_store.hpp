// thesis §3.4.4, Interactions 2 and 3: what the robot learned survives a restart. The outcome
// tuples of every plan-fragment success and failure are kept in an embedded SQLite database
// (WAL journal, one transaction per outcome, synchronous commits), and loaded into the outcome
// statistics when a Planning attaches the store. Per-schema `id` tuples are not stored: schema
// ids name objects of one run only.
//
// A file that is not an SQLite database, or an SQLite database that is not an OSM outcome store,
// is refused with a StoreError naming the file.
#pragma once
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "engine/base/errors.hpp"
#include "engine/planning/prediction.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace osm {

class StoreError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

class OutcomeStore {
 public:
  // Opens the store at `path`, creating it if absent.
  explicit OutcomeStore(std::string path);
  ~OutcomeStore();
  OutcomeStore(const OutcomeStore&) = delete;
  OutcomeStore& operator=(const OutcomeStore&) = delete;

  // One outcome: its lookup tuples (all of one class; the baseline has an empty slot).
  void append(std::span<const OutcomeKey> tuples, bool success, double elapsed_s);
  // Replays every stored tuple into `into`, in the order they were written.
  void load(OutcomeStatistics& into) const;
  std::int64_t outcomes() const;
  const std::string& path() const { return path_; }

 private:
  void exec(const char* sql) const;
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_outcome_ = nullptr;
  sqlite3_stmt* insert_tuple_ = nullptr;
};

}  // namespace osm
