// ves session SCENARIO: starts an explorer, a computational engine with one
// unit, and a conductor on 127.0.0.1 (or --listen), loads the scenario, prints
// the addresses, and stops them all on SIGINT or SIGTERM.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <optional>
#include <iostream>
#include <sstream>

#include "../script_folders.h"
#include "child_process.h"
#include "name_server.h"
#include "cli_checks.h"
#include "commands.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"
#include "ves/open/install_layout.h"
#include "ves/open/scenario_loader.h"
#include "ves/plugin/simulation.h"

namespace ves::cli {
namespace {

std::string exitText(int status) {
  if (WIFSIGNALED(status)) return "signal " + std::to_string(WTERMSIG(status));
  return "exit " + std::to_string(WEXITSTATUS(status));
}

// How often a server ended lately: one that ends again and again waits
// longer each time before it is restarted, up to half a minute, so a world
// that crashes the explorer at once cannot spin the machine (one client's
// world never ends the session).
class Restarts {
 public:
  static constexpr int kFreePerMinute = 5;
  std::chrono::seconds delay(std::chrono::steady_clock::time_point now) {
    while (!times_.empty() && now - times_.front() > std::chrono::minutes(1)) times_.pop_front();
    times_.push_back(now);
    const int over = static_cast<int>(times_.size()) - kFreePerMinute;
    if (over <= 0) return std::chrono::seconds(0);
    return std::chrono::seconds(std::min(30, 1 << std::min(over - 1, 5)));
  }

