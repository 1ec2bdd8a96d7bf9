#pragma once
// A scenario's <render> element as defaults for its pictures: camera, size,
// every, overlays, msaa, shadows. Command-line options override each one.
#include <cstdint>

#include "ves/open/scenario.h"
#include "ves/render/render_options.h"

namespace ves::render {

struct RenderSettings {
  RenderOptions look;
  std::uint64_t every = 1;  // render every K frames
};

// Throws open::DocumentError at the <render> element for a value the schema
// lets through but the renderer cannot take (a camera's orbit out of range...).
RenderSettings renderSettings(const open::Scenario& scenario);

}  // namespace ves::render
