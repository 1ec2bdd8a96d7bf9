// ves-conductor: the one door clients use. Forwards to the explorer and the
// computational engine; keeps what was loaded so a restarted explorer picks the
// session up again; answers state() of a paused world from its own copy;
// relays the explorer's and the engine's events to subscribed clients with
// oneway calls.
#include <CLI/CLI.hpp>
#include <iostream>
#include <atomic>
#include <type_traits>
#include <mutex>
#include <chrono>
#include <thread>
#include <utility>

#include <signal.h>
#include <sys/types.h>

#include "explorer_watch.h"
#include "restart_rule.h"
#include "state_cache.h"
#include "ves/corba/notifier.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"
#include "../server_options.h"
#include "ves/corba/serve.h"
#include "ves/corba/world_commands.h"
#include "ves/open/document_reader.h"
#include "ves/open/event.h"
#include "ves/open/xml_writer.h"

namespace ves::servers {
using corba::ErrorCode;
using corba::guarded;

// Receives the explorer's events and hands them on.
class Relay final : public POA_ves::Listener {
 public:
  explicit Relay(corba::Notifier& clients) : clients_(clients) {}
  void notify(const char* eventXml) override { clients_.publish(eventXml); }

 private:
  corba::Notifier& clients_;
};

class ConductorServant final : public POA_ves::Conductor {
 public:
  ConductorServant(corba::Orb& orb, std::string explorer, std::string engine, corba::Notifier& clients,
                   const open::DocumentReader& reader, pid_t supervisor)
      : orb_(orb),
        supervisor_(supervisor),
        explorerAddress_(std::move(explorer)),
        engineAddress_(std::move(engine)),
        clients_(clients),
        reader_(reader),
        relay_(clients),
        watch_(orb, explorerAddress_, [this] { explorerLost(); }) {}

  void activate() {
    orb_.activate(this, "Conductor");
    orb_.activate(&relay_, "Relay");
    // Not _this(): that would activate it again in the RootPOA, which never serves.
    CORBA::Object_var obj = orb_.reference("Relay");
    relayRef_ = ::ves::Listener::_narrow(obj);
  }

