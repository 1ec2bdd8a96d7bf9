#include "cli_checks.h"

#include <algorithm>
#include <charconv>
#include <vector>

#include "ves/open/nearest_name.h"

namespace ves::cli {
namespace {

bool parseWhole(const std::string& s, long long& v) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  return b != e && ec == std::errc() && p == e;
}

std::string shown(const std::string& s) { return s.size() > 40 ? s.substr(0, 40) + "..." : s; }

}  // namespace

CLI::Validator wholeAtLeast(unsigned long long min) {
  return CLI::Validator(
      [min](std::string& s) -> std::string {
        long long v = 0;
        if (!parseWhole(s, v)) return "must be a whole number, got '" + shown(s) + "'";
        if (v < 0 || static_cast<unsigned long long>(v) < min) return "must be at least " + std::to_string(min) + ", got " + s;
        return {};
      },
      "N>=" + std::to_string(min));
}

CLI::Validator wholeBetween(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        long long v = 0;
        if (!parseWhole(s, v)) return "must be a whole number, got '" + shown(s) + "'";
        if (v < lo || v > hi) return "must be from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + s;
        return {};
      },
      std::to_string(lo) + ".." + std::to_string(hi));
}

CLI::Validator realAtLeast(double min) {
  return CLI::Validator(
      [min](std::string& s) -> std::string {
        double v = 0;
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !(v >= min))
          return "must be a number of at least " + CLI::detail::to_string(min) + ", got '" + shown(s) + "'";
        return {};
      },
      "X>=" + CLI::detail::to_string(min));
}

std::string unknownCommand(const CLI::App& app, int argc, const char* const* argv) {
  const CLI::App* at = &app;
  std::string path = "ves";
  for (int i = 1; i < argc; ++i) {
    const std::string tok = argv[i];
    if (tok.rfind("-", 0) == 0) {
      // An option of this level: skip its value when it takes one.
      const CLI::Option* o = at->get_option_no_throw(tok.substr(0, tok.find('=')));
      if (o && o->get_type_size() > 0 && tok.find('=') == std::string::npos) ++i;
      continue;
    }
    const auto named = at->get_subcommands([&tok](const CLI::App* s) { return s->check_name(tok); });
    if (!named.empty()) {
      at = named.front();
      path += " " + tok;
      continue;
    }
    if (at->get_require_subcommand_min() == 0) return {};
    std::vector<std::string> names;
    for (const CLI::App* s : at->get_subcommands([](const CLI::App*) { return true; })) names.push_back(s->get_name());
    const std::string best = open::nearestName(tok, names, 2);  // suggest only near misses
    return "unknown command '" + shown(tok) + "' for " + path +
           (best.empty() ? "" : "; did you mean '" + best + "'?") + " (" + path + " --help lists them)";
  }
  return {};
}

}  // namespace ves::cli
