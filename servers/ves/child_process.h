#pragma once
// Server processes that `ves session` and `ves sweep` start: each prints one
// line "NAME ADDRESS" once it serves, which spawn() waits for.
#include <sys/types.h>

#include <string>
#include <vector>

namespace ves::cli {

struct Child {
  pid_t pid = -1;
  std::string address;
};

// In a child just forked from `parent`: ask for SIGTERM when the parent dies
// (even by SIGKILL), and leave at once if it already has.
void dieWithParent(pid_t parent);
// Starts exe with args and waits up to timeoutMs for its ready line. The
// child dies with this process.
Child spawn(const std::string& exe, const std::vector<std::string>& args, int timeoutMs);
// SIGTERM, then waits for it.
void stop(Child& child);
// The folder of the VES executables (beside this one).
std::string binDir();

}  // namespace ves::cli
