#include "ves/open/sweep.h"

#include <cmath>
#include <cstdio>

#include "ves/open/document_error.h"
#include "ves/open/parameter_path.h"
#include "ves/open/value_text.h"
#include "ves/open/xml_writer.h"

namespace ves::open {
namespace {

std::uint64_t fnv1a(std::string_view s, std::uint64_t h = 14695981039346656037ull) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// from/to/step in decimal: the values are from + k*step, computed from k so
// rounding does not accumulate, and written without float noise.
std::vector<std::string> rangeValues(const Element& axis) {
  const double from = *toDouble(*axis.attribute("from"));
  const double to = *toDouble(*axis.attribute("to"));
  const double step = toDouble(axis.attributeOr("step", "1")).value_or(1);
  std::vector<std::string> out;
  if (to < from) return out;
  const auto n = static_cast<std::size_t>(std::floor((to - from) / step + 1e-9)) + 1;
  if (n > 1000000) throw DocumentError(axis.where(), "axis has more than 1,000,000 values");
  for (std::size_t k = 0; k < n; ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.12g", from + static_cast<double>(k) * step);
    out.emplace_back(buf);
  }
  return out;
}

}  // namespace

std::uint64_t runSeed(std::uint64_t baseSeed, const std::vector<std::string>& paths,
                      const std::vector<std::string>& values, std::uint64_t repetition) {
  std::uint64_t h = fnv1a(std::to_string(baseSeed));
  for (std::size_t i = 0; i < paths.size(); ++i) h = fnv1a("|" + paths[i] + "=" + values[i], h);
  h = fnv1a("|rep=" + std::to_string(repetition), h);
  // Scenario seeds are unsigned 63-bit so every tool (SQLite included) keeps them exact.
  return splitmix(h) >> 1;
}

Sweep Sweep::fromElement(const Element& root) {
  if (root.name != "sweep")
    throw DocumentError(root.source, root.line, root.column, "expected <sweep>, found <" + root.name + ">");
  Sweep s;
  s.name = root.attributeOr("name", "");
  const Element* scenario = root.child("scenario");
  if (!scenario)
    throw DocumentError(root.source, root.line, root.column, "the sweep has no scenario (give scenario=\"FILE\")");
  s.scenario = *scenario;
  s.repetitions = static_cast<std::uint64_t>(toInteger(root.attributeOr("repetitions", "1")).value_or(1));
  s.baseSeed = std::stoull(root.attributeOr("base-seed", "1"));
  s.database = root.attributeOr("database", "");
  s.scenarioDirectory = root.attributeOr("scenario-directory", "");
  s.runTimeoutSeconds = toDouble(root.attributeOr("run-timeout", "600")).value_or(600);
  for (const Element* a : root.childrenNamed("axis")) {
    SweepAxis axis;
    axis.path = a->attributeOr("path", "");
    axis.where = a->where();
    axis.sharedSeeds = a->attributeOr("seeds", "own") == "shared";
    const bool range = a->attribute("from") || a->attribute("to");
    const auto listed = a->childrenNamed("value");
    if (range && !listed.empty())
      throw DocumentError(a->where(), "axis " + axis.path + ": give from/to/step or <value>s, not both");
    if (range) {
      if (!a->attribute("from") || !a->attribute("to"))
        throw DocumentError(a->where(), "axis " + axis.path + ": from and to go together");
      axis.values = rangeValues(*a);
    } else {
      for (const Element* v : listed) axis.values.push_back(v->text);
    }
    if (axis.values.empty()) throw DocumentError(a->where(), "axis " + axis.path + " has no values");
    for (const SweepAxis& other : s.axes)
      if (other.path == axis.path) throw DocumentError(a->where(), "axis " + axis.path + " is given twice");
    s.axes.push_back(std::move(axis));
  }
  if (s.runCount() > 10000000) throw DocumentError(root.where(), "the sweep has more than 10,000,000 runs");
  s.legacyRange = root.attributeOr("legacy-range", "");
  s.legacyKept = root.attributeOr("legacy-kept", "");
  if (!s.legacyKept.empty() && s.legacyRange.empty())
    throw DocumentError(root.where(), "legacy-kept is given without legacy-range");
  if (!s.legacyRange.empty()) {
    int counts = 0, ranges = 0;
    for (std::size_t k = 0; k < s.axes.size(); ++k) {
      if (s.axes[k].path == "agents.count") s.countAxis = k, ++counts;
      else if (s.axes[k].path.starts_with("agents.sensor[")) s.rangeAxis = k, ++ranges;
    }
    if (counts != 1 || ranges != 1)
      throw DocumentError(root.where(), "legacy-range=\"" + s.legacyRange +
                                            "\" needs one axis on agents.count and one on an agents.sensor[...] parameter");
  }
  return s;
}

Element Sweep::resolve(const DocumentReader& reader, const std::filesystem::path& file) {
  Element root = reader.readFile(file, "sweep");
  const std::string* ref = root.attribute("scenario");
  if (ref && root.child("scenario"))
    throw DocumentError(root.where(), "the scenario is given twice (attribute and inline)");
  if (ref) {
    const std::filesystem::path p = file.parent_path() / *ref;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
      throw DocumentError(root.where(), "scenario \"" + *ref + "\" cannot be read (looked for " + p.string() + ")");
    Element scenario = reader.readFile(p, "scenario");
    root.removeAttribute("scenario");
    root.setAttribute("scenario-directory", std::filesystem::absolute(p).parent_path().lexically_normal().string());
    // The scenario goes first, after an optional description, as the schema orders them.
    auto at = root.children.begin();
    if (at != root.children.end() && at->name == "description") ++at;
    root.children.insert(at, std::move(scenario));
  }
  return root;
}

std::size_t Sweep::runCount() const {
  std::size_t n = repetitions;
  for (const SweepAxis& a : axes) n *= a.values.size();
  return n;
}

std::vector<SweepRun> Sweep::expand() const {
  std::vector<std::string> paths;
  for (const SweepAxis& a : axes) paths.push_back(a.path);
  std::vector<SweepRun> runs;
  runs.reserve(runCount());
  std::vector<std::size_t> at(axes.size(), 0);
  for (std::size_t index = 0; index < runCount(); ++index) {
    SweepRun r;
    r.index = index;
    // Mixed-radix digits of index: repetition fastest, then the last axis.
    std::size_t rest = index;
    r.repetition = rest % repetitions;
    rest /= repetitions;
    r.values.resize(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {
      r.values[k] = axes[k].values[rest % axes[k].values.size()];
      rest /= axes[k].values.size();
    }
    // An axis with shared seeds is left out of the seed, so that, e.g.,
    // every block kind meets the same placements. Without one, seeds are as
    // they always were.
    std::vector<std::string> seedPaths, seedValues;
    for (std::size_t k = 0; k < axes.size(); ++k)
      if (!axes[k].sharedSeeds) seedPaths.push_back(paths[k]), seedValues.push_back(r.values[k]);
    r.seed = runSeed(baseSeed, seedPaths, seedValues, r.repetition);
    runs.push_back(std::move(r));
  }
  return runs;
}

std::string Sweep::id() const {
  std::uint64_t h = fnv1a(name);
  h = fnv1a(toXml(scenario), h);
  for (const SweepAxis& a : axes) {
    h = fnv1a("|axis:" + a.path + (a.sharedSeeds ? "(shared seeds)" : ""), h);
    for (const std::string& v : a.values) h = fnv1a("," + v, h);
  }
  h = fnv1a("|reps:" + std::to_string(repetitions) + "|seed:" + std::to_string(baseSeed), h);
  if (!legacyRange.empty()) h = fnv1a("|legacy-range:" + legacyRange + "|kept:" + legacyKept, h);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Element Sweep::runScenario(const SweepRun& r) const {
  Element out = scenario;
  auto set = [&](const std::string& pathText, const std::string& value) {
    const ParameterPath path = ParameterPath::parse(pathText);
    Element* e = findElement(out, path);
    if (!e) throw DocumentError(pathText, "no such parameter in the scenario");
    e->setAttribute(path.attribute, value);
  };
  for (std::size_t k = 0; k < axes.size(); ++k) set(axes[k].path, r.values[k]);
  set("run.seed", std::to_string(r.seed));
  if (!legacyRange.empty() && r.values[rangeAxis] == axes[rangeAxis].values.front()) {
    const long count = toInteger(r.values[countAxis]).value_or(1);
    if (count >= 2) {
      Element vary;
      vary.name = "vary";
      vary.setAttribute("first", "0");
      vary.setAttribute("last", std::to_string(count - 2));
      vary.setAttribute("path", axes[rangeAxis].path.substr(std::string_view("agents.").size()));
      vary.setAttribute("value", legacyKept.empty() ? axes[rangeAxis].values.back() : legacyKept);
      ParameterPath agents = ParameterPath::parse("agents.count");
      if (Element* a = findElement(out, agents)) a->children.push_back(std::move(vary));
    }
  }
  return out;
}

}  // namespace ves::open
