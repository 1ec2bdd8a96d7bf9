// ves run SCENARIO.xml: one run, headless, to completion or the frame limit.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "output_file.h"
#include "ves/open/scenario_loader.h"
#include "ves/plugin/run.h"
#include "ves/plugin/simulation.h"

namespace ves::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed, framesMax;
  bool json = false;
  std::string placements, trace;
  std::uint64_t traceEvery = 1;
};

void writePlacements(std::ostream& out, const core::EventLog& log) {
  out << "frame,agent,block,cell_x,cell_y\n";
  for (const core::Event& e : log.events())
    if (e.kind == "attach") out << e.frame << ',' << e.agent << ',' << e.entity << ',' << e.cellX << ',' << e.cellY << '\n';
}

int run(CliContext& ctx, const RunArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (a.seed) sets.push_back("run.seed=" + std::to_string(*a.seed));
  if (a.framesMax) sets.push_back("run.frames-max=" + std::to_string(*a.framesMax));
  open::Scenario scenario = open::loadScenario(ctx.reader(), a.scenario, sets);
  plugin::Simulation sim(scenario, ctx.registry());

  std::optional<OutputFile> placements, trace;
  if (!a.placements.empty()) placements.emplace(a.placements);
  plugin::RunOptions opt;
  opt.framesMax = scenario.run.framesMax;
  if (!a.trace.empty()) {
    trace.emplace(a.trace);
    trace->stream() << "frame,agent,x,y,mode,holding\n" << std::setprecision(9);
    opt.afterFrame = [&trace, every = a.traceEvery](const plugin::Simulation& s) {
      if (s.frame() % every) return;
      for (const plugin::Agent& ag : s.agents()) {
        core::Vec2 p = ag.position(s.world());
        trace->stream() << s.frame() << ',' << ag.index() << ',' << p.x << ',' << p.y << ',' << ag.mode << ','
                        << (s.worldPlugin().agentHolding(ag.index()) ? 1 : 0) << '\n';
      }
    };
  }
  open::Result r = plugin::runToEnd(sim, opt);
  if (placements) {
    writePlacements(placements->stream(), sim.world().log());
    placements->commit();
  }
  if (trace) trace->commit();

  const double fps = r.wallSeconds > 0 ? static_cast<double>(r.frames) / r.wallSeconds : 0;
  if (a.json) {
    nlohmann::json j;
    j["scenario"] = r.scenario;
    j["seed"] = r.seed;
    j["frames"] = r.frames;
    j["completed"] = r.completed;
    j["blocks_placed"] = r.blocksPlaced;
    j["blocks_total"] = r.blocksTotal;
    j["agents"] = sim.agents().size();
    j["blocks_per_agent"] = r.blocksPerAgent;
    j["stuck_agents"] = r.stuckAgents;
    j["wall_seconds"] = r.wallSeconds;
    j["frames_per_second"] = fps;
    j["simulated_seconds"] = static_cast<double>(r.frames) * scenario.run.timestep;
    if (!r.completed) j["reason"] = r.reason;
    std::cout << j.dump() << "\n";
  } else {
    std::cout << r.scenario << " seed " << r.seed << ": " << (r.completed ? "completed" : "not completed") << " in "
              << r.frames << " frames (" << std::fixed << std::setprecision(1)
              << static_cast<double>(r.frames) * scenario.run.timestep << " s simulated), " << r.blocksPlaced << "/"
              << r.blocksTotal << " blocks by " << sim.agents().size() << " agents; " << std::setprecision(3)
              << r.wallSeconds << " s wall, " << std::setprecision(0) << fps << " frames/s\n";
    if (!r.completed) std::cout << "reason: " << r.reason << "\n";
    if (r.stuckAgents) std::cout << "stuck agents at the end: " << r.stuckAgents << "\n";
  }
  return r.completed ? kOk : kFailure;
}

}  // namespace

void addRunCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run a scenario headless to completion or the frame limit");
  cmd->add_option("scenario", a->scenario, "scenario document")->required();
  cmd->add_option("--seed", a->seed, "root seed (same as --set run.seed=N)");
  cmd->add_option("--set", a->sets, "PATH=VALUE, e.g. agents.count=4 or agents.sensor[block].range=40")->take_all();
  cmd->add_option("--frames-max", a->framesMax, "frame limit (same as --set run.frames-max=N)");
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->add_option("--placements", a->placements, "write frame,agent,block,cell_x,cell_y CSV");
  cmd->add_option("--trace", a->trace, "write per-frame agent poses and modes (CSV)");
  cmd->add_option("--trace-every", a->traceEvery, "trace every K frames")->check(CLI::PositiveNumber);
  cmd->callback([&ctx, &result, a] { result = guarded([&] { return run(ctx, *a); }); });
}

}  // namespace ves::cli
