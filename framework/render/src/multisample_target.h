#pragma once
// Anti-aliasing by multisampling: a 4-sample colour and depth framebuffer of
// VES's own, which the main camera draws into and which is resolved into the
// OSMesa context's buffer after the frame. llvmpipe shades once per pixel and
// keeps 4 coverage and depth samples, so edges are smoothed at about the cost
// of an unsmoothed frame (supersampling shades every sample). OSG's own
// multisampled camera attachment is refused by llvmpipe ("multisample FBO
// setup failed, FBO status = 0x8cd6"), while the same framebuffer made here
// is complete; hence binding and resolving from the camera's callbacks.
#include <osg/GLExtensions>
#include <osg/RenderInfo>
#include <vector>

#include "dirty_rects.h"

namespace ves::render {

class MultisampleTarget : public osg::Referenced {
 public:
  static constexpr int kSamples = 4;  // llvmpipe's only multisample count
  MultisampleTarget(int width, int height) : width_(width), height_(height) {}

  // Binds the target (made on first use: it needs the context); from a
  // camera's pre-draw callback, after the shadow map's pass.
  void bind(osg::RenderInfo& info);
  // Averages the samples of `rects` into the default framebuffer (OSMesa's
  // buffer) and binds that again, as OSG believes it is.
  void resolve(osg::RenderInfo& info, const std::vector<PixelRect>& rects);
  // False once the driver refused the framebuffer (the frame is then blank).
  bool complete() const { return complete_; }

 private:
  bool makeResolver(const osg::GLExtensions& gl);
  void resolveByDrawing(const osg::GLExtensions& gl, const std::vector<PixelRect>& rects) const;
  unsigned fbo_ = 0, colour_ = 0, depth_ = 0;  // colour_: a multisampled texture, read by the resolver
  unsigned resolver_ = 0;                        // the program averaging a pixel's samples (0: blits)
  bool resolverTried_ = false;
  int width_, height_;
  bool complete_ = true;
};

}  // namespace ves::render
