// ves run SCENARIO.xml: one run, headless, to completion or the frame limit.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <cstdio>
#include "ves/open/document_error.h"

#include "checkpoint_folder.h"
#include "cli_checks.h"
#include "commands.h"
#include "frame_folder.h"
#include "own_outputs.h"
#include "ves/open/scenario_loader.h"
#include "ves/plugin/checkpoint.h"
#include "ves/plugin/run.h"
#include "ves/plugin/simulation.h"
#include "ves/render/render_settings.h"
#include "ves/render/renderer.h"
#include "ves/render/video_encoder.h"

namespace ves::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed, framesMax, threads;
  bool json = false;
  std::string placements, trace;
  std::string restore, checkpointDir;
  std::uint64_t checkpointEvery = 0;
  std::uint64_t traceEvery = 1;
  // rendering
  std::string snapshot, framesDir, record;
  // Given on the command line, these override the scenario's <render>.
  std::optional<std::string> camera, size, overlay, shadows;
  std::optional<std::uint64_t> every;
  std::optional<int> msaa;
  bool legend = false;
  int fps = 30;
  bool overwrite = false;
  bool rendering() const { return !snapshot.empty() || !framesDir.empty() || !record.empty(); }
};

// The scenario's <render> defaults, then the command line's options.
render::RenderSettings renderOptions(const RunArgs& a, const open::Scenario& scenario) {
  render::RenderSettings r = render::renderSettings(scenario);
  render::RenderOptions& o = r.look;
  try {
    if (a.camera) o.camera = render::CameraSpec::parse(*a.camera);
    if (a.overlay) {
      render::RenderOptions fresh;
      fresh.parseOverlays(*a.overlay);  // the command line's list replaces the scenario's
      o.dataline = fresh.dataline, o.ids = fresh.ids, o.legend = fresh.legend;
      o.rays = fresh.rays, o.forces = fresh.forces, o.trail = fresh.trail;
    }
    if (a.msaa) o.setMsaa(*a.msaa);
  } catch (const std::invalid_argument& e) {
    throw open::DocumentError("--camera/--overlay/--msaa", e.what());
  }
  if (a.legend) o.legend = true;
  if (a.shadows) {
    if (*a.shadows != "on" && *a.shadows != "off") throw open::DocumentError("--shadows " + *a.shadows, "expected on or off");
    o.shadows = *a.shadows == "on";
  }
  if (a.every) r.every = *a.every;
  if (a.size) {
    int w = 0, h = 0;
    char x = 0;
    std::stringstream ss(*a.size);
    if (!(ss >> w >> x >> h) || x != 'x' || !ss.eof() || w < 16 || h < 16 || w > 8192 || h > 8192)
      throw open::DocumentError("--size " + *a.size, "expected WxH between 16x16 and 8192x8192, e.g. 640x480");
    o.width = w;
    o.height = h;
  }
  return r;
}

void writePlacements(std::ostream& out, const core::EventLog& log) {
  out << kPlacementsHeader << '\n';
  for (const core::Event& e : log.events())
    if (e.kind == "attach") out << e.frame << ',' << e.agent << ',' << e.entity << ',' << e.cellX << ',' << e.cellY << '\n';
}

