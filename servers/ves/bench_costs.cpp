// ves bench costs: what a frame costs as a scenario asks for more of what
// used to cost quadratically (Hardening III, point 12). Each case is
// measured at n and 2n in the foraging world, on one thread, and says
// whether the cost grew linearly (2x the robots or items in at most 2.5x
// the time):
//   rab         range-and-bearing with range 1e6 and 1,024-byte messages
//   rab-python  the same messages read by a Python group controller
//   lights      many lights, 100 robots
//   items       many food items: a frame, the picture's shapes, a checkpoint
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli_checks.h"
#include "commands.h"
#include "ves/open/install_layout.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/checkpoint.h"
#include "ves/plugin/simulation.h"
#include "ves/plugin/visuals.h"
#include "ves/plugin/world_plugin.h"

namespace ves::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct Foragers {
  int robots = 20;
  double side = 3.9;  // m
  int items = 15;
  int lights = 4;
  std::string controller = R"(<controller plugin="foraging"/>)";
  std::string devices;  // sensors and actuators beside the world's
};

// ARGoS's foraging scenario (xml/scenarios/foraging.xml) grown as asked: the
// nest the west quarter, items over the rest, lights at the west wall,
// robots anywhere.
std::string foragingText(const Foragers& f) {
  const double h = f.side / 2;
  std::ostringstream x;
  x.precision(9);
  x << R"(<scenario name="bench-costs"><run seed="1" timestep="0.1" frames-max="100000" threads="1"/>)"
    << R"(<world plugin="foraging" arena-width=")" << f.side << R"(" arena-depth=")" << f.side << R"("/>)"
    << R"(<nest region=")" << -h << " " << -h << " " << -h / 2 << " " << h << R"("/>)"
    << R"(<food items=")" << f.items << R"(" radius="0.1" region=")" << -h / 2 << " " << -h << " " << h << " " << h << R"("/>)";
  for (int i = 0; i < f.lights; ++i)
    x << R"(<light x=")" << -h << R"(" y=")" << -h + f.side * (i + 0.5) / f.lights << R"(" z="1" intensity="3" colour="yellow"/>)";
  x << R"(<agents count=")" << f.robots << R"(" size="0.170073516" mass="1.6">)" << f.controller << f.devices
    << R"(<place region=")" << -h << " " << -h << " " << h << " " << h << R"("/></agents></scenario>)";
  return x.str();
}

open::Scenario scenarioOf(CliContext& ctx, const Foragers& f) {
  open::Scenario s = open::Scenario::fromElement(ctx.reader().readString(foragingText(f), "bench-costs", "scenario"));
  s.directory = std::filesystem::current_path();
  return s;
}

double ms(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median ms a frame, after a few frames that make Bullet's pairs.
double frameMs(plugin::Simulation& sim, int frames) {
  for (int i = 0; i < 3; ++i) sim.step();
  std::vector<double> each;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    sim.step();
    each.push_back(ms(t0));
  }
  return median(each);
}

void line(const std::string& what, double a, double b, const std::string& unit) {
  const double ratio = b / a;
  std::cout << "  " << std::left << std::setw(60) << what << std::right << std::fixed << std::setprecision(2) << std::setw(10) << a
            << std::setw(10) << b << " " << unit << "   x" << std::setprecision(2) << ratio << (ratio <= 2.5 ? "  linear" : "  NOT LINEAR")
            << "\n";
}

// Ms a frame of f with grow(f, n) and then grow(f, 2n), printed as one line.
template <class Grow>
void atTwoSizes(CliContext& ctx, Foragers f, int n, int frames, Grow grow, const std::string& what, const std::string& of) {
  std::vector<double> t;
  for (int k : {n, 2 * n}) {
    grow(f, k);
    plugin::Simulation sim(scenarioOf(ctx, f), ctx.registry());
    t.push_back(frameMs(sim, frames));
  }
  line(what + ": " + std::to_string(n) + " / " + std::to_string(2 * n) + " " + of, t[0], t[1], "ms/frame");
}

