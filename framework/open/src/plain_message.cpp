#include "plain_message.h"

#include <array>
#include <string_view>
#include <utility>

namespace ves::open {
namespace {

// The text between the first pair of quotes at or after `from`, and where it ends.
std::pair<std::string, std::size_t> quoted(const std::string& s, std::size_t from) {
  const std::size_t a = s.find('\'', from);
  if (a == std::string::npos) return {{}, std::string::npos};
  const std::size_t b = s.find('\'', a + 1);
  if (b == std::string::npos) return {{}, std::string::npos};
  return {s.substr(a + 1, b - a - 1), b + 1};
}

// What each pattern of the VES schemas means, in words.
std::string describePattern(const std::string& pattern) {
  static const std::array<std::pair<std::string_view, std::string_view>, 8> known{{
      {R"([+\-]?[0-9]+)", "must be a whole number"},
      {R"([\-+]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][\-+]?[0-9]+)?)", "must be a number"},
      {R"([A-Za-z0-9][A-Za-z0-9._\-]*)", "must be a name of letters, digits, '.', '_' or '-', starting with a letter or digit"},
      {R"([a-z][a-z0-9]*(-[a-z0-9]+)*)", "must be a lower-case label such as 'colour-detector'"},
      {R"([#S.]+)", "must be a row of '#' (filled), 'S' (seed) and '.' (empty)"},
      {R"([0-9]+,[0-9]+)", "must be COLUMN,ROW (two whole numbers)"},
      {R"(top|perspective|follow(:[0-9]+)?)", "must be top, perspective, follow or follow:AGENT"},
      {R"(real|integer|boolean|text)", "must be real, integer, boolean or text"},
  }};
  for (const auto& [p, words] : known)
    if (pattern == p) return std::string(words);
  return "is not of the expected form (" + pattern + ")";
}

}  // namespace

std::string plainSchemaMessage(const std::string& m) {
  if (m.rfind("value '", 0) != 0) return m;
  auto [value, at] = quoted(m, 0);
  if (at == std::string::npos) return m;
  const std::string got = " (got '" + value + "')";
  static const std::array<std::pair<std::string_view, std::string_view>, 4> bounds{{
      {"minInclusive facet", "must be at least "},
      {"maxInclusive facet", "must be at most "},
      {"minExclusive facet", "must be greater than "},
      {"maxExclusive facet", "must be less than "},
  }};
  for (const auto& [facet, words] : bounds)
    if (auto f = m.find(facet, at); f != std::string::npos) {
      auto [limit, end] = quoted(m, f);
      if (end != std::string::npos) return std::string(words) + limit + got;
    }
  if (auto f = m.find("regular expression facet", at); f != std::string::npos) {
    // The pattern runs to the last quote: it may itself hold quotes.
    const std::size_t a = m.find('\'', f), b = m.rfind('\'');
    if (a != std::string::npos && b > a) return describePattern(m.substr(a + 1, b - a - 1)) + got;
  }
  if (m.find("enumeration", at) != std::string::npos) return "is not one of the allowed values" + got;
  return m;
}

}  // namespace ves::open
