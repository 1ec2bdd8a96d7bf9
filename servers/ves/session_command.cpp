// ves session SCENARIO: starts an explorer and a conductor on 127.0.0.1 (or
// --listen), loads the scenario, prints the addresses, and stops them all on
// SIGINT or SIGTERM.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"
#include "ves/open/install_layout.h"

namespace ves::cli {
namespace {

struct Child {
  pid_t pid = -1;
  std::string address;
};

// Starts a server and waits for the one line it prints once it is serving.
Child spawn(const std::string& exe, const std::vector<std::string>& args, int timeoutMs) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> argv;
    std::vector<std::string> all = {exe};
    all.insert(all.end(), args.begin(), args.end());
    for (std::string& s : all) argv.push_back(s.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  close(fds[1]);
  std::string line;
  pollfd p{fds[0], POLLIN, 0};
  char ch;
  while (poll(&p, 1, timeoutMs) > 0 && read(fds[0], &ch, 1) == 1 && ch != '\n') line += ch;
  close(fds[0]);
  auto space = line.find(' ');
  if (space == std::string::npos) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    throw std::runtime_error(exe + " did not start (is its port free?)");
  }
  return {pid, line.substr(space + 1)};
}

void stop(Child& c) {
  if (c.pid <= 0) return;
  kill(c.pid, SIGTERM);
  waitpid(c.pid, nullptr, 0);
  c.pid = -1;
}

}  // namespace

void addSessionCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto scenario = std::make_shared<std::string>();
  auto base = std::make_shared<int>(17400);
  auto listen = std::make_shared<std::string>("127.0.0.1");
  auto* cmd = app.add_subcommand("session", "Start a conductor and an explorer serving a scenario");
  cmd->add_option("scenario", *scenario, "scenario to load")->required();
  cmd->add_option("--port-base", *base, "conductor port; the explorer takes the next one");
  cmd->add_option("--listen", *listen, "address to listen on");
  cmd->callback([&ctx, &result, scenario, base, listen] {
    result = guarded([&] {
      ctx.reader().readFile(*scenario, "scenario");  // a bad scenario fails before anything starts
      std::ifstream in(*scenario, std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      // Signals wait for us on sigwait below; the servers get our SIGTERM instead.
      sigset_t set;
      sigemptyset(&set);
      sigaddset(&set, SIGINT);
      sigaddset(&set, SIGTERM);
      sigaddset(&set, SIGCHLD);
      pthread_sigmask(SIG_BLOCK, &set, nullptr);
      const std::string bin = (open::installPrefix() / "bin").string();
      Child explorer, conductor;
      try {
        explorer = spawn(bin + "/ves-explorer", {"--port", std::to_string(*base + 1), "--listen", *listen}, 20000);
        conductor = spawn(bin + "/ves-conductor",
                          {"--port", std::to_string(*base), "--listen", *listen, "--explorer", explorer.address}, 20000);
        corba::Orb orb(corba::OrbOptions{});
        CORBA::Object_var obj = orb.resolve(conductor.address);
        ::ves::Conductor_var c = ::ves::Conductor::_unchecked_narrow(obj);
        c->load(text.str().c_str());
      } catch (const ::ves::Error& e) {
        stop(conductor);
        stop(explorer);
        throw std::runtime_error(std::string("loading the scenario: ") + e.message.in());
      } catch (...) {
        stop(conductor);
        stop(explorer);
        throw;
      }
      std::cout << "conductor " << conductor.address << "\nexplorer " << explorer.address << "\nconductor-pid "
                << conductor.pid << "\nexplorer-pid " << explorer.pid << "\nsession ready" << std::endl;
      int sig = 0;
      while (sigwait(&set, &sig) == 0) {
        if (sig != SIGCHLD) break;
        // A server died: the session goes on (the conductor reports it), unless it was the conductor.
        int status = 0;
        if (waitpid(conductor.pid, &status, WNOHANG) == conductor.pid) {
          conductor.pid = -1;
          break;
        }
        if (waitpid(explorer.pid, &status, WNOHANG) == explorer.pid) explorer.pid = -1;
      }
      stop(conductor);
      stop(explorer);
      std::cout << "session stopped" << std::endl;
      return kOk;
    });
  });
}

}  // namespace ves::cli
