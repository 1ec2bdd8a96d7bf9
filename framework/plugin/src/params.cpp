#include "ves/plugin/params.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "ves/open/document_error.h"
#include "ves/open/nearest_name.h"
#include "ves/open/value_text.h"
#include "ves/open/xml_writer.h"

namespace ves::plugin {

std::string_view typeName(ParamType t) {
  switch (t) {
    case ParamType::real: return "real";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::text: return "text";
  }
  return "?";
}

bool isSpeedUnit(std::string_view unit) { return unit == "ft/s" || unit == "m/s" || unit == "world units/s"; }

namespace {

std::string known(const std::vector<ParamSpec>& specs) {
  std::string s;
  for (const ParamSpec& p : specs)
    if (p.name != kOtherParameters) s += (s.empty() ? "" : ", ") + p.name;
  return s.empty() ? "none" : s;
}

// The declared name a misspelt one most likely meant: a third of its length
// away, at least 2 edits.
std::string nearestName(const std::vector<ParamSpec>& specs, std::string_view given) {
  std::vector<std::string> names;
  for (const ParamSpec& p : specs)
    if (p.name != kOtherParameters) names.push_back(p.name);
  return open::nearestName(given, names, std::max<std::size_t>(2, given.size() / 3));
}

Params::Value convert(const ParamSpec& spec, const std::string& text, const std::string& what,
                      const open::Origin& at, const std::string* assignment) {
  auto fail = [&](const std::string& why) {
    const std::string message = what + ": parameter '" + spec.name + "' " + why;
    if (assignment) return open::DocumentError(*assignment, message);
    return open::DocumentError(at.source, at.line, at.column, message);
  };
  auto checkRange = [&](double v) {
    auto fmt = [](double d) { return open::formatDouble(d); };
    if (spec.min && v < *spec.min) throw fail("must be >= " + fmt(*spec.min) + ", got " + text);
    if (spec.max && v > *spec.max) throw fail("must be <= " + fmt(*spec.max) + ", got " + text);
  };
  switch (spec.type) {
    case ParamType::real: {
      auto v = open::toDouble(text);
      if (!v) throw fail("must be a finite number, got '" + text + "'");
      checkRange(*v);
      return *v;
    }
    case ParamType::integer: {
      auto v = open::toInteger(text);
      if (!v) throw fail("must be an integer, got '" + text + "'");
      checkRange(static_cast<double>(*v));
      return *v;
    }
    case ParamType::boolean: {
      auto v = open::toBoolean(text);
      if (!v) throw fail("must be true or false, got '" + text + "'");
      return *v;
    }
    case ParamType::text: {
      if (!spec.choices.empty()) {
        bool ok = false;
        std::string list;
        for (const auto& c : spec.choices) {
          ok = ok || c == text;
          list += (list.empty() ? "" : ", ") + c;
        }
        if (!ok) throw fail("must be one of " + list + ", got '" + text + "'");
      }
      return text;
    }
  }
  throw fail("has an unknown type");
}

}  // namespace

Params Params::resolve(const std::vector<ParamSpec>& specs, const open::PluginUse& use, const std::string& what) {
  bool open = false;
  for (const ParamSpec& s : specs) open = open || s.name == kOtherParameters;
  Params p;
  for (const auto& [k, v] : use.parameters) {
    bool declared = false;
    for (const ParamSpec& s : specs) declared = declared || s.name == k;
    if (declared) continue;
    if (!open) {
      const std::string near = nearestName(specs, k);
      const std::string message = what + " has no parameter '" + k + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                  "; its parameters are: " + known(specs);
      // A name given on the command line is the command line's mistake, not the file's.
      if (const std::string* assignment = use.assignment(k)) throw open::DocumentError(*assignment, message);
      throw open::DocumentError(use.origin.source, use.origin.line, use.origin.column, message);
    }
    p.others_.emplace_back(k, v);
  }
  for (const ParamSpec& s : specs) {
    if (s.name == kOtherParameters) continue;
    const std::string* given = use.parameter(s.name);
    p.values_.emplace_back(s.name, convert(s, given ? *given : s.defaultValue, what, use.origin, given ? use.assignment(s.name) : nullptr));
  }
  return p;
}

const Params::Value& Params::get(std::string_view name) const {
  for (const auto& [k, v] : values_)
    if (k == name) return v;
  throw std::logic_error("plugin read undeclared parameter '" + std::string(name) + "'");
}

bool Params::has(std::string_view name) const {
  for (const auto& [k, v] : values_)
    if (k == name) return true;
  return false;
}

double Params::real(std::string_view n) const {
  const Value& v = get(n);
  if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return std::get<double>(v);
}
std::int64_t Params::integer(std::string_view n) const { return std::get<std::int64_t>(get(n)); }
bool Params::boolean(std::string_view n) const { return std::get<bool>(get(n)); }
const std::string& Params::text(std::string_view n) const { return std::get<std::string>(get(n)); }

}  // namespace ves::plugin

namespace ves::param {
using plugin::ParamSpec;
using plugin::ParamType;

ParamSpec real(std::string name, double def, std::string unit, std::string doc, std::optional<double> min,
               std::optional<double> max) {
  // No real parameter is unbounded: an angle in degrees lies within a turn
  // either way, anything else within plugin::kLargestReal (a phase of 1e16 or
  // a margin of 1e300 passed the schema and broke the world's arithmetic).
  if (unit == "deg") {
    if (!min) min = -360.0;
    if (!max) max = 360.0;
  }
  if (!min) min = -plugin::kLargestReal;
  if (!max) max = plugin::kLargestReal;
  return {std::move(name), ParamType::real, open::formatDouble(def), std::move(unit), std::move(doc), min, max, {}};
}
ParamSpec integer(std::string name, std::int64_t def, std::string doc, std::optional<double> min,
                  std::optional<double> max) {
  return {std::move(name), ParamType::integer, std::to_string(def), "", std::move(doc), min, max, {}};
}
ParamSpec boolean(std::string name, bool def, std::string doc) {
  return {std::move(name), ParamType::boolean, def ? "true" : "false", "", std::move(doc), {}, {}, {}};
}
ParamSpec text(std::string name, std::string def, std::string doc, std::vector<std::string> choices) {
  return {std::move(name), ParamType::text, std::move(def), "", std::move(doc), {}, {}, std::move(choices)};
}
ParamSpec script(std::string name, std::string doc) {
  ParamSpec s{std::move(name), ParamType::text, "", "", std::move(doc), {}, {}, {}};
  s.code = true;
  return s;
}
ParamSpec others(std::string doc) {
  return {std::string(plugin::kOtherParameters), ParamType::text, "", "", std::move(doc), {}, {}, {}};
}
}  // namespace ves::param
