#include "multisample_target.h"

#include <osg/GL>
#include <osg/GLExtensions>
#include <osg/State>

#include "pixel_quads.h"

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
    // Colour in a multisampled texture, so one draw can resolve every changed
    // rectangle (a blit per rectangle stalls llvmpipe's threads each time).
    glGenTextures(1, &colour_);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, colour_);
    gl->glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, kSamples, GL_RGBA8, width_, height_, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    gl->glFramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D_MULTISAMPLE, colour_, 0);
    buffer(depth_, GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT_EXT);
    gl->glBindRenderbuffer(GL_RENDERBUFFER_EXT, 0);
    complete_ = gl->glCheckFramebufferStatus(GL_FRAMEBUFFER_EXT) == GL_FRAMEBUFFER_COMPLETE_EXT;
  }
  gl->glBindFramebuffer(GL_FRAMEBUFFER_EXT, fbo_);
}

namespace {

const char* kResolveVertex = R"(#version 130
void main() { gl_Position = gl_Vertex; }
)";
const char* kResolveFragment = R"(#version 130
#extension GL_ARB_texture_multisample : require
uniform sampler2DMS samples;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  gl_FragColor = (texelFetch(samples, p, 0) + texelFetch(samples, p, 1) + texelFetch(samples, p, 2) +
                  texelFetch(samples, p, 3)) * 0.25;
}
)";

}  // namespace

// False (and blits from then on) if the driver will not compile it.
bool MultisampleTarget::makeResolver(const osg::GLExtensions& gl) {
  resolverTried_ = true;
  const GLuint p = linkProgram(gl, kResolveVertex, kResolveFragment);
  if (!p) return false;
  GLint previous = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
  gl.glUseProgram(p);
  gl.glUniform1i(gl.glGetUniformLocation(p, "samples"), 0);
  gl.glUseProgram(static_cast<GLuint>(previous));
  resolver_ = p;
  return true;
}

// One quad per rectangle, drawn into the bound framebuffer; GL's state is
// put back as it was, since OSG tracks it.
void MultisampleTarget::resolveByDrawing(const osg::GLExtensions& gl, const std::vector<PixelRect>& rects) const {
  GLint program = 0, unit = 0, bound = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
  gl.glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D_MULTISAMPLE, &bound);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glViewport(0, 0, width_, height_);
  gl.glUseProgram(resolver_);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, colour_);
  drawPixelQuads(rects, width_, height_);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, static_cast<GLuint>(bound));
  gl.glUseProgram(static_cast<GLuint>(program));
  glPopAttrib();
  gl.glActiveTexture(static_cast<GLenum>(unit));
}

void MultisampleTarget::resolve(osg::RenderInfo& info, const std::vector<PixelRect>& rects) {
  const osg::GLExtensions* gl = info.getState()->get<osg::GLExtensions>();
  if (!resolverTried_) makeResolver(*gl);
  if (resolver_) {
    gl->glBindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
    resolveByDrawing(*gl, rects);
    return;
  }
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
