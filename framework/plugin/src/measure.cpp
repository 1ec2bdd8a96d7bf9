#include "ves/plugin/measure.h"

#include <map>

#include "ves/plugin/controller.h"

namespace ves::plugin {
namespace {

// Each agent's controller's specs, asked once per distinct controller class.
struct ControllerMetrics {
  std::vector<MetricSpec> specs;              // the union, in the order first met
  std::vector<std::vector<std::size_t>> of;   // by agent: position in specs of its controller's k-th metric
};

ControllerMetrics controllerMetrics(const Simulation& sim) {
  ControllerMetrics out;
  std::map<std::string, std::size_t> at;
  for (const Agent& a : sim.agents()) {
    std::vector<std::size_t> positions;
    for (const MetricSpec& s : a.controller()->metrics()) {
      auto [it, fresh] = at.emplace(s.name, out.specs.size());
      if (fresh) {
        out.specs.push_back(s);
        out.specs.back().scope = MetricSpec::Scope::agent;
      }
      positions.push_back(it->second);
    }
    out.of.push_back(std::move(positions));
  }
  return out;
}

std::optional<double> combine(const MetricSpec& spec, const std::vector<std::optional<double>>& values, std::size_t from,
                              std::size_t to) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = from; i < to && i < values.size(); ++i)
    if (values[i]) sum += *values[i], ++n;
  if (n == 0) return std::nullopt;
  return spec.mean ? sum / static_cast<double>(n) : sum;
}

open::MetricResult reading(const MetricSpec& spec, std::optional<double> run, std::vector<std::optional<double>> agents,
                           const Simulation& sim) {
  open::MetricResult r{spec.name, spec.unit, run, {}, {}};
  if (spec.scope != MetricSpec::Scope::agent) return r;
  agents.resize(sim.agents().size());
  std::size_t first = 0;
  for (const open::AgentSettings& g : sim.scenario().groups) {
    const std::size_t end = first + static_cast<std::size_t>(g.count);
    r.groups.push_back(combine(spec, agents, first, end));
    first = end;
  }
  if (!r.value) r.value = combine(spec, agents, 0, agents.size());
  r.agents = std::move(agents);
  return r;
}

}  // namespace

std::vector<MetricSpec> metricSpecs(const Simulation& sim) {
  std::vector<MetricSpec> specs = sim.worldPlugin().metrics();
  for (MetricSpec& s : controllerMetrics(sim).specs) specs.push_back(std::move(s));
  return specs;
}

std::vector<open::MetricResult> measure(const Simulation& sim) {
  std::vector<open::MetricResult> out;
  const std::vector<MetricSpec> world = sim.worldPlugin().metrics();
  MetricValues values(world.size(), sim.agents().size());
  sim.worldPlugin().measure(sim.frame(), values);
  for (std::size_t k = 0; k < world.size(); ++k) out.push_back(reading(world[k], values.run(k), values.agents(k), sim));
  const ControllerMetrics c = controllerMetrics(sim);
  std::vector<std::vector<std::optional<double>>> byAgent(c.specs.size(), std::vector<std::optional<double>>(sim.agents().size()));
  for (std::size_t i = 0; i < sim.agents().size(); ++i)
    for (std::size_t k = 0; k < c.of[i].size(); ++k) byAgent[c.of[i][k]][i] = sim.agents()[i].controller()->metric(k);
  for (std::size_t m = 0; m < c.specs.size(); ++m) out.push_back(reading(c.specs[m], std::nullopt, std::move(byAgent[m]), sim));
  return out;
}

std::vector<open::GroupResult> groupsOf(const open::Scenario& scenario) {
  std::vector<open::GroupResult> out;
  for (const open::AgentSettings& g : scenario.groups) out.push_back({g.name, g.count});
  return out;
}

}  // namespace ves::plugin
