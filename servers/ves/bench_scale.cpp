// ves bench scale: how the cost of an agent-step grows with the swarm, in two
// worlds (diffusion, construction) at 100, 1,000 and 10,000 agents, on one
// thread and on every core. Each measurement runs in a child process of its
// own, so its peak resident memory is its own.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_checks.h"
#include "commands.h"
#include "ves/open/install_layout.h"
#include "ves/open/scenario_loader.h"
#include "ves/plugin/simulation.h"

namespace ves::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct Case {
  std::string world;  // diffusion | diffusion-python | construction, or a --scenario's name
  int agents;
  int threads;
  std::string file;   // a --scenario: measured as it is, at its own agent count
};

struct Figure {
  double stepsPerSecond = 0, microsPerStep = 0, peakMiB = 0;
  std::uint64_t frames = 0;
};

// diffusion-100/1k/10k as shipped; construction: swarm-10k with its arena
// scaled to keep its density (one agent and one free block per 36 ft^2), the
// thesis diamond for 100 agents (too few blocks for diamond-20).
std::vector<std::string> scenarioOf(const Case& c, std::string& file) {
  const auto dir = open::shareDir() / "scenarios";
  if (c.world == "diffusion" || c.world == "diffusion-python") {
    file = (dir / (c.agents == 100 ? "diffusion-100.xml" : c.agents == 1000 ? "diffusion-1k.xml" : "diffusion-10k.xml")).string();
    if (c.agents == 100 || c.agents == 1000 || c.agents == 10000) return {};
    const double side = 101.193 * std::sqrt(c.agents / 10000.0);
    const int obstacles = std::max(1, c.agents / 10);
    return {"agents.count=" + std::to_string(c.agents), "world.arena-width=" + std::to_string(side),
            "world.arena-depth=" + std::to_string(side), "world.boxes=" + std::to_string(obstacles),
            "world.cylinders=" + std::to_string(obstacles)};
  }
  if (!c.file.empty()) {
    file = c.file;
    return {};
  }
  file = (dir / "swarm-10k.xml").string();
  const double side = 600 * std::sqrt(c.agents / 10000.0);
  std::vector<std::string> sets{"agents.count=" + std::to_string(c.agents), "blocks.count=" + std::to_string(c.agents),
                                "world.arena-width=" + std::to_string(side), "world.arena-depth=" + std::to_string(side)};
  if (c.agents < 900) sets.push_back("shape.file=diamond-3.shape");
  // swarm-10k's eight physics regions pay only in a large world.
  if (c.agents < 5000) sets.push_back("run.physics-regions=1");
  return sets;
}

Figure measureHere(CliContext& ctx, const Case& c, std::uint64_t frames) {
  std::string file;
  std::vector<std::string> sets = scenarioOf(c, file);
  sets.push_back("run.threads=" + std::to_string(c.threads));
  open::Scenario s = open::loadScenario(ctx.reader(), file, sets);
  if (c.world == "diffusion-python") {
    // The same robots, controlled by the shipped Python class with the C++
    // controller's parameters (alpha, delta, velocity): one call a frame.
    open::PluginUse& u = s.groups.at(0).controller;
    u.plugin = "python";
    u.parameters.emplace_back("script", (open::shareDir() / "examples/python-controllers/diffusion.py").string());
    u.parameters.emplace_back("class", "Diffusion");
  }
  plugin::Simulation sim(s, ctx.registry());
  for (int i = 0; i < 5; ++i) sim.step();  // the first frames make Bullet's pairs; not counted
  const auto t0 = Clock::now();
  for (std::uint64_t i = 0; i < frames; ++i) sim.step();
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  Figure f;
  f.frames = frames;
  f.stepsPerSecond = static_cast<double>(frames) * c.agents / seconds;
  f.microsPerStep = 1e6 / f.stepsPerSecond;
  return f;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

// In a child: the figure comes back through a pipe, the peak memory from wait4.
Figure measure(CliContext& ctx, const Case& c, std::uint64_t frames) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("bench scale: pipe failed");
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("bench scale: fork failed");
  if (pid == 0) {
    close(fd[0]);
    int code = 0;
    try {
      const Figure f = measureHere(ctx, c, frames);
      const std::string line = std::to_string(f.stepsPerSecond) + " " + std::to_string(f.frames) + "\n";
      if (write(fd[1], line.data(), line.size()) != static_cast<ssize_t>(line.size())) code = 3;
    } catch (const std::exception& e) {
      std::cerr << "ves: bench scale " << c.world << " " << c.agents << ": " << e.what() << "\n";
      code = 2;
    }
    _exit(code);
  }
  close(fd[1]);
  std::string text;
  char buf[256];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  rusage use{};
  wait4(pid, &status, 0, &use);
  Figure f;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || std::sscanf(text.c_str(), "%lf %lu", &f.stepsPerSecond, &f.frames) != 2)
    throw std::runtime_error("bench scale: the " + c.world + " run with " + std::to_string(c.agents) + " agents failed");
  f.microsPerStep = 1e6 / f.stepsPerSecond;
  f.peakMiB = static_cast<double>(use.ru_maxrss) / 1024.0;
  return f;
}

