// ves bench rays | frames: performance figures, printed (never asserted).
//   rays   — ns per ray: the core's grid against Bullet's rayTest, same rays
//   frames — frames per second of the thesis case at several agent counts
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <unistd.h>

#include "cli_checks.h"
#include "commands.h"
#include "ves/open/install_layout.h"
#include "ves/open/scenario_loader.h"
#include "ves/plugin/simulation.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/checkpoint.h"
#include "ves/render/eye_view.h"
#include "ves/render/renderer.h"
#include "ves/render/video_encoder.h"

namespace ves::cli {
namespace {

using Clock = std::chrono::steady_clock;

std::string defaultScenario() { return (open::shareDir() / "scenarios" / "thesis-testcase.xml").string(); }

int benchRays(CliContext& ctx, const std::string& file, int rays, double range) {
  open::Scenario s = open::loadScenario(ctx.reader(), file, {"agents.count=24", "blocks.count=24"});
  plugin::Simulation sim(s, ctx.registry());
  for (int i = 0; i < 120; ++i) sim.step();  // let things move off their placements
  core::World& w = sim.world();
  core::Rng rng(12345);
  struct Ray { core::Vec2 o, d; core::EntityId self; };
  std::vector<Ray> set;
  for (int i = 0; i < rays; ++i) {
    const plugin::Agent& a = sim.agents()[rng.below(sim.agents().size())];
    set.push_back({a.position(w), core::fromAngle(rng.uniform(0, 2 * std::numbers::pi)), a.body()});
  }
  // Bullet's ray starts at the agent's centre, inside the agent; start both
  // just outside it so they see the same world.
  for (Ray& r : set) r.o = r.o + r.d * 0.75;
  // Bullet as its users set it up: the same boxes in a world with the default
  // broadphase, the dynamic AABB tree, whose rayTest walks the tree (its ray
  // accelerator) instead of testing every object.
  core::Physics bullet(w.timestep(), w.entities().size() + 1, core::Broadphase::dynamicTree);
  std::vector<core::EntityId> entityOf;
  for (core::EntityId id = 0; id < w.entities().size(); ++id) {
    const core::Entity& e = w.entities()[id];
    if (!e.inGrid) continue;
    core::BoxBody b;
    b.x = e.box.x, b.y = e.box.y, b.yaw = e.box.yaw, b.hx = e.box.hx, b.hy = e.box.hy;
    b.z = (e.box.z0 + e.box.z1) / 2, b.hz = (e.box.z1 - e.box.z0) / 2, b.round = e.box.round;
    const int body = bullet.addBox(b);
    if (entityOf.size() <= static_cast<std::size_t>(body)) entityOf.resize(static_cast<std::size_t>(body) + 1, core::kNoEntity);
    entityOf[static_cast<std::size_t>(body)] = id;
  }
  double sink = 0;
  int agree = 0;
  double worst = 0;
  auto t0 = Clock::now();
  for (const Ray& r : set) sink += w.cast(r.o, r.d, range, 0.5).distance;
  auto t1 = Clock::now();
  for (const Ray& r : set) sink += bullet.rayTest(r.o.x, r.o.y, 0.5, r.d.x, r.d.y, range).distance;
  auto t2 = Clock::now();
  for (const Ray& r : set) {
    auto g = w.cast(r.o, r.d, range, 0.5);
    auto b = bullet.rayTest(r.o.x, r.o.y, 0.5, r.d.x, r.d.y, range);
    const core::EntityId be = b.body >= 0 ? entityOf[static_cast<std::size_t>(b.body)] : core::kNoEntity;
    if (g.entity != be) continue;
    ++agree;
    if (g) worst = std::max(worst, std::fabs(g.distance - b.distance));
  }
  const double grid = std::chrono::duration<double, std::nano>(t1 - t0).count() / rays;
  const double bulletNs = std::chrono::duration<double, std::nano>(t2 - t1).count() / rays;
  std::cout << std::fixed << std::setprecision(1) << "rays: " << rays << " random rays of " << range
            << " ft from 24 agents among 24 blocks, 51 x 51 ft arena\n"
            << "  grid   " << grid << " ns/ray (VES's ray grid)\n  bullet " << bulletNs
            << " ns/ray (btCollisionWorld::rayTest, closest hit, in a btDbvtBroadphase world: Bullet's default\n"
            << "         broadphase with its ray accelerator on, as a Bullet user would have it)\n"
            << "  speedup " << std::setprecision(1) << bulletNs / grid << "x; same first hit on " << agree << "/" << rays
            << ", largest distance difference " << std::setprecision(4) << worst
            << " ft (Bullet's convex ray cast is approximate)\n";
  static volatile double keep;  // the timed loops' results must not be optimised away
  keep = sink;
  static_cast<void>(keep);
  return kOk;
}

int benchFrames(CliContext& ctx, const std::string& file, const std::vector<int>& counts, std::uint64_t frames,
                int repetitions) {
  std::cout << "frames: thesis case, one core, no rendering, " << frames << " frames per count, median of "
            << repetitions << " repetitions (best in brackets; this machine's timing is noisy)\n";
  for (int n : counts) {
    open::Scenario s = open::loadScenario(ctx.reader(), file, {"agents.count=" + std::to_string(n)});
    std::vector<double> rates;
    for (int rep = 0; rep < repetitions; ++rep) {
      std::uint64_t done = 0, seed = 1;
      double seconds = 0;
      while (done < frames) {
        s.run.seed = seed++;
        plugin::Simulation sim(s, ctx.registry());
        auto t0 = Clock::now();
        while (!sim.completed() && done < frames) {
          sim.step();
          ++done;
        }
        seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      }
      rates.push_back(static_cast<double>(done) / seconds);
    }
    std::sort(rates.begin(), rates.end());
    const double median = rates[rates.size() / 2];
    std::cout << "  " << std::setw(2) << n << " agents: " << std::fixed << std::setprecision(0) << median
              << " frames/s [" << rates.back() << "] (" << std::setprecision(1) << median / 60.0 << "x real time)\n";
  }
  return kOk;
}

// The thesis scene with 24 agents at work; only rendering (and encoding) is
// timed. Each picture redraws only what changed since the last, so each case
// also says how much that was, and what redrawing every picture whole gives
// (a camera that moves every frame does that), and with shadows how much of
// the shadow map was redrawn (a following camera redraws its pictures whole,
// its shadow map only where things moved).
int benchRender(CliContext& ctx, const std::string& file, int frames) {
  open::Scenario s = open::loadScenario(ctx.reader(), file, {"agents.count=24"});
  std::cout << "render: thesis scene, 24 agents, llvmpipe via OSMesa, " << frames << " frames each\n";
  struct Figures {
    double perSecond, redrawn, shadowMap;
  };
  auto measure = [&](int w, int h, bool record, const char* camera, int msaa, bool shadows, bool incremental) {
    plugin::Simulation sim(s, ctx.registry());
    render::RenderOptions o;
    o.width = w;
    o.height = h;
    o.camera = render::CameraSpec::parse(camera);
    o.msaa = msaa;
    o.shadows = shadows;
    o.incremental = incremental;
    render::Renderer r(o);
    r.render(sim);  // the first frame compiles shaders; not counted
    std::unique_ptr<render::VideoEncoder> video;
    const std::filesystem::path out = std::filesystem::temp_directory_path() / ("ves-bench-" + std::to_string(::getpid()) + ".mp4");
    if (record) video = std::make_unique<render::VideoEncoder>(out, w, h, 60);
    double seconds = 0, redrawn = 0, shadowMap = 0;
    for (int i = 0; i < frames; ++i) {
      if (!sim.completed()) sim.step();
      auto t0 = Clock::now();
      const render::Image& img = r.render(sim);
      if (video) video->add(img);
      seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      redrawn += r.redrawnShare();
      shadowMap += r.shadowMapRedrawnShare();
    }
    if (video) {
      auto t0 = Clock::now();
      video->finish();  // the encoder's backlog counts too
      seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      std::filesystem::remove(out);
    }
    return Figures{frames / seconds, redrawn / frames, shadowMap / frames};
  };
  struct Case {
    const char* what;
    int w, h;
    bool record;
    const char* camera;
    int msaa;
    bool shadows;
  };
  const Case cases[] = {
      {"top          640x480, no anti-aliasing      ", 640, 480, false, "top", 0, false},
      {"top          640x480, 4x anti-aliasing      ", 640, 480, false, "top", 4, false},
      {"perspective  640x480, no AA, no shadows     ", 640, 480, false, "perspective", 0, false},
      {"perspective  640x480, 4x AA and shadows     ", 640, 480, false, "perspective", 4, true},
      {"follow:0     640x480, 4x AA and shadows     ", 640, 480, false, "follow:0", 4, true},
      {"top         1280x720, 4x anti-aliasing      ", 1280, 720, false, "top", 4, false},
      {"recording    640x480, top, 4x AA, H.264     ", 640, 480, true, "top", 4, false},
  };
  for (const Case& c : cases) {
    const Figures changed = measure(c.w, c.h, c.record, c.camera, c.msaa, c.shadows, true);
    const Figures whole = measure(c.w, c.h, c.record, c.camera, c.msaa, c.shadows, false);
    std::cout << "  " << c.what << std::fixed << std::setprecision(0) << changed.perSecond << " frames/s  (redrawing "
              << 100 * changed.redrawn << " % of each; whole pictures " << whole.perSecond << " frames/s";
    if (c.shadows) std::cout << "; " << 100 * changed.shadowMap << " % of the shadow map";
    std::cout << ")\n";
  }
  // The camera sensor's pictures: each agent's own view in turn, 64 x 48,
  // 60 degrees, things in flat id colours read back (what the sensor does,
  // less its blob count).
  {
    plugin::Simulation sim(s, ctx.registry());
    for (int i = 0; i < 600; ++i) sim.step();
    render::EyeView eye(64, 48, 60, 70);
    const int views = frames * 20;
    double seconds = 0;
    for (int i = 0; i < views; ++i) {
      const plugin::Agent& a = sim.agents()[static_cast<std::size_t>(i) % sim.agents().size()];
      const core::Vec2 p = a.position(sim.world());
      const render::EyePose pose{p.x, p.y, 0.5, i * 0.7, -0.09};
      auto t0 = Clock::now();
      eye.render(sim.world(), pose, a.body());
      seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      if (i % 24 == 23 && !sim.completed()) sim.step();
    }
    std::cout << "  camera sensor 64x48 agent views (flat colours) " << std::fixed << std::setprecision(0) << views / seconds
              << " views/s\n";
  }
  return kOk;
}

// Save and restore of the thesis world (24 agents, after 1,000 frames): the
// document written to text and read back with schema validation, the world
// built from its scenario and given the state. Medians of 20.
int benchCheckpoint(CliContext& ctx, const std::string& file) {
  open::Scenario s = open::loadScenario(ctx.reader(), file, {"agents.count=24"});
  plugin::Simulation sim(s, ctx.registry());
  for (int i = 0; i < 1000; ++i) sim.step();
  const open::Element tree = s.toElement();
  std::vector<double> saves, restores;
  std::string text;
  for (int rep = 0; rep < 20; ++rep) {
    auto t0 = Clock::now();
    text = open::toXml(plugin::saveCheckpoint(sim, tree));
    saves.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    restores.push_back(restoreMs(ctx, text, s.directory));
  }
  std::sort(saves.begin(), saves.end());
  std::sort(restores.begin(), restores.end());
  std::cout << "checkpoint: thesis world, 24 agents, frame 1000, " << text.size() / 1024 << " KiB document; medians of 20\n"
            << std::fixed << std::setprecision(1) << "  save (state to XML text):                       " << saves[10] << " ms\n"
            << "  restore (parse + validate, build, load state):  " << restores[10] << " ms\n";
  return kOk;
}

}  // namespace

double restoreMs(CliContext& ctx, const std::string& text, const std::filesystem::path& directory) {
  const auto t0 = Clock::now();
  const open::Element doc = ctx.reader().readString(text, "checkpoint", "checkpoint");
  open::Scenario again = open::Scenario::fromElement(plugin::checkpointScenario(doc));
  again.directory = directory;
  plugin::Simulation back(again, ctx.registry());
  plugin::restoreCheckpoint(back, doc);
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void addBenchCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto* cmd = app.add_subcommand("bench", "Print performance figures (build Release to measure)");
  cmd->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto* rays = cmd->add_subcommand("rays", "ns per ray: grid vs Bullet rayTest");
  auto n = std::make_shared<int>(200000);
  auto range = std::make_shared<double>(72.12);
  rays->add_option("--scenario", *file, "scenario (default: thesis-testcase)");
  rays->add_option("--rays", *n, "rays to cast")->check(wholeAtLeast(1));
  rays->add_option("--range", *range, "ray length, ft")->check(realAtLeast(0));
  rays->callback([&ctx, &result, file, n, range] {
    result = guarded([&] { return benchRays(ctx, file->empty() ? defaultScenario() : *file, *n, *range); });
  });
  auto* fr = cmd->add_subcommand("frames", "frames per second of the thesis case");
  auto counts = std::make_shared<std::vector<int>>(std::vector<int>{1, 12, 24});
  auto frames = std::make_shared<std::uint64_t>(20000);
  fr->add_option("--scenario", *file, "scenario (default: thesis-testcase)");
  fr->add_option("--agents", *counts, "agent counts")->delimiter(',')->check(wholeBetween(1, 100000));
  fr->add_option("--frames", *frames, "frames per agent count")->check(wholeAtLeast(1));
  auto reps = std::make_shared<int>(3);
  fr->add_option("--repetitions", *reps, "measurements per count; the median is reported")->check(wholeBetween(1, 100));
  addBenchCtl(*cmd, result);
  addBenchSoak(*cmd, ctx, result);
  addBenchScale(*cmd, ctx, result);
  addBenchCosts(*cmd, ctx, result);
  auto* ck = cmd->add_subcommand("checkpoint", "milliseconds to save and to restore the thesis world");
  ck->add_option("--scenario", *file, "scenario (default: thesis-testcase)");
  ck->callback([&ctx, &result, file] {
    result = guarded([&] { return benchCheckpoint(ctx, file->empty() ? defaultScenario() : *file); });
  });
  auto* rd = cmd->add_subcommand("render", "rendered and recorded frames per second");
  auto rframes = std::make_shared<int>(300);
  rd->add_option("--scenario", *file, "scenario (default: thesis-testcase)");
  rd->add_option("--frames", *rframes, "frames per measurement")->check(wholeAtLeast(1));
  rd->callback([&ctx, &result, file, rframes] {
    result = guarded([&] { return benchRender(ctx, file->empty() ? defaultScenario() : *file, *rframes); });
  });
  fr->callback([&ctx, &result, file, counts, frames, reps] {
    result = guarded([&] { return benchFrames(ctx, file->empty() ? defaultScenario() : *file, *counts, *frames, *reps); });
  });
}

}  // namespace ves::cli
