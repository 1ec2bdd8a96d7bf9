#pragma once
// The computational engine's work: sweeps become queued runs, one dispatcher
// thread per registered unit hands them out one at a time, results are
// committed to the sweep's database. A unit that dies or overruns the run
// timeout loses its run to the next free unit and is dropped; a run that
// fails three times is committed as failed, so a sweep always finishes. A unit
// that says it is leaving (a time limit, SIGTERM) hands its run back without
// an attempt counted.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "../unit_options.h"
#include "result_store.h"
#include "ves/corba/notifier.h"
#include "ves/open/document_reader.h"
#include "ves/open/sweep.h"
#include "ves/plugin/registry.h"
#include "ves/plugin/script_policy.h"

namespace ves::servers {

class SweepScheduler {
 public:
  static constexpr int kMaxAttempts = kMaxRunAttempts;

  // scripts: where a submitted sweep's scripts may be (the units run them).
  SweepScheduler(const open::DocumentReader& reader, const plugin::Registry& registry, corba::Notifier& events,
         std::string defaultDatabase, plugin::ScriptPolicy scripts);
  ~SweepScheduler();

  std::uint32_t addUnit(::ves::Unit_ptr unit, const std::string& name, const std::string& host);
  std::string submit(const std::string& sweepXml);  // throws open::DocumentError, std::runtime_error
  std::string status(const std::string& sweepId);   // a <jobs> document
  void cancel(const std::string& sweepId);
  // Stops handing out runs and tells every unit to shut down.
  void stop();

 private:
  struct SweepJob {
    std::string id;
    open::Sweep spec;
    std::vector<open::SweepRun> runs;
    std::shared_ptr<results::ResultStore> store;
    // done, skipped and failed count committed runs only; unwritten ones ended
    // but could not be committed (writeError says why).
    std::size_t done = 0, skipped = 0, failed = 0, running = 0, retried = 0, unwritten = 0;
    std::string writeError;
    bool cancelled = false;
    std::chrono::steady_clock::time_point started;
    bool finished() const { return done + skipped + failed + unwritten == runs.size(); }
  };
  struct Task {
    SweepJob* sweep;
    std::size_t run;
    int attempts = 0;
  };
  struct UnitSlot {
    std::uint32_t id;
    ::ves::Unit_var ref;
    std::string name, host;
    std::thread thread;
    bool alive = true;
  };

  void dispatch(UnitSlot& unit);
  bool next(Task& task);  // blocks; false when stopping
  void finish(Task& task, results::RunRecord record);
  void retryOrFail(Task task, const std::string& failure);
  void failNow(Task task, const std::string& failure);  // recorded as failed, not tried again
  static constexpr double kTimeoutMargin = 30;  // seconds past a run's timeout the engine waits for its unit
  void release(Task task);  // back to the front of the queue, attempts unchanged
  std::shared_ptr<results::ResultStore> storeFor(const std::string& file);

  const open::DocumentReader& reader_;
  const plugin::Registry& registry_;
  const plugin::ScriptPolicy scripts_;
  corba::Notifier& events_;
  std::string defaultDatabase_;

  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Task> queue_;
  std::map<std::string, std::unique_ptr<SweepJob>> sweeps_;
  std::vector<std::unique_ptr<SweepJob>> retired_;  // replaced by a new submission
  std::map<std::string, std::weak_ptr<results::ResultStore>> stores_;
  std::vector<std::unique_ptr<UnitSlot>> units_;
  std::uint32_t nextUnit_ = 1;
  bool stopping_ = false;
};

}  // namespace ves::servers