  void load(const char* xml, const char* source) override {
    // Checked here too, so a bad document is refused without bothering the explorer.
    const open::Element doc = guarded([&] { return reader_.readString(xml, *source ? source : "load request", "scenario"); });
    {
      Changing c(cache_);
      forward([&](::ves::Explorer_ptr e) { e->load(xml, source); }, true);
    }
    cache_.setRunning(false);
    std::lock_guard<std::mutex> l(m_);
    scenario_ = xml;
    scenarioName_ = nameOf(doc);
    source_ = source;
    sets_.clear();
    dropped_.clear();
    restarts_.cleared();
  }
  void start() override {
    cache_.setRunning(true);  // first, so no answer from here on is kept
    forward([](::ves::Explorer_ptr e) { e->start(); });
  }
  void setRate(CORBA::Double rate) override {
    forward([rate](::ves::Explorer_ptr e) { e->setRate(rate); });
    std::lock_guard<std::mutex> l(m_);
    rate_ = rate;  // a restarted explorer keeps the pace
  }
  void pause() override {
    forward([](::ves::Explorer_ptr e) { e->pause(); });
    cache_.setRunning(false);
  }
  CORBA::ULongLong step(CORBA::ULong n) override {
    Changing c(cache_);
    return forward([n](::ves::Explorer_ptr e) { return e->step(n); });
  }
  void reset() override {
    Changing c(cache_);
    forward([](::ves::Explorer_ptr e) { e->reset(); });
  }
  void set(const char* path, const char* value) override {
    {
      Changing c(cache_);
      forward([&](::ves::Explorer_ptr e) { e->set(path, value); });
    }
    // Only the latest value of a path matters to a restarted explorer; keeping
    // every one would grow without bound under a client that sets in a loop.
    std::lock_guard<std::mutex> l(m_);
    std::erase_if(sets_, [&](const auto& s) { return s.first == path; });
    sets_.emplace_back(path, value);
  }
  char* state() override {
    if (auto kept = cache_.get()) return CORBA::string_dup(kept->c_str());
    const std::uint64_t epoch = cache_.epoch();
    CORBA::String_var s = forward([](::ves::Explorer_ptr e) { return e->state(); });
    cache_.put(epoch, s.in());
    return s._retn();
  }
  char* save() override {
    return forward([](::ves::Explorer_ptr e) { return e->save(); });
  }
  void restore(const char* xml) override {
    const open::Element doc = guarded([&] { return reader_.readString(xml, "restore request", "checkpoint"); });
    {
      Changing c(cache_);
      forward([&](::ves::Explorer_ptr e) { e->restore(xml); }, true);
    }
    cache_.setRunning(false);
    // A restarted explorer gets the checkpoint's scenario back, from frame 0.
    std::lock_guard<std::mutex> l(m_);
    if (const open::Element* s = doc.child("scenario")) {
      scenario_ = open::toXml(*s);
      scenarioName_ = nameOf(*s);
    }
    source_.clear();
    sets_.clear();
    dropped_.clear();
    restarts_.cleared();
  }
  char* parameters() override {
    return forward([](::ves::Explorer_ptr e) { return e->parameters(); });
  }
  ::ves::Bytes* frame(const char* camera, CORBA::Long w, CORBA::Long h) override {
    return forward([&](::ves::Explorer_ptr e) { return e->frame(camera, w, h); });
  }
  char* command(const char* xml) override {
    return guarded([&] {
      return CORBA::string_dup(corba::runCommand(*this, reader_, xml).c_str());
    });
  }
  void subscribe(::ves::Listener_ptr client) override { clients_.subscribe(client); }
  char* submit(const char* xml) override {
    guarded([&] { reader_.readString(xml, "submit request", "sweep"); });
    return toEngine([&](::ves::Engine_ptr e) { return e->submit(xml); });
  }
  char* jobs() override {
    return toEngine([](::ves::Engine_ptr e) { return e->status(""); });
  }
  // Stops the whole session: the explorer, the engine (which stops its units)
  // and this conductor. A server already gone is no reason to stay up.
  void shutdown() override {
    // A session's supervisor first learns that the servers are asked to end,
    // so it does not take their ends for deaths and start them again.
    if (supervisor_ > 0) ::kill(supervisor_, SIGUSR1);
    watch_.stop();
    try {
      explorer()->shutdown();
    } catch (const CORBA::Exception&) {
    }
    try {
      engine()->shutdown();
    } catch (const CORBA::Exception&) {
    }
    orb_.shutdown();
  }

 private:
  // A reference of the caller's own: another thread may drop ours meanwhile.
  ::ves::Explorer_var explorer() {
    std::lock_guard<std::mutex> l(m_);
    if (CORBA::is_nil(explorer_)) {
      CORBA::Object_var obj = orb_.resolve(explorerAddress_);
      explorer_ = ::ves::Explorer::_unchecked_narrow(obj);
    }
    return ::ves::Explorer::_duplicate(explorer_.in());
  }

  // The engine is optional for a live session: reached on first use, with our
  // relay subscribed so its events (runs, sweeps) reach our clients too.
  ::ves::Engine_var engine() {
    std::lock_guard<std::mutex> l(m_);
    if (CORBA::is_nil(engine_)) {
      CORBA::Object_var obj = orb_.resolve(engineAddress_);
      engine_ = ::ves::Engine::_unchecked_narrow(obj);
      engineSubscribed_ = false;
    }
    return ::ves::Engine::_duplicate(engine_);
  }

