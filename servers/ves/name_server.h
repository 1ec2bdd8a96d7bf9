#pragma once
// An omniNames of our own for `ves session --naming-start`: its log folder is
// temporary, it listens only on the session's address, and it is stopped (and
// its folder removed) with the session.
#include <sys/types.h>

#include <filesystem>
#include <string>

namespace ves::cli {

class NameServer {
 public:
  // url: corbaname::HOST:PORT. Returns once the service answers; throws if it does not.
  NameServer(const std::string& url, const std::string& listen);
  ~NameServer();
  NameServer(const NameServer&) = delete;
  NameServer& operator=(const NameServer&) = delete;
  pid_t pid() const { return pid_; }

 private:
  void stopNow();
  pid_t pid_ = -1;
  std::filesystem::path logDir_;
};

}  // namespace ves::cli
