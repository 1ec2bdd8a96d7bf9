#pragma once
// The unit's servant: runs the jobs the engine hands it, one at a time, and
// knows how to leave without losing or half-committing a run. Leaving comes
// from a time limit nearing (a batch job's) or from SIGTERM (a scheduler's
// cancel or preemption): a run in progress is finished when the limit allows,
// abandoned at its next frame on SIGTERM; the run then in hand and any later
// one are answered ErrorCode::leaving, which the engine gives to another unit
// without counting an attempt. The engine commits only whole results.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "ves/plugin/script_policy.h"
#include "ves/corba/orb.h"
#include "ves/corba/ves.hh"
#include "ves/open/document_reader.h"
#include "ves/plugin/registry.h"

namespace ves::servers {

class UnitServant final : public POA_ves::Unit {
 public:
  using Clock = std::chrono::steady_clock;
  // timeLimit: when this unit must be gone (none: no limit).
  // scripts: where a job's scripts may be (a job naming another is refused unread).
  UnitServant(const open::DocumentReader& reader, const plugin::Registry& registry, corba::Orb& orb,
              std::optional<Clock::time_point> timeLimit, plugin::ScriptPolicy scripts);
  ~UnitServant() override;

  char* run(const char* jobXml) override;
  void ping() override {}
  void shutdown() override { orb_.shutdown(); }

  // SIGTERM: abandon the run in progress at its next frame, then go.
  void terminate();

 private:
  void leaveWhenIdle();  // the ORB stops now if no run is in progress, else when it ends
  void watchTimeLimit();

  const open::DocumentReader& reader_;
  const plugin::Registry& registry_;
  const plugin::ScriptPolicy scripts_;
  corba::Orb& orb_;
  std::optional<Clock::time_point> timeLimit_;

  std::mutex m_;
  std::condition_variable cv_;
  bool busy_ = false, leaving_ = false, closing_ = false, refused_ = false;
  std::atomic<bool> abandon_{false};
  Clock::duration longestRun_{};
  std::thread limitWatch_, signalLeave_;
};

}  // namespace ves::servers
