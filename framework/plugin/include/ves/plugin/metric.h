#pragma once
// Measures a world or a controller declares (name, unit, one-line doc) and
// keeps up to date: `ves run --json`, the results database, `ves report
// --metric`, traces and the HUD take them from here, so a new world's measure
// (coverage, items gathered) needs no change outside its plugin.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ves::plugin {

struct MetricSpec {
  enum class Scope { run, agent };
  std::string name;  // lower_snake_case: a JSON key, a database name
  std::string unit;  // "frames", "blocks", "m", "" for a share or count
  std::string doc;   // one line, for reports and `ves plugins`
  // agent: one value an agent; a group's value and the run's combine them.
  Scope scope = Scope::run;
  bool mean = false;   // agent values combine by mean (a share, a distance); else by sum
  bool trace = false;  // an agent metric: a column of --trace by default
};

// What a world's measure() fills in: values of its declared metrics, by
// position in metrics(). A run metric left unset has no value (e.g. time to
// completion of a run that has not completed).
class MetricValues {
 public:
  MetricValues(std::size_t metrics, std::size_t agents) : run_(metrics), agents_(metrics), agentCount_(agents) {}
  void set(std::size_t metric, double value) { run_[metric] = value; }
  void setAgent(std::size_t metric, std::size_t agent, double value) {
    auto& v = agents_[metric];
    if (v.empty()) v.resize(agentCount_);
    v[agent] = value;
  }
  const std::optional<double>& run(std::size_t metric) const { return run_[metric]; }
  // Empty when the metric has no per-agent values.
  const std::vector<std::optional<double>>& agents(std::size_t metric) const { return agents_[metric]; }

 private:
  std::vector<std::optional<double>> run_;
  std::vector<std::vector<std::optional<double>>> agents_;
  std::size_t agentCount_;
};

}  // namespace ves::plugin
