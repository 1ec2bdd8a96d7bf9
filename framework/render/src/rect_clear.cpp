#include "rect_clear.h"

#include <osg/GL>
#include <osg/State>

#include "pixel_quads.h"

namespace ves::render {

namespace {

// At the far plane (depth 1 with glDepthRange 0..1), drawn over whatever is there.
const char* kVertex = R"(#version 120
void main() { gl_Position = vec4(gl_Vertex.xy, 1.0, 1.0); }
)";
const char* kFragment = R"(#version 120
uniform vec4 colour;
void main() { gl_FragColor = colour; }
)";

}  // namespace

bool RectClear::makeProgram(const osg::GLExtensions& gl) {
  tried_ = true;
  program_ = linkProgram(gl, kVertex, kFragment);
  if (program_) colourAt_ = gl.glGetUniformLocation(program_, "colour");
  return program_ != 0;
}

void RectClear::clearOneByOne(const std::vector<PixelRect>& rects, const osg::Vec4& colour) const {
  glPushAttrib(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_SCISSOR_BIT);
  glEnable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(colour.r(), colour.g(), colour.b(), colour.a());
  glClearDepth(1.0);
  for (const PixelRect& r : rects) {
    glScissor(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  glPopAttrib();
}

void RectClear::operator()(osg::RenderInfo& info, const std::vector<PixelRect>& rects, const osg::Vec4& colour) {
  if (rects.empty()) return;
  const osg::GLExtensions* gl = info.getState()->get<osg::GLExtensions>();
  if (!tried_) makeProgram(*gl);
  if (!program_) {
    clearOneByOne(rects, colour);
    return;
  }
  GLint program = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_TRUE);
  glDepthRange(0, 1);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glViewport(0, 0, width_, height_);
  gl->glUseProgram(program_);
  gl->glUniform4f(colourAt_, colour.r(), colour.g(), colour.b(), colour.a());
  drawPixelQuads(rects, width_, height_);
  gl->glUseProgram(static_cast<GLuint>(program));
  glPopAttrib();
}

}  // namespace ves::render
