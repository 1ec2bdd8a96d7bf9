#include "pixel_quads.h"

#include <osg/GL>

namespace ves::render {

unsigned linkProgram(const osg::GLExtensions& gl, const char* vertex, const char* fragment) {
  auto compile = [&](GLenum kind, const char* source) {
    const GLuint s = gl.glCreateShader(kind);
    gl.glShaderSource(s, 1, &source, nullptr);
    gl.glCompileShader(s);
    GLint ok = 0;
    gl.glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    return ok ? s : 0u;
  };
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  if (!vs || !fs) return 0;
  const GLuint p = gl.glCreateProgram();
  gl.glAttachShader(p, vs);
  gl.glAttachShader(p, fs);
  gl.glLinkProgram(p);
  GLint ok = 0;
  gl.glGetProgramiv(p, GL_LINK_STATUS, &ok);
  return ok ? p : 0u;
}

void drawPixelQuads(const std::vector<PixelRect>& rects, int width, int height) {
  glBegin(GL_QUADS);
  for (const PixelRect& r : rects) {
    const float x0 = 2.0f * float(r.x0) / float(width) - 1, x1 = 2.0f * float(r.x1) / float(width) - 1;
    const float y0 = 2.0f * float(r.y0) / float(height) - 1, y1 = 2.0f * float(r.y1) / float(height) - 1;
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
  }
  glEnd();
}

}  // namespace ves::render
