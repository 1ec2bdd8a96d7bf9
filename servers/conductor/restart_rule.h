#pragma once
// Which explorer process has the session's world, and how many died with it
// loaded. Each explorer answers a number of its own (Explorer::instance), so
// a conductor tells a restarted explorer from a stale pooled connection to
// the one it knows (which fails once and then reaches the same process). A
// world that two explorers in a row died with is not given to a third: one
// client's scenario never keeps a session's explorer dying.
#include <cstdint>

namespace ves::servers {

class RestartRule {
 public:
  enum class Verdict {
    same,    // the explorer that has the world: nothing to catch up
    reload,  // a new explorer: give it the world
    drop,    // a new explorer, and the world is kept from it
  };
  static constexpr int kMostDeaths = 2;

  // blame: a death since the last meeting counts against the world (not when
  // the request in flight is the one replacing it: load, restore).
  Verdict met(std::uint64_t instance, bool worldLoaded, bool blame) {
    if (instance == instance_) return Verdict::same;
    const bool died = instance_ != 0;
    instance_ = instance;
    if (!worldLoaded) return Verdict::reload;
    if (died && blame && ++deaths_ >= kMostDeaths) {
      deaths_ = 0;
      return Verdict::drop;
    }
    return Verdict::reload;
  }
  // A client gave the session a new world, or the world ran on: it starts afresh.
  void cleared() { deaths_ = 0; }

 private:
  std::uint64_t instance_ = 0;  // 0: none met yet
  int deaths_ = 0;
};

}  // namespace ves::servers
