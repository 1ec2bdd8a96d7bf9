#include "ves/open/result.h"

#include <sstream>

#include "ves/open/document_error.h"
#include "ves/open/value_text.h"
#include "ves/open/xml_writer.h"

namespace ves::open {
namespace {

std::optional<double> optionalValue(const Element& e) {
  const std::string* v = e.attribute("value");
  return v ? toDouble(*v) : std::nullopt;
}

// Agent values as text, "-" for an agent without one.
std::string valuesText(const std::vector<std::optional<double>>& values) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : " ") + (v ? formatDouble(*v) : std::string("-"));
  return out;
}

std::vector<std::optional<double>> valuesFrom(const std::string& text) {
  std::vector<std::optional<double>> out;
  std::istringstream in(text);
  for (std::string item; in >> item;) out.push_back(item == "-" ? std::nullopt : toDouble(item));
  return out;
}

}  // namespace

Element groupElement(const GroupResult& g) {
  Element e;
  e.name = "group";
  if (!g.name.empty()) e.setAttribute("name", g.name);
  e.setAttribute("agents", std::to_string(g.agents));
  return e;
}

GroupResult groupFrom(const Element& e) {
  return {e.attributeOr("name", ""), static_cast<int>(toInteger(e.attributeOr("agents", "0")).value_or(0))};
}

Element metricElement(const MetricResult& m) {
  Element e;
  e.name = "metric";
  e.setAttribute("name", m.name);
  if (!m.unit.empty()) e.setAttribute("unit", m.unit);
  if (m.value) e.setAttribute("value", formatDouble(*m.value));
  for (const auto& g : m.groups) {
    Element ge;
    ge.name = "group";
    if (g) ge.setAttribute("value", formatDouble(*g));
    e.children.push_back(std::move(ge));
  }
  if (!m.agents.empty()) {
    Element a;
    a.name = "agents";
    a.text = valuesText(m.agents);
    e.children.push_back(std::move(a));
  }
  return e;
}

MetricResult metricFrom(const Element& e) {
  MetricResult m;
  m.name = e.attributeOr("name", "");
  m.unit = e.attributeOr("unit", "");
  m.value = optionalValue(e);
  for (const Element* g : e.childrenNamed("group")) m.groups.push_back(optionalValue(*g));
  if (const Element* a = e.child("agents")) m.agents = valuesFrom(a->text);
  return m;
}

std::string metricsText(const std::vector<MetricResult>& metrics) {
  std::string out;
  for (const MetricResult& m : metrics)
    if (m.value) out += (out.empty() ? "" : ", ") + m.name + " " + formatDouble(*m.value);
  return out;
}

const MetricResult* Result::metric(std::string_view name) const {
  for (const MetricResult& m : metrics)
    if (m.name == name) return &m;
  return nullptr;
}

Result Result::fromElement(const Element& root) {
  if (root.name != "result")
    throw DocumentError(root.source, root.line, root.column, "expected <result>, found <" + root.name + ">");
  auto i = [&](std::string_view k) { return toInteger(root.attributeOr(k, "0")).value_or(0); };
  Result r;
  r.scenario = root.attributeOr("scenario", "");
  r.seed = static_cast<std::uint64_t>(i("seed"));
  r.frames = static_cast<std::uint64_t>(i("frames"));
  r.completed = toBoolean(root.attributeOr("completed", "false")).value_or(false);
  r.reason = root.attributeOr("reason", "");
  r.wallSeconds = toDouble(root.attributeOr("wall-seconds", "0")).value_or(0);
  r.stuckAgents = static_cast<int>(i("stuck-agents"));
  for (const Element* g : root.childrenNamed("group")) r.groups.push_back(groupFrom(*g));
  for (const Element* m : root.childrenNamed("metric")) r.metrics.push_back(metricFrom(*m));
  return r;
}

Element Result::toElement() const {
  Element root;
  root.name = "result";
  root.setAttribute("scenario", scenario);
  root.setAttribute("seed", std::to_string(seed));
  root.setAttribute("frames", std::to_string(frames));
  root.setAttribute("completed", completed ? "true" : "false");
  if (!reason.empty()) root.setAttribute("reason", reason);
  root.setAttribute("wall-seconds", formatDouble(wallSeconds));
  root.setAttribute("stuck-agents", std::to_string(stuckAgents));
  for (const GroupResult& g : groups) root.children.push_back(groupElement(g));
  for (const MetricResult& m : metrics) root.children.push_back(metricElement(m));
  return root;
}

}  // namespace ves::open