  template <class F>
  auto toEngine(F f) -> decltype(f(::ves::Engine_ptr{})) {
    try {
      ::ves::Engine_var e = engine();
      if (!engineSubscribed_.exchange(true)) {  // once, whichever request comes first
        try {
          e->subscribe(relayRef_);
        } catch (...) {
          engineSubscribed_ = false;
          throw;
        }
      }
      return f(e.in());
    } catch (const ::ves::Error&) {
      throw;
    } catch (const CORBA::SystemException& x) {
      std::lock_guard<std::mutex> l(m_);
      engine_ = ::ves::Engine::_nil();
      corba::raise(ErrorCode::unavailable,
                   "the computational engine at " + engineAddress_ + " is not answering (" + corba::describe(x) + ")");
    }
  }

  // The explorer went away: nothing kept from it holds any more.
  void explorerLost() {
    {
      std::lock_guard<std::mutex> l(m_);
      stale_ = true;
      lost_ = true;
      explorer_ = ::ves::Explorer::_nil();
    }
    cache_.invalidate();
  }

  // A restarted explorer knows nothing: give it the scenario, the changes made
  // since, and our relay before anything else.
  // Answers whether e is an explorer not met before. blame: see RestartRule::met.
  bool catchUp(::ves::Explorer_ptr e, bool blame) {
    {
      std::lock_guard<std::mutex> l(m_);
      if (!stale_) return false;
    }
    const std::uint64_t instance = e->instance();
    std::string scenario, source, dropped;
    std::vector<std::pair<std::string, std::string>> sets;
    double rate = 0;
    {
      std::lock_guard<std::mutex> l(m_);
      const RestartRule::Verdict v = restarts_.met(instance, !scenario_.empty(), blame);
      if (v == RestartRule::Verdict::same) {
        stale_ = lost_ = false;  // a stale connection to the explorer that has everything
        return false;
      }
      if (v == RestartRule::Verdict::drop) {
        dropped_ = "the world '" + scenarioName_ + "' was not loaded again: the explorer died " +
                   std::to_string(RestartRule::kMostDeaths) + " times in a row with it loaded (load a world to go on)";
        dropped = dropped_;
        scenario_.clear();
        sets_.clear();
      }
      scenario = scenario_;
      source = source_;
      sets = sets_;
      rate = rate_;
    }
    Changing c(cache_);  // a restarted explorer is back at frame 0
    e->subscribe(relayRef_);
    if (!scenario.empty()) e->load(scenario.c_str(), source.c_str());
    for (const auto& [p, v] : sets) e->set(p.c_str(), v.c_str());
    if (rate > 0) e->setRate(rate);
    bool wasLost = false;
    {
      std::lock_guard<std::mutex> l(m_);
      stale_ = false;
      wasLost = std::exchange(lost_, false);
    }
    // Clients learn that the world is a new one, back at frame 0, or gone and why.
    if (wasLost || !dropped.empty()) {
      std::vector<std::pair<std::string, std::string>> about{{"scenario-reloaded", scenario.empty() ? "false" : "true"}};
      if (!dropped.empty()) about.emplace_back("reason", dropped);
      clients_.publish(open::eventXml("explorer-restarted", 0, about));
    }
    return true;
  }

  static std::string nameOf(const open::Element& scenario) {
    const std::string* name = scenario.attribute("name");
    return name ? *name : "unnamed";
  }

