#include "ves/plugin/plugin_state.h"

#include "ves/core/entity.h"
#include "ves/plugin/sensor.h"

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace ves::plugin {
namespace {

[[noreturn]] void bad(std::string_view key, const char* what) {
  throw std::runtime_error("state value '" + std::string(key) + "' is not " + what);
}

}  // namespace

std::string exactReal(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

double parseExactReal(std::string_view what, const std::string& s) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || errno == ERANGE) bad(what, "a real number");
  return v;
}

void PluginState::put(std::string_view key, double v) { add(key, exactReal(v)); }
void PluginState::put(std::string_view key, std::int64_t v) { add(key, std::to_string(v)); }
void PluginState::put(std::string_view key, std::uint64_t v) { add(key, std::to_string(v)); }
void PluginState::put(std::string_view key, bool v) { add(key, v ? "true" : "false"); }
void PluginState::put(std::string_view key, const std::string& v) { add(key, v); }
void PluginState::put(std::string_view key, core::Vec2 v) { add(key, exactReal(v.x) + " " + exactReal(v.y)); }
void PluginState::put(std::string_view key, const core::Rng& r) {
  std::string s;
  for (std::uint64_t w : r.state()) s += (s.empty() ? "" : " ") + std::to_string(w);
  add(key, s);
}

void PluginState::add(std::string_view key, std::string value) {
  // The first of two equal keys is the one read, as before the index.
  byKey_.try_emplace(std::string(key), entries_.size());
  entries_.emplace_back(key, std::move(value));
}

const std::string& PluginState::raw(std::string_view key) const {
  if (const auto at = byKey_.find(key); at != byKey_.end()) return entries_[at->second].second;
  throw std::runtime_error("state value '" + std::string(key) + "' is missing");
}

bool PluginState::has(std::string_view key) const { return byKey_.find(key) != byKey_.end(); }

double PluginState::real(std::string_view key) const { return parseExactReal(key, raw(key)); }

std::int64_t PluginState::integer(std::string_view key) const {
  const std::string& s = raw(key);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE) bad(key, "a whole number");
  return v;
}

std::uint64_t PluginState::natural(std::string_view key) const {
  const std::string& s = raw(key);
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (s.empty() || s[0] == '-' || *end != '\0' || errno == ERANGE) bad(key, "a natural number");
  return v;
}

bool PluginState::boolean(std::string_view key) const {
  const std::string& s = raw(key);
  if (s == "true") return true;
  if (s == "false") return false;
  bad(key, "true or false");
}

const std::string& PluginState::text(std::string_view key) const { return raw(key); }

std::uint32_t PluginState::entity(std::string_view key) const {
  const std::uint64_t v = natural(key);
  if (v != core::kNoEntity && v >= entities_) bad(key, "an entity of this world");
  return static_cast<std::uint32_t>(v);
}

core::Vec2 PluginState::vec2(std::string_view key) const {
  const std::string& s = raw(key);
  const auto sp = s.find(' ');
  if (sp == std::string::npos) bad(key, "two real numbers");
  return {parseExactReal(key, s.substr(0, sp)), parseExactReal(key, s.substr(sp + 1))};
}

void PluginState::rng(std::string_view key, core::Rng& into) const {
  std::istringstream in(raw(key));
  std::array<std::uint64_t, 4> w{};
  for (auto& x : w)
    if (!(in >> x)) bad(key, "a random stream's state");
  into.setState(w);
}

void PluginState::putFlags(std::string_view key, const std::vector<char>& flags) {
  std::string text(flags.size(), '0');
  for (std::size_t i = 0; i < flags.size(); ++i) text[i] = flags[i] ? '1' : '0';
  put(key, text);
}

std::vector<char> PluginState::flags(std::string_view key, std::size_t count) const {
  const std::string& text = raw(key);
  if (text.size() != count || text.find_first_not_of("01") != std::string::npos)
    bad(key, (std::to_string(count) + " flags (0 or 1)").c_str());
  std::vector<char> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = text[i] == '1';
  return out;
}

void saveRays(PluginState& s, std::span<const RayReading> rays) {
  s.put("rays", static_cast<std::uint64_t>(rays.size()));
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayReading& r = rays[i];
    const std::string k = "ray" + std::to_string(i) + ".";
    s.put(k + "origin", r.origin);
    s.put(k + "direction", r.direction);
    s.put(k + "range", r.range);
    s.put(k + "hit", static_cast<std::uint64_t>(r.hit.entity));
    s.put(k + "distance", r.hit.distance);
    s.put(k + "point", r.hit.point);
    s.put(k + "group", r.group);
  }
}

std::vector<std::uint32_t> entityList(const PluginState& s, std::string_view key) {
  std::vector<std::uint32_t> ids = idList(s.text(key));
  for (std::uint32_t id : ids)
    if (id != core::kNoEntity && id >= s.entityCount()) bad(key, "a list of this world's entities");
  return ids;
}

void loadRays(const PluginState& s, std::span<RayReading> rays) {
  if (s.natural("rays") != rays.size()) throw std::runtime_error("state value 'rays' does not match the sensor's ray count");
  for (std::size_t i = 0; i < rays.size(); ++i) {
    RayReading& r = rays[i];
    const std::string k = "ray" + std::to_string(i) + ".";
    r.origin = s.vec2(k + "origin");
    r.direction = s.vec2(k + "direction");
    r.range = s.real(k + "range");
    r.hit.entity = s.entity(k + "hit");
    r.hit.distance = s.real(k + "distance");
    r.hit.point = s.vec2(k + "point");
    r.group = static_cast<int>(s.integer(k + "group"));
  }
}

std::string idList(const std::vector<std::uint32_t>& ids) {
  std::string out;
  for (std::uint32_t id : ids) out += (out.empty() ? "" : " ") + std::to_string(id);
  return out;
}

std::vector<std::uint32_t> idList(const std::string& text) {
  std::vector<std::uint32_t> out;
  std::istringstream in(text);
  std::uint64_t v = 0;
  while (in >> v) out.push_back(static_cast<std::uint32_t>(v));
  if (!in.eof()) throw std::runtime_error("a list of entities is not whole numbers");
  return out;
}

}  // namespace ves::plugin