int run(CliContext& ctx, const RunArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (a.seed) sets.push_back("run.seed=" + std::to_string(*a.seed));
  if (a.framesMax) sets.push_back("run.frames-max=" + std::to_string(*a.framesMax));
  if (a.threads) sets.push_back("run.threads=" + std::to_string(*a.threads));
  open::Scenario scenario = open::loadScenario(ctx.reader(), a.scenario, sets);
  std::optional<render::RenderOptions> look;
  std::uint64_t every = 1;
  if (a.rendering()) {  // bad options fail before the run
    const render::RenderSettings r = renderOptions(a, scenario);
    look = r.look;
    every = r.every;
  }
  // A checkpoint to start from: schema-checked, of this VES, of this very scenario.
  std::optional<open::Element> restoreFrom;
  if (!a.restore.empty()) {
    restoreFrom = ctx.reader().readFile(a.restore, "checkpoint");
    try {
      // Threads change nothing in a run, so they may differ.
      open::Scenario saved = open::Scenario::fromElement(plugin::checkpointScenario(*restoreFrom)), now = scenario;
      saved.run.threads = now.run.threads = 0;
      if (!(saved == now))
        throw std::runtime_error("it was made from another scenario (or other --set values) than " + a.scenario);
    } catch (const std::runtime_error& e) {
      throw open::DocumentError(a.restore, e.what());
    }
  }
  std::optional<CheckpointFolder> checkpoints;
  if (a.checkpointEvery > 0 || !a.checkpointDir.empty()) {
    if (a.checkpointEvery == 0 || a.checkpointDir.empty())
      throw open::DocumentError("--checkpoint-every/--checkpoint", "give both: how often (frames) and the folder");
  }
  plugin::Simulation sim(scenario, ctx.registry());
  if (restoreFrom) {
    try {
      plugin::restoreCheckpoint(sim, *restoreFrom);
    } catch (const std::runtime_error& e) {
      throw open::DocumentError(a.restore, e.what());
    }
  }
  if (a.checkpointEvery > 0) {
    if (std::string why = plugin::checkpointProblem(sim); !why.empty()) throw open::DocumentError("--checkpoint-every", why);
    checkpoints.emplace(a.checkpointDir);
  }
  if (look && look->camera.kind == render::CameraSpec::Kind::follow &&
      look->camera.agent >= static_cast<int>(sim.agents().size()))
    throw open::DocumentError("--camera " + a.camera.value_or("(the scenario's)"), "there are only " + std::to_string(sim.agents().size()) + " agents");

  // Every output is checked before the run, so a mistake costs no simulation.
  const open::OutputRules rules{a.overwrite, false};
  std::optional<open::OutputStream> placements, trace;
  std::optional<open::OutputTarget> snapshot, record;
  if (!a.placements.empty()) placements.emplace("--placements", a.placements, open::firstLineIs(kPlacementsHeader), rules);
  if (!a.trace.empty()) trace.emplace("--trace", a.trace, open::firstLineIs(kTraceHeader), rules);
  if (!a.snapshot.empty()) snapshot.emplace("--snapshot", a.snapshot, ownPng(), rules);
  if (!a.record.empty()) record.emplace("--record", a.record, ownVideo(), open::OutputRules{a.overwrite, true});
  std::optional<FrameFolder> frames;
  if (!a.framesDir.empty()) frames.emplace(a.framesDir, a.overwrite);
  plugin::RunOptions opt;
  opt.framesMax = scenario.run.framesMax;
  if (trace) {
    trace->stream() << kTraceHeader << '\n' << std::setprecision(9);
    opt.afterFrame = [&trace, every = a.traceEvery](const plugin::Simulation& s) {
      if (s.frame() % every) return;
      for (const plugin::Agent& ag : s.agents()) {
        core::Vec2 p = ag.position(s.world());
        trace->stream() << s.frame() << ',' << ag.index() << ',' << p.x << ',' << p.y << ',' << ag.mode << ','
                        << (s.worldPlugin().agentHolding(ag.index()) ? 1 : 0) << '\n';
      }
    };
  }
  if (checkpoints) {
    auto before = opt.afterFrame;
    const open::Element tree = scenario.toElement();
    opt.afterFrame = [&, before, tree](const plugin::Simulation& s) {
      if (before) before(s);
      if (s.frame() % a.checkpointEvery == 0) checkpoints->write(s.frame(), plugin::saveCheckpoint(s, tree));
    };
  }
  // Rendering only reads the world, so it never changes what happens in it.
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<render::VideoEncoder> video;
  if (look) {
    renderer = std::make_unique<render::Renderer>(*look);
    if (record) video = std::make_unique<render::VideoEncoder>(record->writePath(), look->width, look->height, a.fps);
    auto before = opt.afterFrame;
    opt.afterFrame = [&, before](const plugin::Simulation& s) {
      if (before) before(s);
      if (s.frame() % every != 0 || (!video && !frames)) return;
      const render::Image& img = renderer->render(s);
      if (video) {
        try {
          video->add(img);
        } catch (const std::runtime_error& e) {
          throw std::runtime_error(record->where() + ": " + e.what());
        }
      }
      if (frames) frames->write(s.frame(), render::encodePng(img));
    };
  }
  open::Result r = plugin::runToEnd(sim, opt);
  if (renderer) {
    if (snapshot) {
      const std::vector<std::uint8_t> png = render::encodePng(renderer->render(sim));
      open::writeWhole(*snapshot, {reinterpret_cast<const char*>(png.data()), png.size()});
    }
    if (video) {
      try {
        video->finish();
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(record->where() + ": " + e.what());
      }
      record->commit();
    }
    if (frames) frames->commit();
  }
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
  cmd->add_option("--seed", a->seed, "root seed (same as --set run.seed=N)")->check(wholeAtLeast(0));
  cmd->add_option("--set", a->sets, "PATH=VALUE, e.g. agents.count=4 or agents.sensor[block].range=40")->take_all();
  cmd->add_option("--frames-max", a->framesMax, "frame limit (same as --set run.frames-max=N)")->check(wholeAtLeast(1));
  cmd->add_option("--threads", a->threads, "threads for sensing and control (default: every core; same as --set run.threads=N)")
      ->check(wholeBetween(1, 1024));
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->add_option("--placements", a->placements, "write frame,agent,block,cell_x,cell_y CSV");
  cmd->add_option("--trace", a->trace, "write per-frame agent poses and modes (CSV)");
  cmd->add_option("--trace-every", a->traceEvery, "trace every K frames")->check(wholeAtLeast(1));
  cmd->add_option("--checkpoint-every", a->checkpointEvery, "write a checkpoint every N frames (with --checkpoint)")->check(wholeAtLeast(1));
  cmd->add_option("--checkpoint", a->checkpointDir, "folder for checkpoint-FRAME.xml files (new, or holding only checkpoints)");
  cmd->add_option("--restore", a->restore, "start from this checkpoint (of the same scenario and --set values) instead of frame 0");
  cmd->add_option("--snapshot", a->snapshot, "write the final frame as a PNG (off-screen, no display needed)");
  cmd->add_option("--frames", a->framesDir, "write a PNG every K frames into this new or empty folder");
  cmd->add_flag("--overwrite", a->overwrite, "replace output files VES did not write; --frames may name a folder with files in it (only its frame-*.png are replaced)");
  cmd->add_option("--record", a->record, "write an H.264 video (MP4) of every K-th frame");
  cmd->add_option("--every", a->every, "render every K frames for --frames/--record")->check(wholeAtLeast(1));
  cmd->add_option("--fps", a->fps, "frame rate of the video")->check(wholeBetween(1, 240));
  cmd->add_option("--camera", a->camera, "top | perspective[:az=DEG,el=DEG,dist=LEN] | follow[:AGENT] (default: the scenario's <render>, else top)");
  cmd->add_option("--size", a->size, "image size WxH (default 640x480)");
  cmd->add_option("--overlay", a->overlay, "comma list: dataline, ids, legend, rays[:AGENT], forces[:AGENT], trails[:K]");
  cmd->add_option("--msaa", a->msaa, "anti-aliasing samples per pixel: 0, 2, 4 (default) or 8");
  cmd->add_option("--shadows", a->shadows, "on (default) | off: shadows in the 3-D views");
  cmd->add_flag("--legend", a->legend, "draw the legend of behaviour modes and block states");
  cmd->callback([&ctx, &result, a] { result = guarded([&] { return run(ctx, *a); }); });
}

}  // namespace ves::cli
