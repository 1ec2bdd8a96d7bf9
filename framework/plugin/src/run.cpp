#include "ves/plugin/run.h"

#include <chrono>

#include "ves/plugin/measure.h"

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
  // "(frame N, 12 of 24 blocks placed)": how far the world got, in its words.
  const std::string progress = sim.worldPlugin().progressText();
  if (!r.completed && hopeless)
    r.reason = *hopeless + " (frame " + std::to_string(r.frames) + (progress.empty() ? "" : ", " + progress) + ")";
  else if (!r.completed)
    r.reason = "frame limit " + std::to_string(o.framesMax) + " reached" + (progress.empty() ? "" : " with " + progress);
  for (std::size_t i = 0; i < n; ++i) {
    const double stuck = o.stuckBodyLengths * sim.scenario().groups[static_cast<std::size_t>(sim.agents()[i].group())].size;
    const Agent& a = sim.agents()[i];
    if ((a.position(sim.world()) - previous[i]).length() < stuck && sim.frame() >= o.stuckWindow &&
        a.commandedVelocity().lengthSquared() > 0)
      ++r.stuckAgents;
  }
  r.groups = groupsOf(sim.scenario());
  r.metrics = measure(sim);
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ves::plugin