  // Retries after a broken connection: a restarted explorer is then reached
  // afresh (and brought up to date) instead of failing on the old one.
  // replacing: the request gives the session a new world (load, restore), so
  // an explorer dying under it says nothing against the old one. A request
  // that two new explorers died under is not sent to a third.
  template <class F>
  auto forward(F f, bool replacing = false) -> decltype(f(::ves::Explorer_ptr{})) {
    int restarted = 0;
    const auto began = std::chrono::steady_clock::now();
    for (int attempt = 0;; ++attempt) {
      try {
        ::ves::Explorer_var held = explorer();
        ::ves::Explorer_ptr e = held.in();
        if (catchUp(e, !replacing) && attempt > 0 && ++restarted >= RestartRule::kMostDeaths)
          corba::raise(ErrorCode::unavailable, "the explorer died " + std::to_string(restarted) +
                                                   " times while serving this request; it is not sent again");
        if constexpr (std::is_void_v<decltype(f(e))>) {
          f(e);
          watch_.answered();
          return;
        } else {
          auto answer = f(e);
          watch_.answered();
          return answer;
        }
      } catch (const ::ves::Error& x) {
        std::string dropped;
        {
          std::lock_guard<std::mutex> l(m_);
          dropped = dropped_;
        }
        if (x.code == static_cast<CORBA::Long>(ErrorCode::notLoaded) && !dropped.empty()) corba::raise(ErrorCode::notLoaded, dropped);
        throw;
      } catch (const CORBA::SystemException& x) {
        explorerLost();
        // OBJECT_NOT_EXIST: a restarted explorer on its port, its servant not yet there.
        const bool broken = dynamic_cast<const CORBA::COMM_FAILURE*>(&x) || dynamic_cast<const CORBA::TRANSIENT*>(&x) ||
                            dynamic_cast<const CORBA::OBJECT_NOT_EXIST*>(&x);
        // Each pooled connection to a dead explorer fails once, fast; then the
        // retries wait for the session to have started a new one (it does
        // within a second or two, unless the explorer keeps dying).
        if (broken && std::chrono::steady_clock::now() - began < kRestartPatience) {
          if (attempt >= 8) std::this_thread::sleep_for(std::chrono::milliseconds(100));  // polling for the new explorer
          continue;
        }
        corba::raise(ErrorCode::unavailable,
                     "the explorer at " + explorerAddress_ + " is not answering (" + corba::describe(x) + ")");
      }
    }
  }

  static constexpr std::chrono::seconds kRestartPatience{8};
  corba::Orb& orb_;
  pid_t supervisor_;  // 0: none to tell
  std::string explorerAddress_;
  std::string engineAddress_;
  corba::Notifier& clients_;
  const open::DocumentReader& reader_;
  Relay relay_;
  StateCache cache_;
  ::ves::Listener_var relayRef_;
  std::mutex m_;
  ::ves::Explorer_var explorer_;
  ::ves::Engine_var engine_;
  std::atomic<bool> engineSubscribed_{false};
  bool stale_ = true;  // the explorer has not heard from us yet
  bool lost_ = false;  // ... because the one we knew went away
  RestartRule restarts_;
  std::string dropped_;  // why the world is gone, until a client loads one
  std::string scenario_, scenarioName_, source_;
  std::vector<std::pair<std::string, std::string>> sets_;
  double rate_ = 0;
  // Last: its thread calls back into the members above, so it is made after
  // them and stopped (destroyed) before any of them goes.
  ExplorerWatch watch_;
};

}  // namespace ves::servers

int main(int argc, char** argv) {
  using namespace ves;
  CLI::App app{"ves-conductor: the control API of a VES session"};
  corba::OrbOptions o;
  std::string explorer = "corbaloc::127.0.0.1:17401/Explorer";
  std::string engine = "corbaloc::127.0.0.1:17402/Engine";
  servers::addServerOptions(app, o, "Conductor", 17400);
  app.add_option("--explorer", explorer, "the explorer's address");
  app.add_option("--engine", engine, "the computational engine's address");
  pid_t supervisor = 0;
  app.add_option("--supervisor", supervisor, "process told (SIGUSR1) when a client shuts the session down (ves session's own)")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  return corba::serve("conductor", o, [&explorer, &engine, supervisor](corba::Orb& orb, const corba::Announce& announce) {
    open::DocumentReader reader(open::defaultSchemaFile());
    corba::Notifier clients;
    servers::ConductorServant servant(orb, explorer, engine, clients, reader, supervisor);
    servant.activate();
    announce("Conductor");
    orb.run();
  });
}