const std::string kWideSensor = R"(<sensor label="rab" plugin="range-and-bearing" range="1e6" max-packets="16" message-size="1024"/>)";

void benchRab(CliContext& ctx, int robots, int frames) {
  Foragers f;
  f.side = 100;
  f.devices = kWideSensor + R"(<actuator label="rab" plugin="range-and-bearing" message-size="1024"/>)";
  atTwoSizes(ctx, f, robots, frames, [](Foragers& g, int k) { g.robots = k; }, "rab, range 1e6, 1,024 bytes", "robots");
}

void benchRabPython(CliContext& ctx, int robots, int frames) {
  Foragers f;
  f.side = 60;
  f.controller = R"(<controller plugin="python" script=")" +
                 (open::shareDir() / "examples/python-controllers/foraging.py").string() + R"("/>)";
  f.devices = kWideSensor;
  atTwoSizes(ctx, f, robots, frames, [](Foragers& g, int k) { g.robots = k; }, "rab read from Python", "robots");
}

void benchLights(CliContext& ctx, int lights, int frames) {
  Foragers f;
  f.robots = 100;
  f.side = 20;
  atTwoSizes(ctx, f, lights, frames, [](Foragers& g, int k) { g.lights = k; }, "lights, 100 robots", "lights");
}

void benchItems(CliContext& ctx, int items, int frames) {
  Foragers f;
  f.side = 100;
  std::vector<double> frame, shapes, save, restore;
  std::size_t bytes = 0;
  for (int n : {items, 2 * items}) {
    f.items = n;
    const open::Scenario s = scenarioOf(ctx, f);
    plugin::Simulation sim(s, ctx.registry());
    frame.push_back(frameMs(sim, frames));
    auto t0 = Clock::now();
    plugin::Visuals v;
    sim.worldPlugin().visuals(plugin::VisualRequest{}, v);
    shapes.push_back(ms(t0));
    t0 = Clock::now();
    const std::string text = open::toXml(plugin::saveCheckpoint(sim, s.toElement()));
    save.push_back(ms(t0));
    bytes = text.size();
    restore.push_back(restoreMs(ctx, text, s.directory));
  }
  const std::string of = std::to_string(items) + " / " + std::to_string(2 * items) + " items";
  line("items, a frame: " + of, frame[0], frame[1], "ms/frame");
  line("items, the picture's shapes: " + of, shapes[0], shapes[1], "ms");
  line("items, checkpoint save: " + of, save[0], save[1], "ms");
  line("items, checkpoint restore (parse, build, load): " + of, restore[0], restore[1], "ms");
  std::cout << "  (the larger checkpoint: " << bytes / (1024 * 1024) << " MiB)\n";
}

}  // namespace

void addBenchCosts(CLI::App& bench, CliContext& ctx, int& result) {
  auto* c = bench.add_subcommand("costs", "ms a frame at n and 2n where costs used to grow quadratically (one thread)");
  auto cases = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"rab", "rab-python", "lights", "items"});
  auto robots = std::make_shared<int>(1000);
  auto frames = std::make_shared<int>(10);
  c->add_option("--cases", *cases, "rab, rab-python, lights, items")->delimiter(',')->check(CLI::IsMember({"rab", "rab-python", "lights", "items"}));
  c->add_option("--robots", *robots, "robots of the rab case (the Python case: a quarter)")->check(wholeBetween(4, 100000));
  c->add_option("--frames", *frames, "frames measured a case (the median is printed)")->check(wholeBetween(1, 100000));
  c->callback([&ctx, &result, cases, robots, frames] {
    result = guarded([&] {
      std::cout << "costs: foraging world, one thread; median ms of " << *frames << " frames at n and 2n (the ratio: linear if <= 2.5)\n";
      for (const std::string& k : *cases) {
        if (k == "rab") benchRab(ctx, *robots, *frames);
        if (k == "rab-python") benchRabPython(ctx, std::max(2, *robots / 4), *frames);
        if (k == "lights") benchLights(ctx, 500, *frames);
        if (k == "items") benchItems(ctx, 50000, *frames);
      }
      return kOk;
    });
  });
}

}  // namespace ves::cli
