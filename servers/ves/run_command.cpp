// ves run SCENARIO.xml: one run, headless, to completion or the frame limit.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <cmath>
#include "ves/plugin/measure.h"
#include <algorithm>
#include <optional>
#include <sstream>
#include <cstdio>
#include "ves/open/document_error.h"
#include "ves/open/element_difference.h"

#include "checkpoint_folder.h"
#include "cli_checks.h"
#include "commands.h"
#include "frame_folder.h"
#include "own_outputs.h"
#include "ves/open/scenario_loader.h"
#include "ves/plugin/checkpoint.h"
#include "ves/plugin/run.h"
#include "ves/plugin/simulation.h"
#include "ves/render/picture_format.h"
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
  std::string placements, trace, series;
  std::uint64_t seriesEvery = 1;
  std::string restore, checkpointDir;
  std::uint64_t checkpointEvery = 0;
  std::uint64_t traceEvery = 1;
  std::optional<std::string> traceColumns;  // agent measures, comma-separated; default: the world's
  // rendering
  std::string snapshot, framesDir, record;
  // Given on the command line, these override the scenario's <render>.
  std::optional<std::string> camera, size, overlay, shadows;
  std::optional<std::uint64_t> every;
  std::optional<int> msaa;
  bool legend = false;
  int fps = 30;
  bool overwrite = false;
  bool requireComplete = false;
  bool rendering() const { return !snapshot.empty() || !framesDir.empty() || !record.empty(); }
};

// The agent measures a trace has a column for: those asked for (each one an
// agent measure of this run), else those the world and controllers chose.
std::vector<std::string> traceColumns(const plugin::Simulation& sim, const std::optional<std::string>& asked) {
  std::vector<std::string> names, chosen;
  for (const plugin::MetricSpec& m : plugin::metricSpecs(sim))
    if (m.scope == plugin::MetricSpec::Scope::agent) {
      names.push_back(m.name);
      if (m.trace) chosen.push_back(m.name);
    }
  if (!asked) return chosen;
  std::vector<std::string> out;
  std::stringstream in(*asked);
  for (std::string c; std::getline(in, c, ',');) {
    if (c.empty()) continue;
    if (std::find(names.begin(), names.end(), c) == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      throw open::DocumentError("--trace-columns " + *asked,
                                "'" + c + "' is not an agent measure of this run (it has: " + (list.empty() ? "none" : list) + ")");
    }
    out.push_back(c);
  }
  return out;
}

