#pragma once
// Drawing over rectangles of pixels with a small program of VES's own, past
// OSG (what the resolve and the clear of changed rectangles do): the
// program's making, and the quads.
#include <osg/GLExtensions>
#include <vector>

#include "dirty_rects.h"

namespace ves::render {

// The linked program, or 0 if the driver will not compile or link it.
unsigned linkProgram(const osg::GLExtensions& gl, const char* vertex, const char* fragment);

// One quad per rectangle, in normalised device coordinates of a
// width x height viewport, in one glBegin/glEnd.
void drawPixelQuads(const std::vector<PixelRect>& rects, int width, int height);

}  // namespace ves::render