// By name: a --scenario's file and agent count.
using ScenarioFiles = std::map<std::string, std::pair<std::string, int>>;

int benchScale(CliContext& ctx, std::vector<std::string> worlds, std::vector<int> counts, const ScenarioFiles& scenarioFiles, int repetitions,
               std::uint64_t frames, bool json) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<int> threadCounts{1};
  if (cores > 1) threadCounts.push_back(cores);
  if (!json)
    std::cout << "scale: agent-steps per second (one agent sensing, deciding and moving for one frame), median of "
              << repetitions << "; frames 6-" << frames + 5 << " of a run (the same span at every size, so the\n"
              << "  runs are in the same phase); each measurement its own process (peak RSS is its own); " << cores
              << " cores\n"
              << "  diffusion: diffusion-100/1k/10k (ARGoS foot-bot diffusion, 10 frames/s)\n"
              << "  diffusion-python: the same, controlled by share/examples/python-controllers/diffusion.py (NumPy,\n"
              << "    one interpreter call a frame for the whole swarm; same courses as the C++ controller)\n"
              << "  construction: swarm-10k, arena scaled to keep its density (diamond-3 below 900 agents)\n"
              << "  --scenario FILE: that scenario as it is, at its own agent count\n"
              << "  physics regions: Bullet worlds side by side, as the scenario sets them (<run physics-regions>)\n"
              << "  each repetition measures 1 and " << cores << " threads one after the other (order alternating); the\n"
              << "  thread ratio is the median of those pairs' ratios\n";
  nlohmann::json all = nlohmann::json::array();
  std::map<std::tuple<std::string, int, int>, Figure> got;
  // Median, over the repetitions, of all threads' figure over one thread's
  // measured next to it: this VM's speed drifts by a third within minutes, so
  // a ratio of two medians taken minutes apart says more of the machine than
  // of VES. Each repetition measures every thread count in turn, the order
  // reversed from one repetition to the next.
  std::map<std::pair<std::string, int>, std::vector<double>> ratios;
  for (const std::string& world : worlds)
    for (int n : counts) {
      const auto own = scenarioFiles.find(world);
      if (own != scenarioFiles.end() && n != own->second.second) continue;
      const std::string file = own == scenarioFiles.end() ? "" : own->second.first;
      std::map<int, std::vector<Figure>> runs;
      for (int r = 0; r < repetitions; ++r) {
        std::vector<int> order = threadCounts;
        if (r % 2 == 1) std::reverse(order.begin(), order.end());
        for (int t : order) runs[t].push_back(measure(ctx, {world, n, t, file}, frames));
        if (threadCounts.size() > 1)
          ratios[{world, n}].push_back(runs[threadCounts.back()].back().stepsPerSecond / runs[1].back().stepsPerSecond);
      }
      for (int t : threadCounts) {
        std::vector<Figure>& rs = runs[t];
        std::string scenarioFile;
        const std::vector<std::string> sets = scenarioOf({world, n, t, file}, scenarioFile);
        const int regions = open::loadScenario(ctx.reader(), scenarioFile, sets).run.physicsRegions;
        std::sort(rs.begin(), rs.end(), [](const Figure& a, const Figure& b) { return a.stepsPerSecond < b.stepsPerSecond; });
        Figure m = rs[rs.size() / 2];
        for (const Figure& f : rs) m.peakMiB = std::max(m.peakMiB, f.peakMiB);
        got[{world, n, t}] = m;
        nlohmann::json entry = {{"world", world}, {"agents", n}, {"threads", t}, {"physics_regions", regions},
                                {"frames", m.frames}, {"agent_steps_per_second", m.stepsPerSecond},
                                {"us_per_agent_step", m.microsPerStep}, {"peak_rss_mib", m.peakMiB},
                                {"best_agent_steps_per_second", rs.back().stepsPerSecond}};
        if (t > 1) entry["times_one_thread"] = median(ratios[{world, n}]);
        all.push_back(entry);
        if (!json)
          std::cout << "  " << std::left << std::setw(17) << world << std::right << std::setw(6) << n << " agents, "
                    << t << " thread" << (t > 1 ? "s" : " ") << ": " << std::fixed << std::setprecision(0) << std::setw(9)
                    << m.stepsPerSecond << " agent-steps/s  " << std::setprecision(2) << std::setw(6) << m.microsPerStep
                    << " us/agent-step  peak RSS " << std::setprecision(0) << m.peakMiB << " MiB  (" << m.frames
                    << " frames, " << regions << " physics region" << (regions > 1 ? "s" : "") << ")\n";
      }
    }
  if (json) {
    std::cout << all.dump() << "\n";
    return kOk;
  }
  // The ratios, where both sides were measured.
  const int most = *std::max_element(counts.begin(), counts.end()), least = *std::min_element(counts.begin(), counts.end());
  for (const std::string& world : worlds) {
    auto a = got.find({world, most, threadCounts.back()}), b = got.find({world, least, threadCounts.back()});
    const std::vector<double>& r = ratios[{world, most}];
    if (a != got.end() && b != got.end() && most != least)
      std::cout << "  " << world << ": us/agent-step at " << most << " agents = " << std::setprecision(2)
                << a->second.microsPerStep / b->second.microsPerStep << "x that at " << least << "\n";
    if (world == "diffusion-python")
      for (int t : threadCounts) {
        auto py = got.find({world, most, t}), cc = got.find({"diffusion", most, t});
        if (py != got.end() && cc != got.end())
          std::cout << "  diffusion-python: " << std::setprecision(2) << 100 * py->second.stepsPerSecond / cc->second.stepsPerSecond
                    << " % of the C++ controller's agent-steps/s at " << most << " agents, " << t << " thread" << (t > 1 ? "s" : "")
                    << " (medians, measured in this sitting)\n";
      }
    if (!r.empty())
      std::cout << "  " << world << ": " << threadCounts.back() << " threads = " << std::setprecision(2) << median(r)
                << "x 1 thread at " << most << " agents (median of " << r.size() << " side-by-side pairs; "
                << *std::min_element(r.begin(), r.end()) << "-" << *std::max_element(r.begin(), r.end()) << ")\n";
  }
  return kOk;
}

}  // namespace