// The scenario's <render> defaults, then the command line's options.
render::RenderSettings renderOptions(const RunArgs& a, const open::Scenario& scenario) {
  render::RenderSettings r = render::renderSettings(scenario);
  render::RenderOptions& o = r.look;
  try {
    if (a.camera) o.camera = render::CameraSpec::parse(*a.camera);
    if (a.overlay) {
      render::RenderOptions fresh;
      fresh.parseOverlays(*a.overlay);  // the command line's list replaces the scenario's
      o.worldOverlays = fresh.worldOverlays, o.ids = fresh.ids, o.legend = fresh.legend;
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

// A checkpoint holds its scenario with every value it ran with: given alone it
// is continued as it was; given with a scenario (and options), they must be
// the checkpoint's, and the first value that is not is named.
open::Scenario restoredScenario(CliContext& ctx, const RunArgs& a, const open::Element& checkpoint,
                                const std::vector<std::string>& sets) {
  open::Element saved;
  try {
    saved = plugin::checkpointScenario(checkpoint);
  } catch (const std::runtime_error& e) {
    throw open::DocumentError(a.restore, e.what());
  }
  // Threads and the frame limit change nothing in what happens up to a frame.
  auto comparable = [](open::Scenario s) {
    s.run.threads = 0;
    s.run.framesMax = 0;
    return s;
  };
  if (a.scenario.empty()) {
    for (const std::string& set : sets) open::applyAssignment(ctx.reader(), saved, set);
    open::Scenario s = open::Scenario::fromElement(saved);
    s.directory = plugin::checkpointDirectory(checkpoint, std::filesystem::path(a.restore).parent_path());
    if (!(comparable(s) == comparable(open::Scenario::fromElement(plugin::checkpointScenario(checkpoint)))))
      throw open::DocumentError(a.restore, "--set may change only run.threads and run.frames-max of a run restored from a checkpoint");
    return s;
  }
  // Values the command line does not give are the checkpoint's (its seed, say).
  open::Scenario given = open::loadScenario(ctx.reader(), a.scenario, sets);
  const open::Scenario fromCheckpoint = open::Scenario::fromElement(saved);
  auto gives = [&](const std::string& path) {
    return std::any_of(sets.begin(), sets.end(), [&](const std::string& s) { return s.starts_with(path + "="); });
  };
  if (!gives("run.seed")) given.run.seed = fromCheckpoint.run.seed;
  if (!gives("run.frames-max")) given.run.framesMax = fromCheckpoint.run.framesMax;
  if (!(comparable(given) == comparable(fromCheckpoint))) {
    const auto d = open::firstDifference(comparable(fromCheckpoint).toElement(), comparable(given).toElement());
    throw open::DocumentError(a.restore, "it was made from another scenario than " + a.scenario +
                                             (d ? " with these options: " + d->path + " is " + d->left + " in the checkpoint, " +
                                                      d->right + " here (leave out the scenario to continue the checkpoint as it was)"
                                                : ""));
  }
  return given;
}

// Two outputs (or an output and an input) given one path would lose one.
void refuseSharedOutputs(const std::vector<std::pair<std::string, std::string>>& named) {
  std::vector<std::pair<std::string, std::filesystem::path>> seen;
  for (const auto& [option, file] : named) {
    if (file.empty()) continue;
    std::error_code ec;
    std::filesystem::path real = std::filesystem::weakly_canonical(std::filesystem::absolute(file), ec);
    if (ec) real = std::filesystem::absolute(file).lexically_normal();
    for (const auto& [other, path] : seen)
      if (path == real) throw open::DocumentError(option + " " + file, "is also " + other + "'s file; give each its own");
    seen.emplace_back(option, real);
  }
}

// --restore's checkpoint, schema-checked; a damaged one (or one of another
// VES) is refused before any script of it is read.
std::optional<open::Element> checkpointToRestore(CliContext& ctx, const RunArgs& a) {
  if (a.restore.empty()) return std::nullopt;
  open::Element doc = ctx.reader().readFile(a.restore, "checkpoint");
  try {
    plugin::checkCheckpoint(doc);
  } catch (const std::runtime_error& e) {
    throw open::DocumentError(a.restore, e.what());
  }
  return doc;
}

int run(CliContext& ctx, const RunArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (a.seed) sets.push_back("run.seed=" + std::to_string(*a.seed));
  if (a.framesMax) sets.push_back("run.frames-max=" + std::to_string(*a.framesMax));
  if (a.threads) sets.push_back("run.threads=" + std::to_string(*a.threads));
  if (a.scenario.empty() && a.restore.empty())
    throw open::DocumentError("ves run", "give a scenario document, or --restore CHECKPOINT to continue a saved run");
  refuseSharedOutputs({{"--placements", a.placements}, {"--trace", a.trace}, {"--series", a.series}, {"--snapshot", a.snapshot},
                       {"--record", a.record}, {"--frames", a.framesDir}, {"--checkpoint", a.checkpointDir}, {"--restore", a.restore},
                       {"scenario", a.scenario}});
  // A checkpoint to start from: schema-checked, of this VES, of this very scenario.
  const std::optional<open::Element> restoreFrom = checkpointToRestore(ctx, a);
  open::Scenario scenario = restoreFrom ? restoredScenario(ctx, a, *restoreFrom, sets) : open::loadScenario(ctx.reader(), a.scenario, sets);
  std::optional<render::RenderOptions> look;
  std::uint64_t every = 1;
  if (a.rendering()) {  // bad options fail before the run
    const render::RenderSettings r = renderOptions(a, scenario);
    look = r.look;
    every = r.every;
  }
  std::optional<CheckpointFolder> checkpoints;
  if (a.checkpointEvery > 0 || !a.checkpointDir.empty()) {
    if (a.checkpointEvery == 0 || a.checkpointDir.empty())
      throw open::DocumentError("--checkpoint-every/--checkpoint", "give both: how often (frames) and the folder");
  }
  // The user's own run reads scripts wherever its scenario names them; a
  // restored one only those it was saved with, unchanged.
  plugin::ScriptPolicy scripts = plugin::ScriptPolicy::anywhere();
  if (restoreFrom) scripts.only(plugin::checkpointScripts(*restoreFrom));
  plugin::Simulation sim(scenario, ctx.registry(), scripts);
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
  if (look) try {
      look->checkWorldOverlays(sim.worldPlugin(), scenario.world.plugin);
    } catch (const std::invalid_argument& e) {
      // Named where it was asked for: the command line, or the scenario's <render>.
      if (a.overlay || !scenario.render) throw open::DocumentError("--overlay " + a.overlay.value_or(""), e.what());
      const open::Element& r = *scenario.render;
      throw open::DocumentError(r.source, r.line, r.column, std::string("<render overlays>: ") + e.what());
    }
  if (look && look->camera.kind == render::CameraSpec::Kind::follow &&
      look->camera.agent >= static_cast<int>(sim.agents().size()))
    throw open::DocumentError("--camera " + a.camera.value_or("(the scenario's)"), "there are only " + std::to_string(sim.agents().size()) + " agents");

  // Every output is checked before the run, so a mistake costs no simulation.
  const open::OutputRules rules{a.overwrite, false};
  // A series VES wrote has exactly the header this run writes.
  std::string seriesHeader = "frame";
  if (!a.series.empty())
    for (const plugin::MetricSpec& m : plugin::metricSpecs(sim)) seriesHeader += "," + m.name;
  std::optional<open::OutputStream> placements, trace, series;
  std::optional<open::OutputTarget> snapshot, record;
  if (!a.placements.empty()) placements.emplace("--placements", a.placements, open::firstLineIs(kPlacementsHeader), rules);
  if (!a.trace.empty()) trace.emplace("--trace", a.trace, ownTrace(), rules);
  if (!a.series.empty()) series.emplace("--series", a.series, open::firstLineIs(seriesHeader), rules);
  if (!a.snapshot.empty()) snapshot.emplace("--snapshot", a.snapshot, ownPicture(), rules);
  if (!a.record.empty()) record.emplace("--record", a.record, ownVideo(), open::OutputRules{a.overwrite, true});
  // The extension decides the encoding; one VES does not write is refused now.
  auto formatOf = [](const std::string& option, const std::string& file, auto choose) {
    try {
      return choose(file);
    } catch (const std::invalid_argument& e) {
      throw open::DocumentError(option + " " + file, e.what());
    }
  };
  // A FIFO or a device (/dev/stdout) has no extension: it gets a PNG.
  const render::PictureFormat snapshotFormat =
      a.snapshot.empty() || (snapshot->inPlace() && std::filesystem::path(a.snapshot).extension().empty())
          ? render::PictureFormat::png
          : formatOf("--snapshot", a.snapshot, render::pictureFormatFor);
  const render::VideoFormat videoFormat =
      a.record.empty() ? render::VideoFormat{} : formatOf("--record", a.record, render::videoFormatFor);
  std::optional<FrameFolder> frames;
  if (!a.framesDir.empty()) frames.emplace(a.framesDir, a.overwrite);
  plugin::RunOptions opt;
  opt.framesMax = scenario.run.framesMax;
  if (trace) {
    const std::vector<std::string> columns = traceColumns(sim, a.traceColumns);
    trace->stream() << kTraceStart;
    for (const std::string& c : columns) trace->stream() << ',' << c;
    trace->stream() << ",heading\n" << std::setprecision(9);
    opt.afterFrame = [&trace, every = a.traceEvery, columns](const plugin::Simulation& s) {
      if (s.frame() % every) return;
      std::vector<const open::MetricResult*> values;
      const std::vector<open::MetricResult> measured = columns.empty() ? std::vector<open::MetricResult>{} : plugin::measure(s);
      for (const std::string& c : columns)
        for (const open::MetricResult& m : measured)
          if (m.name == c) values.push_back(&m);
      for (const plugin::Agent& ag : s.agents()) {
        core::Vec2 p = ag.position(s.world());
        trace->stream() << s.frame() << ',' << ag.index() << ',' << p.x << ',' << p.y << ',' << ag.mode;
        for (const open::MetricResult* m : values) {
          trace->stream() << ',';
          const auto& v = m->agents[static_cast<std::size_t>(ag.index())];
          if (v) trace->stream() << *v;
        }
        trace->stream() << ',' << ag.heading(s.world()) << '\n';
      }
    };
  }
  if (series) {
    // Every measure's run value a frame, as ARGoS's loop functions write
    // their figures (an agent measure: its run value, combined over agents).
    series->stream() << seriesHeader << '\n' << std::setprecision(12);
    auto before = opt.afterFrame;
    opt.afterFrame = [&series, before, every = a.seriesEvery](const plugin::Simulation& s) {
      if (before) before(s);
      if (s.frame() % every) return;
      series->stream() << s.frame();
      for (const open::MetricResult& m : plugin::measure(s)) {
        series->stream() << ',';
        if (m.value) series->stream() << *m.value;
      }
      series->stream() << '\n';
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
    if (record) video = std::make_unique<render::VideoEncoder>(record->writePath(), look->width, look->height, a.fps, videoFormat);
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
      const std::vector<std::uint8_t> picture = render::encodePicture(renderer->render(sim), snapshotFormat);
      open::writeWhole(*snapshot, {reinterpret_cast<const char*>(picture.data()), picture.size()});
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
  if (series) series->commit();

  const double fps = r.wallSeconds > 0 ? static_cast<double>(r.frames) / r.wallSeconds : 0;
  const std::string progress = sim.worldPlugin().progressText();
  if (a.json) {
    nlohmann::json j;
    j["scenario"] = r.scenario;
    j["seed"] = r.seed;
    j["frames"] = r.frames;
    j["completed"] = r.completed;
    j["agents"] = sim.agents().size();
    // Each declared measure under "metrics" (and, where no other key has its
    // name, at the top level too); agent measures also by group and by agent.
    nlohmann::json metrics = nlohmann::json::object(), perAgent = nlohmann::json::object();
    auto value = [](const std::optional<double>& v) {
      if (!v) return nlohmann::json(nullptr);
      // A count reads as one: 24, not 24.0.
      if (std::floor(*v) == *v && std::fabs(*v) < 9e15) return nlohmann::json(static_cast<std::int64_t>(*v));
      return nlohmann::json(*v);
    };
    for (const open::MetricResult& m : r.metrics) {
      metrics[m.name] = value(m.value);

      if (!m.agents.empty()) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& v : m.agents) list.push_back(value(v));
        perAgent[m.name] = list;
      }
    }
    nlohmann::json groups = nlohmann::json::array();
    for (std::size_t g = 0; g < r.groups.size(); ++g) {
      nlohmann::json gm = nlohmann::json::object();
      for (const open::MetricResult& m : r.metrics)
        if (g < m.groups.size()) gm[m.name] = value(m.groups[g]);
      groups.push_back({{"name", r.groups[g].name}, {"agents", r.groups[g].agents}, {"metrics", gm}});
    }
    j["groups"] = groups;
    j["metrics"] = metrics;
    j["metrics_per_agent"] = perAgent;
    j["stuck_agents"] = r.stuckAgents;
    j["wall_seconds"] = r.wallSeconds;
    j["frames_per_second"] = fps;
    j["simulated_seconds"] = static_cast<double>(r.frames) * scenario.run.timestep;
    if (!r.completed) j["reason"] = r.reason;
    for (const open::MetricResult& m : r.metrics)
      if (!j.contains(m.name)) j[m.name] = value(m.value);
    std::cout << j.dump() << "\n";
  } else {
    std::cout << r.scenario << " seed " << r.seed << ": " << (r.completed ? "completed" : "not completed") << " in "
              << r.frames << " frames (" << std::fixed << std::setprecision(1)
              << static_cast<double>(r.frames) * scenario.run.timestep << " s simulated), "
              << (progress.empty() ? "" : progress + " by ") << sim.agents().size() << " agents; " << std::setprecision(3)
              << r.wallSeconds << " s wall, " << std::setprecision(0) << fps << " frames/s\n";
    if (!r.completed)
      std::cout << "reason: " << r.reason << (a.requireComplete ? " (--require-complete: exit 1)" : "") << "\n";
    if (r.stuckAgents) std::cout << "stuck agents at the end (asked to move over the last 600 frames, but covered less than a tenth of that path): " << r.stuckAgents << "\n";
  }
  // The run did what was asked once it reached its end, complete or not; a
  // script that needs completion says so.
  return r.completed || !a.requireComplete ? kOk : kFailure;
}

}  // namespace

void addRunCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run a scenario headless to completion or the frame limit");
  cmd->add_option("scenario", a->scenario, "scenario document (may be left out with --restore: the checkpoint's own)");
  cmd->add_option("--seed", a->seed, "root seed (same as --set run.seed=N)")->check(wholeAtLeast(0));
  cmd->add_option("--set", a->sets, "PATH=VALUE, e.g. agents.count=4 or agents.sensor[block].range=40")->take_all();
  cmd->add_option("--frames-max", a->framesMax, "frame limit (same as --set run.frames-max=N)")->check(wholeAtLeast(1));
  cmd->add_option("--threads", a->threads, "threads for sensing and control (default: every core; same as --set run.threads=N)")
      ->check(wholeBetween(1, 1024));
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->add_flag("--require-complete", a->requireComplete, "exit 1 when the run ends without completing (default: exit 0 once the run has ended)");
  cmd->add_option("--placements", a->placements, "write frame,agent,block,cell_x,cell_y CSV");
  cmd->add_option("--trace", a->trace, "write per-frame agent positions, modes, measures and headings (CSV: frame,agent,x,y,mode,MEASURES...,heading; heading in rad from +x)");
  cmd->add_option("--trace-every", a->traceEvery, "trace every K frames")->check(wholeAtLeast(1));
  cmd->add_option("--series", a->series, "write every measure's run value each frame (CSV: frame,MEASURES...; e.g. food_collected, energy)");
  cmd->add_option("--series-every", a->seriesEvery, "write the series every K frames")->check(wholeAtLeast(1));
  cmd->add_option("--trace-columns", a->traceColumns,
                  "agent measures to trace, comma-separated (default: the world's, e.g. holding; '' for none)");
  cmd->add_option("--checkpoint-every", a->checkpointEvery, "write a checkpoint every N frames (with --checkpoint)")->check(wholeAtLeast(1));
  cmd->add_option("--checkpoint", a->checkpointDir, "folder for checkpoint-FRAME.xml files (new, or holding only checkpoints)");
  cmd->add_option("--restore", a->restore, "start from this checkpoint instead of frame 0; alone it continues the saved run, with a scenario its values must match");
  cmd->add_option("--snapshot", a->snapshot, "write the final frame as a picture: .png, .jpg or .jpeg (off-screen, no display needed)");
  cmd->add_option("--frames", a->framesDir, "write a PNG every K frames into this new or empty folder");
  cmd->add_flag("--overwrite", a->overwrite, "replace output files VES did not write; --frames may name a folder with files in it (only its frame-*.png are replaced)");
  cmd->add_option("--record", a->record, "write a film of every K-th frame: .mp4, .mov, .mkv, .avi (H.264) or .webm (VP9)");
  cmd->add_option("--every", a->every, "render every K frames for --frames/--record")->check(wholeAtLeast(1));
  cmd->add_option("--fps", a->fps, "frame rate of the video")->check(wholeBetween(1, 240));
  cmd->add_option("--camera", a->camera, "top | perspective[:az=DEG,el=DEG,dist=LEN] | follow[:AGENT] (default: the scenario's <render>, else top)");
  cmd->add_option("--size", a->size, "image size WxH (default 640x480)");
  cmd->add_option("--overlay", a->overlay, "comma list: ids, legend, rays[:AGENT], forces[:AGENT], trails[:K], and the world's own (ves plugins WORLD lists them)");
  cmd->add_option("--msaa", a->msaa, "anti-aliasing samples per pixel: 0, 2, 4 (default) or 8");
  cmd->add_option("--shadows", a->shadows, "on (default) | off: shadows in the 3-D views");
  cmd->add_flag("--legend", a->legend, "draw the legend of behaviour modes and block states");
  cmd->callback([&ctx, &result, a] { result = guarded([&] { return run(ctx, *a); }); });
}

}  // namespace ves::cli
