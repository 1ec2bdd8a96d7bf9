#include "ves/plugin/run.h"

#include <chrono>

namespace ves::plugin {

open::Result runToEnd(Simulation& sim, const RunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = sim.agents().size();
  std::vector<core::Vec2> checkpoint(n), previous(n);
  auto snapshot = [&](std::vector<core::Vec2>& into) {
    for (std::size_t i = 0; i < n; ++i) into[i] = sim.agents()[i].position(sim.world());
  };
  snapshot(checkpoint);
  previous = checkpoint;
  std::optional<std::string> hopeless;
  while (!sim.completed() && sim.frame() < o.framesMax) {
    sim.step();
    if ((hopeless = sim.cannotComplete())) {
      if (o.afterFrame) o.afterFrame(sim);
      break;
    }
    if (o.afterFrame) o.afterFrame(sim);
    if (o.stuckWindow && sim.frame() % o.stuckWindow == 0) {
      previous = checkpoint;
      snapshot(checkpoint);
    }
  }
  open::Result r;
  r.scenario = sim.scenario().name;
  r.seed = sim.scenario().run.seed;
  r.frames = sim.frame();
  r.completed = sim.completed() || (!sim.worldPlugin().hasGoal() && sim.frame() >= o.framesMax);
  r.blocksPlaced = sim.worldPlugin().progress();
  r.blocksTotal = sim.worldPlugin().total();
  if (!r.completed && hopeless)
    r.reason = *hopeless + " (frame " + std::to_string(r.frames) + ", " + std::to_string(sim.worldPlugin().progress()) + " of " +
               std::to_string(sim.worldPlugin().total()) + " blocks placed)";
  else if (!r.completed)
    r.reason = "frame limit " + std::to_string(o.framesMax) + " reached with " + std::to_string(r.blocksPlaced) + " of " +
               std::to_string(r.blocksTotal) + " blocks placed";
  const double stuck = o.stuckBodyLengths * sim.scenario().agents.size;
  for (std::size_t i = 0; i < n; ++i) {
    r.blocksPerAgent.push_back(sim.worldPlugin().agentScore(static_cast<int>(i)));
    if ((sim.agents()[i].position(sim.world()) - previous[i]).length() < stuck && sim.frame() >= o.stuckWindow)
      ++r.stuckAgents;
  }
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ves::plugin
