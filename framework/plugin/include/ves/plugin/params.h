#pragma once
// Plugin parameters: declared once with the registration (name, type,
// default, unit, limits, doc), read from a scenario element's attributes,
// checked there with errors naming file:line:col and the parameter.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ves/open/scenario.h"

namespace ves::plugin {

enum class ParamType { real, integer, boolean, text };

// The largest magnitude a real parameter declared without limits may take.
inline constexpr double kLargestReal = 1e6;
// Units that are a length per second: Simulation refuses a value that moves
// an agent more than half its size in one step (Bullet would let it tunnel).
bool isSpeedUnit(std::string_view unit);
std::string_view typeName(ParamType t);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  std::string defaultValue;  // as text, as it would appear in XML
  std::string unit;
  std::string doc;
  std::optional<double> min, max;
  std::vector<std::string> choices;  // for text parameters, when closed
  // A program file to run (param::script): only the scenario's file names
  // one; a client's set(), the web form and sweep axes never may.
  bool code = false;
};

class Params {
 public:
  using Value = std::variant<double, std::int64_t, bool, std::string>;

  // Checks every attribute of `use` against `specs`; fills defaults. `what`
  // names the element for messages, e.g. "sensor 'block' (colour-detector)".
  static Params resolve(const std::vector<ParamSpec>& specs, const open::PluginUse& use, const std::string& what);

  double real(std::string_view name) const;
  std::int64_t integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& text(std::string_view name) const;
  bool has(std::string_view name) const;
  // The attributes a plugin that declares param::others() was given beyond
  // its declared parameters, as written (name, text), in document order.
  const std::vector<std::pair<std::string, std::string>>& others() const { return others_; }

 private:
  const Value& get(std::string_view name) const;
  std::vector<std::pair<std::string, Value>> values_;
  std::vector<std::pair<std::string, std::string>> others_;
};

// The name of the spec param::others() makes.
inline constexpr std::string_view kOtherParameters = "*";

}  // namespace ves::plugin

// Declaration helpers used inside VES_PLUGIN(...). A real declared without
// limits gets [-360, 360] for unit "deg", else [-kLargestReal, kLargestReal].
namespace ves::param {
plugin::ParamSpec real(std::string name, double def, std::string unit, std::string doc,
                       std::optional<double> min = std::nullopt, std::optional<double> max = std::nullopt);
plugin::ParamSpec integer(std::string name, std::int64_t def, std::string doc,
                          std::optional<double> min = std::nullopt, std::optional<double> max = std::nullopt);
plugin::ParamSpec boolean(std::string name, bool def, std::string doc);
plugin::ParamSpec text(std::string name, std::string def, std::string doc, std::vector<std::string> choices = {});
// Any attribute besides the declared ones is accepted and handed over as text
// (Params::others()): for a plugin whose parameters are its user's (a
// script's class). A plugin with it checks those values itself.
plugin::ParamSpec others(std::string doc);
// A file of code the plugin runs (a script), relative to the scenario's
// folder: read through GroupContext::scripts, never settable by a client.
plugin::ParamSpec script(std::string name, std::string doc);
}  // namespace ves::param
