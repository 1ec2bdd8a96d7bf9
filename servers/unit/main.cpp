// ves-unit: a headless worker. Registers with the computational engine, runs
// the jobs it is handed one at a time, and leaves when the engine goes away.
// Links no rendering code: a unit never loads OSG.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <thread>

#include "../unit_options.h"
#include "unit_servant.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"
#include "ves/corba/serve.h"
#include "ves/open/document_error.h"
#include "ves/open/document_reader.h"
#include "ves/open/scenario.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/loader.h"
#include "ves/plugin/run.h"
#include "ves/plugin/simulation.h"

namespace ves::servers {
using corba::guarded;

// The engine is the unit's reason to live: when it stops answering, stop.
class EngineWatch {
 public:
  EngineWatch(::ves::Engine_ptr engine, corba::Orb& orb) : engine_(::ves::Engine::_duplicate(engine)), orb_(orb) {
    thread_ = std::thread([this] { loop(); });
  }
  ~EngineWatch() {
    {
      std::lock_guard<std::mutex> l(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  void loop() {
    int failures = 0;
    std::unique_lock<std::mutex> l(m_);
    while (!cv_.wait_for(l, std::chrono::seconds(1), [&] { return stop_; })) {
      l.unlock();
      try {
        engine_->ping();
        failures = 0;
      } catch (const CORBA::Exception&) {
        if (++failures >= 3) {
          std::cerr << "ves-unit: the engine stopped answering; leaving\n";
          orb_.shutdown();
          l.lock();
          return;
        }
      }
      l.lock();
    }
  }
  ::ves::Engine_var engine_;
  corba::Orb& orb_;
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace ves::servers

int main(int argc, char** argv) {
  using namespace ves;
  CLI::App app{"ves-unit: a headless worker for the computational engine"};
  corba::OrbOptions o;
  o.ephemeral = true;  // the engine calls us back on whatever port we get
  o.callTimeoutMs = 3000;
  servers::UnitOptions unit;
  servers::addUnitOptions(app, unit);
  CLI11_PARSE(app, argc, argv);
  o.listen = unit.listen;
  const std::string engineAddress = unit.engine;
  const std::string name = unit.name.empty() ? "unit-" + std::to_string(getpid()) : unit.name;
  // SIGTERM (a scheduler's cancel or preemption) is the servant's to handle:
  // it abandons a run in progress and answers it "leaving" before going.
  // Held by the signal waiter while it calls in, so it never calls a servant being destroyed.
  std::atomic<std::shared_ptr<servers::UnitServant>> active;
  return corba::serve("unit", o, [&](corba::Orb& orb, const corba::Announce& announce) {
    open::DocumentReader reader(open::defaultSchemaFile());
    plugin::Registry registry;
    plugin::Loader(plugin::Loader::defaultDirectories()).loadAll(registry);
    std::optional<servers::UnitServant::Clock::time_point> limit;
    if (unit.timeLimitSeconds > 0)
      limit = servers::UnitServant::Clock::now() + std::chrono::duration_cast<servers::UnitServant::Clock::duration>(
                                                       std::chrono::duration<double>(unit.timeLimitSeconds));
    auto held = std::make_shared<servers::UnitServant>(reader, registry, orb, limit, servers::scriptPolicy(unit.scripts));
    servers::UnitServant& servant = *held;
    active.store(held);
    orb.activate(&servant, "Unit");
    CORBA::Object_var self = orb.reference("Unit");
    CORBA::Object_var obj = orb.resolve(engineAddress);
    ::ves::Engine_var engine = ::ves::Engine::_narrow(obj);
    if (CORBA::is_nil(engine)) throw std::runtime_error(engineAddress + " is not an engine");
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    try {
      engine->registerUnit(::ves::Unit::_narrow(self), name.c_str(), host);
    } catch (const ::ves::Error& e) {
      throw std::runtime_error("the engine refused this unit: " + corba::describe(e));
    } catch (const CORBA::SystemException& e) {
      throw std::runtime_error("cannot reach the engine at " + engineAddress + " (" + corba::describe(e) + ")");
    }
    servers::EngineWatch watch(engine, orb);
    announce("Unit");
    orb.run();
    active.store(nullptr);
  }, [&active] {
    if (auto s = active.load()) s->terminate();
  });
}
