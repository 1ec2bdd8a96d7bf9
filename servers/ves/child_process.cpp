#include "child_process.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>

#include "ves/open/install_layout.h"

namespace ves::cli {

void dieWithParent(pid_t parent) {
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(1);
}

Child spawn(const std::string& exe, const std::vector<std::string>& args, int timeoutMs) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t parent = getpid();
  pid_t pid = fork();
  if (pid == 0) {
    dieWithParent(parent);
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    close(fds[1]);
    // The parent may block these to wait for them; the child must not inherit that.
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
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

std::string binDir() { return (open::installPrefix() / "bin").string(); }

}  // namespace ves::cli
