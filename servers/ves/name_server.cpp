#include "name_server.h"

#include "child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ves/corba/orb.h"

namespace ves::cli {
namespace {

std::string portOf(const std::string& url) {
  const auto colon = url.rfind(':');
  const auto hash = url.find('#');
  if (colon == std::string::npos) throw std::invalid_argument("--naming " + url + ": expected corbaname::HOST:PORT");
  return url.substr(colon + 1, hash == std::string::npos ? std::string::npos : hash - colon - 1);
}

}  // namespace

NameServer::NameServer(const std::string& url, const std::string& listen) {
  const std::string port = portOf(url);
  char dir[] = "/tmp/ves-names-XXXXXX";
  if (!mkdtemp(dir)) throw std::runtime_error("cannot make a log folder for omniNames");
  logDir_ = dir;
  const std::string log = (logDir_ / "omniNames.log").string();
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ == 0) {
    dieWithParent(parent);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    const std::string endpoint = "giop:tcp:" + listen + ":" + port;
    execlp("omniNames", "omniNames", "-start", port.c_str(), "-logdir", dir, "-ORBendPoint", endpoint.c_str(), nullptr);
    _exit(127);
  }
  // omniNames prints no ready line we can wait on; ask it until it answers.
  corba::OrbOptions o;
  o.callTimeoutMs = 1000;
  corba::Orb orb(o);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (;;) {
    try {
      CORBA::Object_var obj = orb.resolve("corbaloc::" + listen + ":" + port + "/NameService");
      if (!obj->_non_existent()) return;
    } catch (const CORBA::SystemException&) {
    }
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      stopNow();
      throw std::runtime_error("omniNames did not start (is port " + port + " free? is omniorb-nameserver installed?)");
    }
    if (std::chrono::steady_clock::now() > deadline) {
      stopNow();
      throw std::runtime_error("omniNames did not answer on port " + port + " within 10 s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // between attempts at a process with no ready line
  }
}

NameServer::~NameServer() { stopNow(); }

void NameServer::stopNow() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  if (!logDir_.empty()) {
    std::filesystem::remove_all(logDir_);
    logDir_.clear();
  }
}

}  // namespace ves::cli
