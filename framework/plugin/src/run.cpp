#include "ves/plugin/run.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "ves/plugin/measure.h"

namespace ves::plugin {

open::Result runToEnd(Simulation& sim, const RunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = sim.agents().size();
  const double dt = sim.world().timestep();
  // Per agent, over the current window and the last complete one: the path its
  // drive asked for and the path it covered (frame by frame, so one circling
  // or hovering round a light covers its path though it ends where it began).
  std::vector<double> asked(n, 0), covered(n, 0), askedBefore(n, 0), coveredBefore(n, 0);
  std::vector<core::Vec2> last(n);
  for (std::size_t i = 0; i < n; ++i) last[i] = sim.agents()[i].position(sim.world());
  std::optional<std::string> hopeless;
  while (!sim.completed() && sim.frame() < o.framesMax) {
    sim.step();
    if ((hopeless = sim.cannotComplete())) {
      if (o.afterFrame) o.afterFrame(sim);
      break;
    }
    if (o.afterFrame) o.afterFrame(sim);
    if (!o.stuckWindow) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const Agent& a = sim.agents()[i];
      const core::Vec2 now = a.position(sim.world());
      asked[i] += a.commandedVelocity().length() * dt;
      covered[i] += (now - last[i]).length();
      last[i] = now;
    }
    if (sim.frame() % o.stuckWindow == 0) {
      askedBefore.swap(asked), coveredBefore.swap(covered);
      std::fill(asked.begin(), asked.end(), 0.0), std::fill(covered.begin(), covered.end(), 0.0);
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
  if (o.stuckWindow && sim.frame() >= o.stuckWindow)
    for (std::size_t i = 0; i < n; ++i)
      if (askedBefore[i] > 0 && coveredBefore[i] < o.stuckShare * askedBefore[i]) ++r.stuckAgents;
  r.groups = groupsOf(sim.scenario());
  r.metrics = measure(sim);
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ves::plugin
