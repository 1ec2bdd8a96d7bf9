#include "ves/render/render_options.h"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <stdexcept>

#include "ves/plugin/world_plugin.h"

namespace ves::render {
namespace {

// A whole number of at most 9 digits (fits an int), or nullopt.
bool whole(std::string_view s, int& out) {
  if (s.empty() || s.size() > 9) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

bool real(std::string_view s, double& out) {
  if (s.empty() || s.size() > 24) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && out == out;
}

void orbit(CameraSpec& c, const std::string& text, std::string_view params) {
  std::stringstream ss{std::string(params)};
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    double v = 0;
    if (eq == std::string::npos || !real(std::string_view(item).substr(eq + 1), v))
      throw std::invalid_argument("camera '" + text + "': expected az=DEGREES, el=DEGREES, dist=LENGTH or zoom=FACTOR, got '" + item + "'");
    if (key == "az") {
      if (v < -360 || v > 360) throw std::invalid_argument("camera '" + text + "': az must be between -360 and 360");
      c.azimuth = v;
    } else if (key == "el") {
      if (v < 1 || v > 90) throw std::invalid_argument("camera '" + text + "': el must be between 1 and 90");
      c.elevation = v;
    } else if (key == "zoom") {
      if (v < 0.05 || v > 50) throw std::invalid_argument("camera '" + text + "': zoom must be between 0.05 and 50");
      c.zoom = v;
    } else if (key == "dist") {
      if (v <= 0 || v > 1e6) throw std::invalid_argument("camera '" + text + "': dist must be above 0 and at most 1e6");
      c.distance = v;
    } else {
      throw std::invalid_argument("camera '" + text + "': unknown '" + key + "' (az, el, dist, zoom)");
    }
  }
}

AgentChoice choice(const std::string& item, std::string_view rest) {
  AgentChoice c;
  if (rest.empty()) {
    c.who = AgentChoice::Who::all;
  } else if (whole(rest, c.agent)) {
    c.who = AgentChoice::Who::one;
  } else {
    throw std::invalid_argument("overlay '" + item + "': expected an agent number after ':'");
  }
  return c;
}

}  // namespace

CameraSpec CameraSpec::parse(const std::string& text) {
  CameraSpec c;
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const std::string_view rest = colon == std::string::npos ? std::string_view() : std::string_view(text).substr(colon + 1);
  if (kind == "top" && colon == std::string::npos) {
    c.kind = Kind::top;
  } else if (kind == "perspective") {
    c.kind = Kind::perspective;
    if (colon != std::string::npos) orbit(c, text, rest);
  } else if (kind == "follow") {
    c.kind = Kind::follow;
    if (colon != std::string::npos && !whole(rest, c.agent))
      throw std::invalid_argument("camera '" + text + "': expected follow:AGENT, an agent number");
  } else {
    throw std::invalid_argument("camera '" + text + "' is not top, perspective[:az=..,el=..,dist=..], follow or follow:AGENT");
  }
  return c;
}

void RenderOptions::parseOverlays(const std::string& list) {
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto colon = item.find(':');
    const std::string name = item.substr(0, colon);
    const std::string_view rest = colon == std::string::npos ? std::string_view() : std::string_view(item).substr(colon + 1);
    const bool bare = colon == std::string::npos;
    if (name == "ids" && bare) ids = true;
    else if (name == "legend" && bare) legend = true;
    else if (name == "rays") rays = choice(item, rest);
    else if (name == "forces") forces = choice(item, rest);
    else if (name == "trails") {
      trail = 120;
      if (!bare && (!whole(rest, trail) || trail < 2 || trail > 100000))
        throw std::invalid_argument("overlay '" + item + "': trails:K keeps K positions, 2 to 100000");
    } else if (bare && !name.empty() && std::all_of(name.begin(), name.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '-'; })) {
      if (std::find(worldOverlays.begin(), worldOverlays.end(), name) == worldOverlays.end()) worldOverlays.push_back(name);
    } else if (!item.empty()) {
      throw std::invalid_argument("overlay '" + item + "' is not ids, legend, rays[:N], forces[:N], trails[:K] or one the world draws");
    }
  }
}

void RenderOptions::checkWorldOverlays(const plugin::WorldPlugin& world, const std::string& worldName) const {
  const std::vector<plugin::VisualOverlay> offered = world.overlays();
  for (const std::string& asked : worldOverlays) {
    if (std::any_of(offered.begin(), offered.end(), [&](const plugin::VisualOverlay& o) { return o.name == asked; })) continue;
    std::string names;
    for (const plugin::VisualOverlay& o : offered) names += ", " + o.name;
    throw std::invalid_argument("overlay '" + asked + "' is not ids, legend, rays[:N], forces[:N], trails[:K] or one world '" +
                                worldName + "' draws" + (names.empty() ? " (it draws none)" : " (" + names.substr(2) + ")"));
  }
}

void RenderOptions::setMsaa(int samples) {
  if (samples != 0 && samples != 2 && samples != 4 && samples != 8)
    throw std::invalid_argument("msaa " + std::to_string(samples) + ": expected 0, 2, 4 or 8 samples");
  msaa = samples;
}

void RenderOptions::setSize(int w, int h) {
  if (w < 16 || h < 16 || w > 8192 || h > 8192)
    throw std::invalid_argument("image size must be between 16x16 and 8192x8192");
  width = w;
  height = h;
}

}  // namespace ves::render
