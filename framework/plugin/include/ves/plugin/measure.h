#pragma once
// A simulation's declared measures and their values now: the world's (in its
// order; its first is the one reports default to), then its controllers'
// (each name once, in the order first met). Agent metrics are combined into
// each group's and the run's value (sum, or mean where declared).
#include <vector>

#include "ves/open/result.h"
#include "ves/plugin/metric.h"
#include "ves/plugin/simulation.h"

namespace ves::plugin {

std::vector<MetricSpec> metricSpecs(const Simulation& sim);
std::vector<open::MetricResult> measure(const Simulation& sim);
std::vector<open::GroupResult> groupsOf(const open::Scenario& scenario);

}  // namespace ves::plugin
