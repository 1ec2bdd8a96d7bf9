#include "multisample_target.h"

#include <osg/GL>
#include <osg/GLExtensions>
#include <osg/State>

namespace ves::render {

void MultisampleTarget::bind(osg::RenderInfo& info) {
  const osg::GLExtensions* gl = info.getState()->get<osg::GLExtensions>();
  if (!fbo_) {
    gl->glGenFramebuffers(1, &fbo_);
    gl->glBindFramebuffer(GL_FRAMEBUFFER_EXT, fbo_);
    auto buffer = [&](GLuint& id, GLenum format, GLenum attachment) {
      gl->glGenRenderbuffers(1, &id);
      gl->glBindRenderbuffer(GL_RENDERBUFFER_EXT, id);
      gl->glRenderbufferStorageMultisample(GL_RENDERBUFFER_EXT, kSamples, format, width_, height_);
      gl->glFramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, attachment, GL_RENDERBUFFER_EXT, id);
    };
    buffer(colour_, GL_RGBA8, GL_COLOR_ATTACHMENT0_EXT);
    buffer(depth_, GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT_EXT);
    gl->glBindRenderbuffer(GL_RENDERBUFFER_EXT, 0);
    complete_ = gl->glCheckFramebufferStatus(GL_FRAMEBUFFER_EXT) == GL_FRAMEBUFFER_COMPLETE_EXT;
  }
  gl->glBindFramebuffer(GL_FRAMEBUFFER_EXT, fbo_);
}

void MultisampleTarget::resolve(osg::RenderInfo& info, const std::vector<PixelRect>& rects) const {
  const osg::GLExtensions* gl = info.getState()->get<osg::GLExtensions>();
  gl->glBindFramebuffer(GL_READ_FRAMEBUFFER_EXT, fbo_);
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER_EXT, 0);
  glPushAttrib(GL_SCISSOR_BIT);  // a blit is clipped by the scissor the last pass left on
  glDisable(GL_SCISSOR_TEST);
  for (const PixelRect& r : rects)
    gl->glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glPopAttrib();
  gl->glBindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
}

}  // namespace ves::render
