#include "multisample_target.h"

#include <osg/GLExtensions>

namespace ves::render {

// Before the main camera draws (after the shadow map's pass, which binds its
// own framebuffer): made on first use, since it needs the context, then bound.
struct MultisampleTarget::Bind : osg::Camera::DrawCallback {
  explicit Bind(MultisampleTarget* t) : target(t) {}
  void operator()(osg::RenderInfo& info) const override {
    MultisampleTarget& t = *target;
    const osg::GLExtensions* gl = info.getState()->get<osg::GLExtensions>();
    if (!t.fbo_) {
      gl->glGenFramebuffers(1, &t.fbo_);
      gl->glBindFramebuffer(GL_FRAMEBUFFER_EXT, t.fbo_);
      auto buffer = [&](GLuint& id, GLenum format, GLenum attachment) {
        gl->glGenRenderbuffers(1, &id);
        gl->glBindRenderbuffer(GL_RENDERBUFFER_EXT, id);
        gl->glRenderbufferStorageMultisample(GL_RENDERBUFFER_EXT, kSamples, format, t.width_, t.height_);
        gl->glFramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, attachment, GL_RENDERBUFFER_EXT, id);
      };
      buffer(t.colour_, GL_RGBA8, GL_COLOR_ATTACHMENT0_EXT);
      buffer(t.depth_, GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT_EXT);
      gl->glBindRenderbuffer(GL_RENDERBUFFER_EXT, 0);
      t.complete_ = gl->glCheckFramebufferStatus(GL_FRAMEBUFFER_EXT) == GL_FRAMEBUFFER_COMPLETE_EXT;
    }
    gl->glBindFramebuffer(GL_FRAMEBUFFER_EXT, t.fbo_);
  }
  osg::ref_ptr<MultisampleTarget> target;
};

// After the frame: the samples averaged into the context's own buffer (which
// OSMesa keeps in memory), and the default framebuffer bound again, as OSG
// believes it is.
struct MultisampleTarget::Resolve : osg::Camera::DrawCallback {
  explicit Resolve(MultisampleTarget* t) : target(t) {}
  void operator()(osg::RenderInfo& info) const override {
    const MultisampleTarget& t = *target;
    const osg::GLExtensions* gl = info.getState()->get<osg::GLExtensions>();
    gl->glBindFramebuffer(GL_READ_FRAMEBUFFER_EXT, t.fbo_);
    gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER_EXT, 0);
    gl->glBlitFramebuffer(0, 0, t.width_, t.height_, 0, 0, t.width_, t.height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl->glBindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
  }
  osg::ref_ptr<MultisampleTarget> target;
};

void MultisampleTarget::attach(osg::Camera& camera) {
  camera.setPreDrawCallback(new Bind(this));
  camera.setFinalDrawCallback(new Resolve(this));
}

}  // namespace ves::render
