#include "ves/render/mode_palette.h"

#include <array>
#include <utility>

#include "ves/core/rng.h"

namespace ves::render {

core::Colour modeColour(std::string_view mode) {
  // Paul Tol's "bright" scheme: distinct for the colour-blind too.
  static constexpr std::array<std::pair<std::string_view, core::Colour>, 8> kKnown = {{
      {"search", {0.27f, 0.47f, 0.67f, 1}},   // blue
      {"fetch", {0.93f, 0.47f, 0.20f, 1}},    // orange
      {"carry", {0.13f, 0.53f, 0.20f, 1}},    // green
      {"build", {0.67f, 0.20f, 0.47f, 1}},    // purple
      {"wander", {0.40f, 0.80f, 0.93f, 1}},   // cyan
      {"escape", {0.80f, 0.20f, 0.07f, 1}},   // red
      {"straight", {0.27f, 0.47f, 0.67f, 1}},  // the diffusion controller's
      {"turn", {0.93f, 0.40f, 0.47f, 1}},
  }};
  for (const auto& [name, colour] : kKnown)
    if (name == mode) return colour;
  static constexpr std::array<core::Colour, 6> kOther = {{{0.80f, 0.73f, 0.27f, 1},
                                                          {0.47f, 0.47f, 0.47f, 1},
                                                          {0.60f, 0.30f, 0.70f, 1},
                                                          {0.20f, 0.60f, 0.60f, 1},
                                                          {0.85f, 0.55f, 0.55f, 1},
                                                          {0.55f, 0.65f, 0.25f, 1}}};
  return kOther[core::hashString(mode) % kOther.size()];
}

}  // namespace ves::render