 private:
  std::deque<std::chrono::steady_clock::time_point> times_;
};

// A server the session starts again when it ends (the explorer, the unit).
struct Restartable {
  Restartable(std::string name, std::string program) : name(std::move(name)), program(std::move(program)) {}
  std::string name, program;
  std::vector<std::string> args;
  Child child;
  Restarts restarts;
  void start() { child = spawn(program, args, 20000); }
  bool ended(int& status) {
    if (child.pid <= 0 || waitpid(child.pid, &status, WNOHANG) != child.pid) return false;
    child.pid = -1;
    return true;
  }
  // Again, after its delay; false when a stop came while waiting. Throws
  // what spawn throws.
  bool restart() {
    if (const std::chrono::seconds wait = restarts.delay(std::chrono::steady_clock::now()); wait.count() > 0) {
      sigset_t stops;
      sigemptyset(&stops);
      sigaddset(&stops, SIGINT);
      sigaddset(&stops, SIGTERM);
      const timespec t{static_cast<time_t>(wait.count()), 0};
      if (sigtimedwait(&stops, nullptr, &t) > 0) return false;
    }
    start();
    std::cout << name << "-restarted-pid " << child.pid << std::endl;
    return true;
  }
};

// Until a stop signal or the conductor's end: servers that end are started
// again. Returns why the session ended by itself ("" for a stop).
std::string supervise(const sigset_t& signals, Child& conductor, Child& engine, Restartable& explorer, Restartable& unit) {
  int sig = 0;
  bool stopping = false;  // a client shut the session down: servers now end by request
  while (sigwait(&signals, &sig) == 0) {
    if (sig == SIGUSR1) {
      stopping = true;
      continue;
    }
    if (sig != SIGCHLD) return "";
    int status = 0;
    if (waitpid(conductor.pid, &status, WNOHANG) == conductor.pid) {
      conductor.pid = -1;
      return "";
    }
    if (stopping) continue;  // the conductor's end, still to come, ends the session
    if (engine.pid > 0 && waitpid(engine.pid, &status, WNOHANG) == engine.pid) engine.pid = -1;
    // A unit that ended itself (a run it could not stop) is replaced while
    // the engine is there to take it.
    if (unit.ended(status) && engine.pid > 0) try {
        if (!unit.restart()) return "";
      } catch (const std::exception& e) {
        std::cerr << "ves: session: a unit ended and another could not be started: " << e.what() << "\n";
      }
    if (explorer.ended(status)) {
      // The world's server comes back on its port; the conductor gives it
      // the scenario and the values set since, and tells its clients.
      std::cerr << "ves: session: the explorer ended (" << exitText(status) << "); restarting it\n";
      try {
        if (!explorer.restart()) return "";
      } catch (const std::exception& e) {
        return std::string("the explorer died and could not be restarted: ") + e.what();
      }
    }
  }
  return "";
}

}  // namespace

void addSessionCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto scenario = std::make_shared<std::string>();
  auto base = std::make_shared<int>(17400);
  auto listen = std::make_shared<std::string>("127.0.0.1");
  auto db = std::make_shared<std::string>("ves-results.sqlite");
  auto naming = std::make_shared<std::string>();
  auto namingStart = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("session", "Start a conductor, an explorer, an engine and a unit serving a scenario");
  cmd->add_option("scenario", *scenario, "scenario to load")->required();
  cmd->add_option("--port-base", *base, "conductor port; the explorer and the engine take the next two")
      ->check(wholeBetween(1, 65532));
  cmd->add_option("--db", *db, "the engine's database for submitted sweeps that name none");
  cmd->add_option("--naming", *naming, "register the servers in this omniNames (corbaname::HOST:PORT)");
  cmd->add_flag("--naming-start", *namingStart,
                "start an omniNames for the session (on --naming's port, or port-base + 3; temporary log folder)");
  cmd->add_option("--listen", *listen, "address to listen on");
  auto scripts = std::make_shared<std::vector<std::string>>();
  servers::addScriptsOption(*cmd, *scripts);
  cmd->callback([&ctx, &result, scenario, base, listen, db, naming, namingStart, scripts] {
    result = guarded([&] {
      // The servers run scripts only from the scenario's folder, the folders
      // named with --scripts and the installed examples: a client's scenario
      // or sweep naming another is refused.
      std::vector<std::string> folders = *scripts;
      folders.push_back(std::filesystem::absolute(*scenario).parent_path().lexically_normal().string());
      // A bad scenario fails before anything starts: the schema, the plugins and
      // the world's rules, as ves run checks them (its scripts compiled, not run).
      plugin::Simulation check(open::loadScenario(ctx.reader(), *scenario, {}), ctx.registry(),
                               servers::scriptPolicy(folders).compileOnly());
      std::ifstream in(*scenario, std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      // Signals wait for us on sigwait below; the servers get our SIGTERM instead.
      sigset_t set;
      sigemptyset(&set);
      sigaddset(&set, SIGINT);
      sigaddset(&set, SIGTERM);
      sigaddset(&set, SIGCHLD);
      sigaddset(&set, SIGUSR1);  // the conductor: a client asked the session to shut down
      pthread_sigmask(SIG_BLOCK, &set, nullptr);
      const std::string bin = binDir();
      Child conductor, engine;
      Restartable explorer("explorer", bin + "/ves-explorer"), unit("unit", bin + "/ves-unit");
      std::optional<NameServer> names;
      auto stopAll = [&] {
        stop(conductor);
        stop(unit.child);
        stop(engine);
        stop(explorer.child);
        names.reset();
      };
      std::vector<std::string> registry;  // servers also register here, when asked
      try {
        if (*namingStart) {
          if (naming->empty()) *naming = "corbaname::" + *listen + ":" + std::to_string(*base + 3);
          names.emplace(*naming, *listen);
        }
        if (!naming->empty()) registry = {"--naming", *naming};
        auto with = [&](std::vector<std::string> args) {
          args.insert(args.end(), registry.begin(), registry.end());
          return args;
        };
        explorer.args = servers::withScripts(with({"--port", std::to_string(*base + 1), "--listen", *listen}), folders);
        explorer.start();
        engine = spawn(bin + "/ves-ce", servers::withScripts(with({"--port", std::to_string(*base + 2), "--listen", *listen, "--db", *db}), folders),
                       20000);
        unit.args = servers::withScripts({"--ce", engine.address, "--listen", *listen}, folders);
        unit.start();
        conductor = spawn(bin + "/ves-conductor", with({"--port", std::to_string(*base), "--listen", *listen, "--explorer",
                                                        explorer.child.address, "--engine", engine.address,
                                                        "--supervisor", std::to_string(getpid())}),
                          20000);
        corba::Orb orb(corba::OrbOptions{});
        CORBA::Object_var obj = orb.resolve(conductor.address);
        ::ves::Conductor_var c = ::ves::Conductor::_unchecked_narrow(obj);
        c->load(text.str().c_str(), std::filesystem::absolute(*scenario).lexically_normal().c_str());
      } catch (const ::ves::Error& e) {
        stopAll();
        throw std::runtime_error(std::string("loading the scenario: ") + e.message.in());
      } catch (...) {
        stopAll();
        throw;
      }
      if (names) std::cout << "naming " << *naming << "\nnaming-pid " << names->pid() << "\n";
      std::cout << "conductor " << conductor.address << "\nexplorer " << explorer.child.address << "\nengine "
                << engine.address << "\nconductor-pid " << conductor.pid << "\nexplorer-pid " << explorer.child.pid
                << "\nengine-pid " << engine.pid << "\nunit-pid " << unit.child.pid << "\nsession ready" << std::endl;
      const std::string ended = supervise(set, conductor, engine, explorer, unit);
      stopAll();
      if (!ended.empty()) {
        std::cerr << "ves: session ended: " << ended << "\n";
        return kFailure;
      }
      std::cout << "session stopped" << std::endl;
      return kOk;
    });
  });
}

}  // namespace ves::cli
