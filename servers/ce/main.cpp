// ves-ce: the computational engine. Takes sweeps, queues their runs, hands
// them to the units that register with it, and commits results to SQLite.
#include <CLI/CLI.hpp>
#include <iostream>

#include "sweep_scheduler.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"
#include "../script_folders.h"
#include "../server_options.h"
#include "ves/corba/serve.h"
#include "ves/plugin/loader.h"

namespace ves::servers {
using corba::guarded;

class EngineServant final : public POA_ves::Engine {
 public:
  EngineServant(SweepScheduler& engine, corba::Notifier& events, corba::Orb& orb) : engine_(engine), events_(events), orb_(orb) {}

  CORBA::ULong registerUnit(::ves::Unit_ptr unit, const char* name, const char* host) override {
    return guarded([&] { return engine_.addUnit(unit, name, host); });
  }
  char* submit(const char* xml) override {
    return guarded([&] { return CORBA::string_dup(engine_.submit(xml).c_str()); });
  }
  char* status(const char* id) override {
    return guarded([&] { return CORBA::string_dup(engine_.status(id).c_str()); });
  }
  void cancel(const char* id) override { guarded([&] { engine_.cancel(id); }); }
  void ping() override {}
  void subscribe(::ves::Listener_ptr client) override { events_.subscribe(client); }
  void shutdown() override {
    engine_.stop();
    orb_.shutdown();
  }

 private:
  SweepScheduler& engine_;
  corba::Notifier& events_;
  corba::Orb& orb_;
};

}  // namespace ves::servers

int main(int argc, char** argv) {
  using namespace ves;
  CLI::App app{"ves-ce: the computational engine (sweeps over worker units, results in SQLite)"};
  corba::OrbOptions o;
  std::string database = "ves-results.sqlite";
  servers::addServerOptions(app, o, "Engine", 17402);
  app.add_option("--db", database, "database for sweeps that name none");
  std::vector<std::string> scripts;
  servers::addScriptsOption(app, scripts);
  CLI11_PARSE(app, argc, argv);
  return corba::serve("ce", o, [&database, &scripts](corba::Orb& orb, const corba::Announce& announce) {
    open::DocumentReader reader(open::defaultSchemaFile());
    plugin::Registry registry;
    plugin::Loader(plugin::Loader::defaultDirectories()).loadAll(registry);
    corba::Notifier events;
    servers::SweepScheduler engine(reader, registry, events, database, servers::scriptPolicy(scripts));
    servers::EngineServant servant(engine, events, orb);
    orb.activate(&servant, "Engine");
    announce("Engine");
    orb.run();
    engine.stop();
  });
}