void addBenchScale(CLI::App& bench, CliContext& ctx, int& result) {
  auto* sc = bench.add_subcommand("scale", "agent-steps/s, us per agent-step and peak RSS at 100, 1,000 and 10,000 agents");
  auto worlds = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"diffusion", "diffusion-python", "construction"});
  auto counts = std::make_shared<std::vector<int>>(std::vector<int>{100, 1000, 10000});
  auto reps = std::make_shared<int>(3);
  auto json = std::make_shared<bool>(false);
  auto frames = std::make_shared<std::uint64_t>(300);
  sc->add_option("--frames", *frames, "frames timed per measurement, after 5 untimed")->check(wholeBetween(1, 1000000));
  sc->add_option("--worlds", *worlds, "diffusion,diffusion-python,construction")
      ->delimiter(',')
      ->check(CLI::IsMember({"diffusion", "diffusion-python", "construction"}));
  sc->add_option("--agents", *counts, "agent counts")->delimiter(',')->check(wholeBetween(1, 100000));
  sc->add_option("--repetitions", *reps, "measurements per case; the median is reported")->check(wholeBetween(1, 100));
  auto scenarios = std::make_shared<std::vector<std::string>>();
  auto* worldsOption = sc->get_option("--worlds");
  sc->add_option("--scenario", *scenarios, "also measure this scenario as it is, at its own agent count (repeatable; "
                 "alone, only these)")->check(CLI::ExistingFile);
  sc->add_flag("--json", *json, "print one JSON array");
  sc->callback([&ctx, &result, worlds, counts, reps, frames, json, scenarios, worldsOption] {
    result = guarded([&] {
      ScenarioFiles files;
      std::vector<std::string> w = scenarios->empty() || worldsOption->count() > 0 ? *worlds : std::vector<std::string>{};
      std::vector<int> n = *counts;
      for (const std::string& f : *scenarios) {
        const open::Scenario s = open::loadScenario(ctx.reader(), f, {});
        if (files.count(s.name) || std::find(w.begin(), w.end(), s.name) != w.end())
          throw std::invalid_argument("--scenario " + f + ": another case is named '" + s.name + "'");
        files[s.name] = {f, s.agentCount()};
        w.push_back(s.name);
        if (std::find(n.begin(), n.end(), s.agentCount()) == n.end()) n.push_back(s.agentCount());
      }
      return benchScale(ctx, w, n, files, *reps, *frames, *json);
    });
  });
}

}  // namespace ves::cli
