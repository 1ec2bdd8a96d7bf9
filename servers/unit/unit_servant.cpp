#include "unit_servant.h"

#include <atomic>
#include <cstdlib>
#include <iostream>

#include "ves/corba/servant_support.h"
#include "ves/open/scenario.h"
#include "ves/open/value_text.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/run.h"
#include "ves/plugin/simulation.h"

namespace ves::servers {
namespace {
struct Abandoned {};
struct TimedOut {};
// After a run's timeout, the time a controller's call has to end once
// interrupted; past it the unit ends itself (the engine's call fails, the
// local sweep or session starts another unit).
constexpr std::chrono::seconds kInterruptGrace{10};
// Time kept in hand before a limit: a scheduler kills soon after it.
constexpr std::chrono::seconds kMargin{20};
}  // namespace

// Watches one run's deadline from its own thread: at it, the run's group
// controllers are interrupted; kInterruptGrace later the unit ends itself.
class RunWatch {
 public:
  RunWatch(plugin::Simulation& sim, std::optional<UnitServant::Clock::time_point> deadline) : sim_(sim), deadline_(deadline) {
    if (deadline_) thread_ = std::thread([this] { watch(); });
  }
  ~RunWatch() {
    {
      std::lock_guard<std::mutex> l(m_);
      done_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  bool passed() const { return passed_; }

 private:
  void watch() {
    std::unique_lock<std::mutex> l(m_);
    if (cv_.wait_until(l, *deadline_, [&] { return done_; })) return;
    passed_ = true;
    sim_.interrupt("the run passed its run-timeout");
    if (cv_.wait_until(l, *deadline_ + kInterruptGrace, [&] { return done_; })) return;
    std::cerr << "ves-unit: a run passed its run-timeout and could not be interrupted; this unit ends\n";
    std::_Exit(3);
  }
  plugin::Simulation& sim_;
  std::optional<UnitServant::Clock::time_point> deadline_;
  std::mutex m_;
  std::condition_variable cv_;
  bool done_ = false;
  std::atomic<bool> passed_{false};
  std::thread thread_;
};

UnitServant::UnitServant(const open::DocumentReader& reader, const plugin::Registry& registry, corba::Orb& orb,
                         std::optional<Clock::time_point> timeLimit, plugin::ScriptPolicy scripts)
    : reader_(reader), registry_(registry), scripts_(std::move(scripts)), orb_(orb), timeLimit_(timeLimit) {
  if (timeLimit_) limitWatch_ = std::thread([this] { watchTimeLimit(); });
}

UnitServant::~UnitServant() {
  {
    std::lock_guard<std::mutex> l(m_);
    closing_ = true;
  }
  cv_.notify_all();
  if (limitWatch_.joinable()) limitWatch_.join();
  if (signalLeave_.joinable()) signalLeave_.join();
}

char* UnitServant::run(const char* jobXml) {
  {
    std::lock_guard<std::mutex> l(m_);
    if (leaving_) {
      refused_ = true;
      cv_.notify_all();
      orb_.shutdown();  // the reply still goes out
      corba::raise(corba::ErrorCode::leaving, "this unit is leaving; give the run to another");
    }
    busy_ = true;
  }
  const auto t0 = Clock::now();
  std::string answer;
  bool abandoned = false;
  try {
    answer = corba::guarded([&] {
      open::Element job = reader_.readString(jobXml, "job", "job");
      open::Scenario scenario = open::Scenario::fromElement(*job.child("scenario"));
      scenario.directory = job.attributeOr("scenario-directory", "");
      // A sweep's parallelism is its units, one a core: a run takes one
      // thread unless its scenario asks for more.
      if (scenario.run.threads == 0) scenario.run.threads = 1;
      plugin::Simulation sim(scenario, registry_, scripts_);
      plugin::RunOptions options;
      options.framesMax = sim.scenario().run.framesMax;
      // The sweep's run-timeout, kept here: a frame that runs on past it (a
      // script's endless loop) is interrupted, and a unit that cannot end it
      // ends itself, so no run holds a unit for ever.
      const double limit = open::toDouble(job.attributeOr("run-timeout", "0")).value_or(0);
      const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
      RunWatch watch(sim, limit > 0 ? std::optional<Clock::time_point>(deadline) : std::nullopt);
      options.afterFrame = [this, &watch](const plugin::Simulation&) {
        if (abandon_) throw Abandoned{};
        if (watch.passed()) throw TimedOut{};
      };
      try {
        return open::toXml(plugin::runToEnd(sim, options).toElement());
      } catch (const TimedOut&) {
        corba::raise(corba::ErrorCode::timedOut, "the run passed its run-timeout of " + open::formatDouble(limit) + " s (frame " +
                                                     std::to_string(sim.frame()) + ")");
      } catch (const std::exception& e) {
        if (!watch.passed()) throw;
        corba::raise(corba::ErrorCode::timedOut, "the run passed its run-timeout of " + open::formatDouble(limit) + " s: " + e.what());
      }
    });
  } catch (const Abandoned&) {
    abandoned = true;
  } catch (...) {
    std::lock_guard<std::mutex> l(m_);
    busy_ = false;
    if (leaving_) orb_.shutdown();
    throw;
  }
  std::lock_guard<std::mutex> l(m_);
  busy_ = false;
  longestRun_ = std::max(longestRun_, Clock::now() - t0);
  // Another run like the longest so far would not end before the limit: this is the last.
  if (timeLimit_ && Clock::now() + longestRun_ * 3 / 2 + kMargin > *timeLimit_ && !leaving_) {
    leaving_ = true;
    std::cerr << "ves-unit: the time limit is near; leaving after this run\n";
  }
  if (abandoned) {
    orb_.shutdown();
    corba::raise(corba::ErrorCode::leaving, "this unit was stopped (SIGTERM) during the run; give it to another");
  }
  cv_.notify_all();
  return CORBA::string_dup(answer.c_str());
}

void UnitServant::terminate() {
  std::lock_guard<std::mutex> l(m_);
  std::cerr << "ves-unit: stopped by a signal; leaving\n";
  leaving_ = true;
  abandon_ = true;
  if (busy_ || signalLeave_.joinable()) return;  // the run ends at its next frame and says so
  // Between runs, the engine has most likely sent the next one already: wait a
  // moment for it, so it is answered "leaving" rather than lost with the connection.
  signalLeave_ = std::thread([this] {
    std::unique_lock<std::mutex> l(m_);
    cv_.wait_for(l, std::chrono::seconds(2), [&] { return refused_ || closing_; });
    orb_.shutdown();
  });
}

void UnitServant::leaveWhenIdle() {
  std::unique_lock<std::mutex> l(m_);
  leaving_ = true;
  cv_.wait(l, [&] { return !busy_ || closing_; });
  orb_.shutdown();
}

// At the limit (less the margin) a unit that is not running anything goes; one
// that is finishes its run first (run() then refuses the next).
void UnitServant::watchTimeLimit() {
  {
    std::unique_lock<std::mutex> l(m_);
    if (cv_.wait_until(l, *timeLimit_ - kMargin, [&] { return closing_; })) return;
    std::cerr << "ves-unit: the time limit is near; leaving\n";
  }
  leaveWhenIdle();
}

}  // namespace ves::servers
