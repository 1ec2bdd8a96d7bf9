#pragma once
// How a Simulation runs its agents' phases over threads (oneTBB), kept out of
// the public header.
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <vector>

#include "ves/plugin/simulation.h"

namespace ves::plugin {

// The sense and control phases run over agents on a oneTBB arena of the
// scenario's thread count. Each agent's sensors and controller touch only that
// agent's state (and queue requests in its own slot), so the order agents are
// run in cannot change anything: results are the same for any thread count.
struct Simulation::Parallel {
  // Left to itself (threads="0": every core) a world goes parallel only with
  // enough agents to pay for waking the workers twice a frame (measured: at
  // 1,000 diffusion robots two threads were no faster than one), 16 agents a
  // task; a thread count asked for is honoured at any size, in tasks of a few.
  static constexpr std::size_t kGrain = 16, kAutomaticFrom = 2048;
  explicit Parallel(int threads)
      : asked(threads > 0), count(threads > 0 ? threads : tbb::this_task_arena::max_concurrency()), arena(count) {
    // More threads than cores is honoured too (TBB caps its workers at the
    // core count unless told otherwise).
    if (count > tbb::this_task_arena::max_concurrency())
      limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(count));
  }

  template <class F>
  void overAgents(std::vector<Agent>& agents, F&& f) {
    const std::size_t n = agents.size();
    if (count == 1 || n < 2 || (!asked && n < kAutomaticFrom)) {
      for (Agent& a : agents) f(a);
      return;
    }
    const std::size_t grain = asked ? std::clamp<std::size_t>(n / (4 * static_cast<std::size_t>(count)), 1, kGrain) : kGrain;
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) f(agents[i]);
      });
    });
  }

  // Few large tasks (a physics region each), so one per index.
  void overIndices(std::size_t n, const std::function<void(std::size_t)>& f) {
    if (count == 1 || n < 2) {
      for (std::size_t i = 0; i < n; ++i) f(i);
      return;
    }
    arena.execute([&] { tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) { f(i); }); });
  }

  bool asked;
  int count;
  std::optional<tbb::global_control> limit;
  tbb::task_arena arena;
};

}  // namespace ves::plugin
