#include "ves/open/state.h"

#include "ves/open/document_error.h"
#include "ves/open/value_text.h"
#include "ves/open/xml_writer.h"

namespace ves::open {
namespace {
std::string b(bool v) { return v ? "true" : "false"; }
double d(const Element& e, std::string_view k) { return toDouble(e.attributeOr(k, "0")).value_or(0); }
std::int64_t i(const Element& e, std::string_view k) { return toInteger(e.attributeOr(k, "0")).value_or(0); }
bool t(const Element& e, std::string_view k) { return toBoolean(e.attributeOr(k, "false")).value_or(false); }
}  // namespace

const MetricResult* State::metric(std::string_view name) const {
  for (const MetricResult& m : metrics)
    if (m.name == name) return &m;
  return nullptr;
}

State State::fromElement(const Element& root) {
  if (root.name != "state")
    throw DocumentError(root.source, root.line, root.column, "expected <state>, found <" + root.name + ">");
  State s;
  s.scenario = root.attributeOr("scenario", "");
  s.frame = static_cast<std::uint64_t>(i(root, "frame"));
  s.running = t(root, "running");
  s.completed = t(root, "completed");
  s.progress = root.attributeOr("progress", "");
  for (const Element* g : root.childrenNamed("group")) s.groups.push_back(groupFrom(*g));
  for (const Element* m : root.childrenNamed("metric")) s.metrics.push_back(metricFrom(*m));
  for (const Element* a : root.childrenNamed("agent")) {
    AgentState as;
    as.index = static_cast<int>(i(*a, "index"));
    as.group = static_cast<int>(i(*a, "group"));
    as.x = d(*a, "x");
    as.y = d(*a, "y");
    as.mode = a->attributeOr("mode", "");
    s.agents.push_back(as);
  }
  return s;
}

Element State::toElement() const {
  Element root;
  root.name = "state";
  root.setAttribute("scenario", scenario);
  root.setAttribute("frame", std::to_string(frame));
  root.setAttribute("running", b(running));
  root.setAttribute("completed", b(completed));
  if (!progress.empty()) root.setAttribute("progress", progress);
  for (const GroupResult& g : groups) root.children.push_back(groupElement(g));
  for (const MetricResult& m : metrics) root.children.push_back(metricElement(m));
  for (const AgentState& a : agents) {
    Element e;
    e.name = "agent";
    e.setAttribute("index", std::to_string(a.index));
    if (a.group) e.setAttribute("group", std::to_string(a.group));
    e.setAttribute("x", formatDouble(a.x));
    e.setAttribute("y", formatDouble(a.y));
    e.setAttribute("mode", a.mode);
    root.children.push_back(std::move(e));
  }
  return root;
}

}  // namespace ves::open
