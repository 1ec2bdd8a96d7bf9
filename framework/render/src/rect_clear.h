#pragma once
// Clears the changed rectangles (colour and depth) with one draw of a quad
// per rectangle. A scissored glClear is no clear to Mesa: its state tracker
// draws a quad for it, saving and restoring the pipeline's state around each,
// so thirty rectangles cost thirty state swaps; one draw with its own
// small program costs one.
#include <osg/GLExtensions>
#include <osg/RenderInfo>
#include <osg/Vec4>
#include <vector>

#include "dirty_rects.h"

namespace ves::render {

class RectClear : public osg::Referenced {
 public:
  RectClear(int width, int height) : width_(width), height_(height) {}
  // Clears `rects` of the bound framebuffer to `colour` and depth 1, leaving
  // GL's state as it was (OSG tracks it); by glClear if the driver will not
  // compile the program.
  void operator()(osg::RenderInfo& info, const std::vector<PixelRect>& rects, const osg::Vec4& colour);

 private:
  bool makeProgram(const osg::GLExtensions& gl);  // false (and glClear from then on) if it will not link
  void clearOneByOne(const std::vector<PixelRect>& rects, const osg::Vec4& colour) const;
  unsigned program_ = 0;
  int colourAt_ = -1;
  bool tried_ = false;
  int width_, height_;
};

}  // namespace ves::render
