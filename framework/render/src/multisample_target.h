#pragma once
// Anti-aliasing by multisampling: a 4-sample colour and depth framebuffer of
// VES's own, which the main camera draws into and which is resolved into the
// OSMesa context's buffer after the frame. llvmpipe shades once per pixel and
// keeps 4 coverage and depth samples, so edges are smoothed at about the cost
// of an unsmoothed frame (supersampling shades every sample). OSG's own
// multisampled camera attachment is refused by llvmpipe ("multisample FBO
// setup failed, FBO status = 0x8cd6"), while the same framebuffer made here
// is complete; hence the camera callbacks.
#include <osg/Camera>

namespace ves::render {

class MultisampleTarget : public osg::Referenced {
 public:
  static constexpr int kSamples = 4;  // llvmpipe's only multisample count
  MultisampleTarget(int width, int height) : width_(width), height_(height) {}

  // Draws `camera` (one drawing to the default framebuffer) into this target from now on.
  void attach(osg::Camera& camera);
  // False once the driver refused the framebuffer (the frame is then blank).
  bool complete() const { return complete_; }

 private:
  struct Bind;
  struct Resolve;
  unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
  int width_, height_;
  bool complete_ = true;
};

}  // namespace ves::render
