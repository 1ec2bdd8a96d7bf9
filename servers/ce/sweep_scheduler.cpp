#include "sweep_scheduler.h"

#include <omniORB4/omniORB.h>

#include <malloc.h>

#include <filesystem>
#include <iostream>

#include "ves/corba/servant_support.h"
#include "ves/open/document_error.h"
#include "ves/open/event.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/sweep_check.h"

namespace ves::servers {
SweepScheduler::SweepScheduler(const open::DocumentReader& reader, const plugin::Registry& registry, corba::Notifier& events,
               std::string defaultDatabase, plugin::ScriptPolicy scripts)
    : reader_(reader), registry_(registry), scripts_(std::move(scripts)), events_(events), defaultDatabase_(std::move(defaultDatabase)) {}

SweepScheduler::~SweepScheduler() {
  stop();
  for (auto& u : units_)
    if (u->thread.joinable()) u->thread.join();
}

std::uint32_t SweepScheduler::addUnit(::ves::Unit_ptr unit, const std::string& name, const std::string& host) {
  std::lock_guard<std::mutex> l(m_);
  if (stopping_) throw std::runtime_error("the engine is shutting down");
  auto slot = std::make_unique<UnitSlot>();
  slot->id = nextUnit_++;
  slot->ref = ::ves::Unit::_duplicate(unit);
  slot->name = name.empty() ? "unit-" + std::to_string(slot->id) : name;
  slot->host = host;
  UnitSlot& s = *slot;
  units_.push_back(std::move(slot));
  s.thread = std::thread([this, &s] { dispatch(s); });
  std::cerr << "ves-ce: unit " << s.name << " on " << s.host << " joined\n";
  return s.id;
}

std::shared_ptr<results::ResultStore> SweepScheduler::storeFor(const std::string& file) {
  const std::string key = std::filesystem::absolute(file).lexically_normal().string();
  if (auto s = stores_[key].lock()) return s;
  auto s = std::make_shared<results::ResultStore>(key);
  stores_[key] = s;
  return s;
}

std::string SweepScheduler::submit(const std::string& xml) {
  open::Element root = reader_.readString(xml, "submitted sweep", "sweep");
  if (root.attribute("scenario"))
    throw open::DocumentError(root.where(), "the engine takes sweeps with the scenario inline (ves sweep does that)");
  auto job = std::make_unique<SweepJob>();
  job->spec = open::Sweep::fromElement(root);
  plugin::checkSweep(job->spec, reader_, registry_, scripts_);
  // Checking built a world per axis value on this request's thread; glibc keeps
  // what they freed in that thread's arena, and each ORB thread has its own, so
  // a server submitted to from many connections would hold every arena's peak.
  malloc_trim(0);
  job->id = job->spec.id();
  if (job->spec.database.empty()) job->spec.database = defaultDatabase_;
  std::lock_guard<std::mutex> l(m_);
  if (stopping_) throw std::runtime_error("the engine is shutting down");
  if (auto it = sweeps_.find(job->id); it != sweeps_.end()) {
    if (!it->second->finished() && !it->second->cancelled) return job->id;  // running here: nothing changes
    // A cancelled sweep's last runs may still be on units: kept until they are
    // back. Otherwise the old job is freed when the new one takes its place.
    if (it->second->running > 0) retired_.push_back(std::move(it->second));
  }
  // Retired jobs with nothing left on units are referred to by no task.
  std::erase_if(retired_, [](const std::unique_ptr<SweepJob>& j) { return j->running == 0; });
  job->store = storeFor(job->spec.database);
  const std::set<std::size_t> done = job->store->begin(job->spec, job->id, xml);
  job->runs = job->spec.expand();
  job->skipped = done.size();
  job->started = std::chrono::steady_clock::now();
  SweepJob* j = job.get();
  sweeps_[job->id] = std::move(job);
  for (const open::SweepRun& r : j->runs)
    if (!done.count(r.index)) queue_.push_back(Task{j, r.index, 0});
  cv_.notify_all();
  std::cerr << "ves-ce: sweep " << j->spec.name << " (" << j->id << "): " << j->runs.size() << " runs, "
            << j->skipped << " already in " << j->store->file() << "\n";
  if (j->finished()) events_.publish(open::eventXml("sweep-completed", 0, {{"sweep", j->id}}));
  return j->id;
}

std::string SweepScheduler::status(const std::string& sweepId) {
  std::lock_guard<std::mutex> l(m_);
  if (!sweepId.empty() && !sweeps_.count(sweepId)) throw std::invalid_argument("no sweep " + sweepId + " on this engine");
  open::Element root;
  root.name = "jobs";
  std::size_t alive = 0;
  for (const auto& u : units_) alive += u->alive ? 1 : 0;
  root.setAttribute("units", std::to_string(alive));
  const auto now = std::chrono::steady_clock::now();
  for (const auto& [id, j] : sweeps_) {
    if (!sweepId.empty() && id != sweepId) continue;
    open::Element s;
    s.name = "sweep";
    s.setAttribute("id", id);
    s.setAttribute("name", j->spec.name);
    s.setAttribute("state", j->cancelled ? "cancelled" : j->finished() ? "done" : "running");
    s.setAttribute("total", std::to_string(j->runs.size()));
    s.setAttribute("done", std::to_string(j->done));
    s.setAttribute("skipped", std::to_string(j->skipped));
    s.setAttribute("failed", std::to_string(j->failed));
    s.setAttribute("running", std::to_string(j->running));
    s.setAttribute("retried", std::to_string(j->retried));
    s.setAttribute("unwritten", std::to_string(j->unwritten));
    if (!j->writeError.empty()) s.setAttribute("write-error", j->writeError);
    s.setAttribute("elapsed", open::formatDouble(std::chrono::duration<double>(now - j->started).count()));
    s.setAttribute("database", j->store->file());
    root.children.push_back(std::move(s));
  }
  return open::toXml(root);
}

void SweepScheduler::cancel(const std::string& sweepId) {
  std::lock_guard<std::mutex> l(m_);
  auto it = sweeps_.find(sweepId);
  if (it == sweeps_.end()) throw std::invalid_argument("no sweep " + sweepId + " on this engine");
  it->second->cancelled = true;
  std::erase_if(queue_, [&](const Task& t) { return t.sweep == it->second.get(); });
}

void SweepScheduler::stop() {
  std::vector<::ves::Unit_var> units;
  {
    std::lock_guard<std::mutex> l(m_);
    if (stopping_) return;
    stopping_ = true;
    for (auto& u : units_)
      if (u->alive) units.push_back(u->ref);
    cv_.notify_all();
  }
  for (auto& u : units) {
    try {
      u->shutdown();
    } catch (const CORBA::Exception&) {
    }
  }
}

bool SweepScheduler::next(Task& task) {
  std::unique_lock<std::mutex> l(m_);
  cv_.wait(l, [&] { return stopping_ || !queue_.empty(); });
  if (stopping_) return false;
  task = queue_.front();
  queue_.pop_front();
  ++task.sweep->running;
  return true;
}

void SweepScheduler::dispatch(UnitSlot& unit) {
  Task task{};
  while (next(task)) {
    SweepJob& j = *task.sweep;
    const open::SweepRun& run = j.runs[task.run];
    open::Element job;
    job.name = "job";
    job.setAttribute("sweep", j.id);
    job.setAttribute("run", std::to_string(run.index));
    if (!j.spec.scenarioDirectory.empty()) job.setAttribute("scenario-directory", j.spec.scenarioDirectory);
    job.setAttribute("run-timeout", open::formatDouble(j.spec.runTimeoutSeconds));
    job.children.push_back(j.spec.runScenario(run));
    const std::string jobXml = open::toXml(job);
    // The unit ends a run at its timeout itself (and itself, if it cannot):
    // the call waits that long and a margin for the answer.
    omniORB::setClientCallTimeout(unit.ref.in(), static_cast<CORBA::ULong>((j.spec.runTimeoutSeconds + kTimeoutMargin) * 1000));
    const auto t0 = std::chrono::steady_clock::now();
    try {
      CORBA::String_var answer = unit.ref->run(jobXml.c_str());
      results::RunRecord rec;
      rec.run = &run;
      rec.result = open::Result::fromElement(reader_.readString(answer.in(), "result from " + unit.name, "result"));
      rec.attempts = task.attempts + 1;
      rec.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rec.unit = unit.name;
      rec.host = unit.host;
      finish(task, std::move(rec));
    } catch (const ::ves::Error& e) {
      if (static_cast<corba::ErrorCode>(e.code) == corba::ErrorCode::timedOut) {
        // The same run would pass it again: failed now, with the reason.
        failNow(task, unit.name + ": " + e.message.in());
        continue;
      }
      if (static_cast<corba::ErrorCode>(e.code) == corba::ErrorCode::leaving) {
        // Not the run's fault: it goes to another unit as it was, and this unit gets no more.
        release(task);
        std::lock_guard<std::mutex> l(m_);
        unit.alive = false;
        std::cerr << "ves-ce: unit " << unit.name << " left: " << e.message.in() << "\n";
        return;
      }
      retryOrFail(task, unit.name + ": " + corba::describe(e));
    } catch (const open::DocumentError& e) {
      retryOrFail(task, unit.name + " answered a bad result: " + e.what());
    } catch (const CORBA::SystemException& e) {
      // Dead or hung: its run goes to another unit, and it gets no more.
      const bool timeout = dynamic_cast<const CORBA::TIMEOUT*>(&e) != nullptr;
      const std::string why = "unit " + unit.name + " on " + unit.host +
                              (timeout ? " did not answer within the run timeout" : " stopped answering") + " (" + corba::describe(e) + ")";
      if (timeout) failNow(task, why);
      else retryOrFail(task, why);
      std::lock_guard<std::mutex> l(m_);
      unit.alive = false;
      std::cerr << "ves-ce: dropped unit " << unit.name << ": " << corba::describe(e) << "\n";
      return;
    } catch (const std::exception& e) {
      retryOrFail(task, e.what());
    }
  }
}

void SweepScheduler::finish(Task& task, results::RunRecord rec) {
  SweepJob& j = *task.sweep;
  // Once this run is counted the job may be freed by a resubmission: what the
  // events need is copied while the run still holds it.
  const std::string sweepId = j.id, runIndex = std::to_string(rec.run->index);
  bool fresh = false;
  try {
    fresh = j.store->commit(j.id, j.spec, rec);
  } catch (const std::exception& e) {
    std::cerr << "ves-ce: " << e.what() << "\n";
    if (rec.failure.empty() && task.attempts + 1 < kMaxAttempts) {
      retryOrFail(task, e.what());
    } else {
      std::lock_guard<std::mutex> l(m_);
      --j.running;
      ++j.unwritten;  // ended, but not in the database: the summary says so
      j.writeError = e.what();
    }
    return;
  }
  std::string done, total;
  bool complete = false;
  {
    std::lock_guard<std::mutex> l(m_);
    --j.running;
    if (fresh) rec.failure.empty() ? ++j.done : ++j.failed;
    complete = j.finished();
    done = std::to_string(j.done + j.skipped + j.failed);
    total = std::to_string(j.runs.size());
  }
  events_.publish(open::eventXml("run-completed", 0, {{"sweep", sweepId}, {"run", runIndex}, {"done", done}, {"total", total}}));
  if (complete) events_.publish(open::eventXml("sweep-completed", 0, {{"sweep", sweepId}}));
}

void SweepScheduler::release(Task task) {
  std::lock_guard<std::mutex> l(m_);
  --task.sweep->running;
  if (task.sweep->cancelled) return;
  queue_.push_front(task);
  cv_.notify_one();
}

void SweepScheduler::failNow(Task task, const std::string& failure) {
  results::RunRecord rec;
  rec.run = &task.sweep->runs[task.run];
  rec.failure = failure;
  rec.attempts = task.attempts + 1;
  finish(task, std::move(rec));
}

void SweepScheduler::retryOrFail(Task task, const std::string& failure) {
  if (task.attempts + 1 >= kMaxAttempts) return failNow(task, failure);
  ++task.attempts;
  std::lock_guard<std::mutex> l(m_);
  --task.sweep->running;
  ++task.sweep->retried;
  if (task.sweep->cancelled) return;
  queue_.push_front(task);  // next in line, on whichever unit is free
  cv_.notify_one();
}

}  // namespace ves::servers
