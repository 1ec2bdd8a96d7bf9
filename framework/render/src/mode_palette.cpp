#include "ves/render/mode_palette.h"

#include <array>
#include <utility>

#include "ves/core/rng.h"

namespace ves::render {

namespace {
// Paul Tol's "bright" scheme: distinct for the colour-blind too.
constexpr std::array<std::pair<std::string_view, core::Colour>, 8> kKnown = {{
      {"search", {0.27f, 0.47f, 0.67f, 1}},   // blue
      {"fetch", {0.93f, 0.47f, 0.20f, 1}},    // orange
      {"carry", {0.13f, 0.53f, 0.20f, 1}},    // green
      {"build", {0.67f, 0.20f, 0.47f, 1}},    // purple
      {"wander", {0.40f, 0.80f, 0.93f, 1}},   // cyan
      {"escape", {0.80f, 0.20f, 0.07f, 1}},   // red
      {"straight", {0.80f, 0.73f, 0.27f, 1}},  // the diffusion controller's: yellow, not search's blue,
      {"turn", {0.93f, 0.40f, 0.47f, 1}},      // so builders and wanderers in one world differ
}};
// For other modes: none near a known one or another (Tol's "muted" and "dark").
constexpr std::array<core::Colour, 8> kDistinct = {{{0.60f, 0.87f, 0.67f, 1},   // mint
                                                     {0.20f, 0.75f, 0.55f, 1},   // sea green
                                                     {0.53f, 0.13f, 0.33f, 1},   // wine
                                                     {0.60f, 0.60f, 0.20f, 1},   // olive
                                                     {0.20f, 0.13f, 0.53f, 1},   // indigo
                                                     {0.47f, 0.47f, 0.47f, 1},   // grey
                                                     {0.45f, 0.30f, 0.15f, 1},   // brown
                                                     {0.10f, 0.10f, 0.10f, 1}}};  // near black
const core::Colour* known(std::string_view mode) {
  for (const auto& [name, colour] : kKnown)
    if (name == mode) return &colour;
  return nullptr;
}
}  // namespace

core::Colour ModePalette::colour(const std::string& mode) {
  if (const core::Colour* c = known(mode)) return *c;
  if (auto it = assigned_.find(mode); it != assigned_.end()) return it->second;
  const core::Colour c = next_ < kDistinct.size() ? kDistinct[next_++] : modeColour(mode);
  assigned_.emplace(mode, c);
  return c;
}

core::Colour modeColour(std::string_view mode) {
  if (const core::Colour* c = known(mode)) return *c;
  static constexpr std::array<core::Colour, 6> kOther = {{{0.80f, 0.73f, 0.27f, 1},
                                                          {0.47f, 0.47f, 0.47f, 1},
                                                          {0.60f, 0.30f, 0.70f, 1},
                                                          {0.20f, 0.60f, 0.60f, 1},
                                                          {0.85f, 0.55f, 0.55f, 1},
                                                          {0.55f, 0.65f, 0.25f, 1}}};
  return kOther[core::hashString(mode) % kOther.size()];
}

core::Colour groupTint(core::Colour c, int group) {
  if (group <= 0) return c;
  static const core::Colour hues[] = {{0.0f, 0.75f, 0.85f, 1}, {0.85f, 0.2f, 0.85f, 1}, {0.95f, 0.75f, 0.0f, 1},
                                      {0.2f, 0.35f, 0.95f, 1}, {0.5f, 0.85f, 0.2f, 1}, {0.95f, 0.45f, 0.3f, 1}};
  const core::Colour& h = hues[static_cast<std::size_t>(group - 1) % std::size(hues)];
  const float t = 0.55f;
  return {c.r * (1 - t) + h.r * t, c.g * (1 - t) + h.g * t, c.b * (1 - t) + h.b * t, c.a};
}

}  // namespace ves::render
