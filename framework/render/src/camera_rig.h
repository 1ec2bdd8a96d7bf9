#pragma once
// Where each camera looks from: view and projection matrices for the top,
// perspective (an orbit around the arena's centre) and follow views.
#include <osg/Matrixd>

#include "ves/plugin/simulation.h"
#include "ves/render/render_options.h"

namespace ves::render {

struct CameraPose {
  osg::Matrixd view, projection;
  double unitsPerPixel = 0;  // top view only: world units across one pixel (for the scale bar)
};

// Throws std::invalid_argument for a follow camera without its agent.
CameraPose cameraPose(const RenderOptions& options, const plugin::Simulation& sim);

}  // namespace ves::render
