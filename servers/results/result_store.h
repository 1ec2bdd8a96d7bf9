#pragma once
// Where a sweep's runs are kept: the schema in README.md, each run committed
// once in its own transaction (WAL), so whatever was committed survives a
// killed engine and resuming skips exactly those runs.
#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "database.h"
#include "database_check.h"
#include "ves/open/result.h"
#include "ves/open/sweep.h"

namespace ves::results {

struct RunRecord {
  const open::SweepRun* run = nullptr;
  open::Result result;    // when it ran
  std::string failure;    // when it could not be run
  int attempts = 1;
  double wallSeconds = 0;
  std::string unit, host;
};

class ResultStore {
 public:
  // Creates the file and schema if needed; refuses (open::DocumentError) a
  // file that is not an intact VES results database, and (std::runtime_error)
  // one another engine is using.
  explicit ResultStore(const std::string& file);

  // Records the sweep (once) and answers the runs of it already committed.
  std::set<std::size_t> begin(const open::Sweep& sweep, const std::string& sweepId, const std::string& document);
  // false if the run was already committed (it is then left as it was).
  bool commit(const std::string& sweepId, const open::Sweep& sweep, const RunRecord& record);
  // Leaves a database at rest as one file: the WAL is checkpointed into it
  // and the journal mode put back, so readers (ves report) open no -wal/-shm.
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;
  const std::string& file() const { return db_.file(); }

 private:
  std::mutex m_;
  Database db_;
  std::unique_ptr<SweepLock> lock_;  // one sweep's engine at a time
};

}  // namespace ves::results
