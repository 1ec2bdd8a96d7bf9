#include "shading.h"

#include <string>

namespace ves::render {
namespace {

const char* kVertex = R"(
varying vec3 vesNormal;
varying vec3 vesEye;
varying vec4 vesColour;
varying vec2 vesFace;
void main() {
  vesFace = gl_MultiTexCoord0.xy;
  vec4 eye = gl_ModelViewMatrix * gl_Vertex;
  vesEye = eye.xyz;
  vesNormal = gl_NormalMatrix * gl_Normal;
  vesColour = gl_Color;
#ifdef VES_SHADOWS
  // The shadow map's eye-linear texgen, done here (a vertex shader replaces it).
  gl_TexCoord[1] = vec4(dot(eye, gl_EyePlaneS[1]), dot(eye, gl_EyePlaneT[1]), dot(eye, gl_EyePlaneR[1]),
                        dot(eye, gl_EyePlaneQ[1]));
#endif
  gl_Position = ftransform();
}
)";

const char* kFragment = R"(
varying vec3 vesNormal;
varying vec3 vesEye;
varying vec4 vesColour;
varying vec2 vesFace;
uniform bool ves_vertexColour;
uniform vec4 ves_colour;      // the colour when not the vertices'
uniform float ves_edgeWidth;  // pixels of a dark band along each face's border (0: none)
#ifdef VES_SHADOWS
uniform sampler2DShadow osgShadow_shadowTexture;
uniform vec2 osgShadow_ambientBias;
#endif
void main() {
  vec4 base = ves_vertexColour ? vesColour : ves_colour;
  if (ves_edgeWidth > 0.0) {
    // Box edges drawn in the faces, not as lines: pixels to the nearest
    // border of this face, and the band's coverage of this pixel. A face
    // only a few pixels across keeps most of its colour: its band is at
    // most an eighth of it.
    vec2 across = 1.0 / max(fwidth(vesFace), vec2(1e-6));
    vec2 d = min(vesFace, 1.0 - vesFace) * across;
    vec2 band = min(vec2(ves_edgeWidth), 0.125 * across);
    vec2 cover = clamp(band + 0.5 - d, 0.0, 1.0);
    float edge = max(cover.x, cover.y);
    base.rgb = mix(base.rgb, vec3(0.12, 0.12, 0.14), edge);
  }
  vec3 n = normalize(vesNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 l = normalize(gl_LightSource[0].position.xyz);
  float diffuse = max(dot(n, l), 0.0);
  vec3 h = normalize(l - normalize(vesEye));
  float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), 40.0) * 0.18 : 0.0;
  float lit = 1.0;
#ifdef VES_SHADOWS
  lit = shadow2DProj(osgShadow_shadowTexture, gl_TexCoord[1]).r;
#endif
  vec3 c = base.rgb * (0.42 + 0.58 * diffuse * lit) + vec3(specular * lit);
  gl_FragColor = vec4(c, base.a);
}
)";

}  // namespace

osg::ref_ptr<osg::Program> shadingProgram(bool shadows) {
  const std::string head = shadows ? "#version 120\n#define VES_SHADOWS 1\n" : "#version 120\n";
  auto p = osg::ref_ptr<osg::Program>(new osg::Program);
  p->addShader(new osg::Shader(osg::Shader::VERTEX, head + kVertex));
  p->addShader(new osg::Shader(osg::Shader::FRAGMENT, head + kFragment));
  return p;
}

osg::ref_ptr<osg::LightSource> keyLight() {
  auto source = osg::ref_ptr<osg::LightSource>(new osg::LightSource);
  osg::Light* light = source->getLight();
  light->setLightNum(0);
  light->setPosition(osg::Vec4(-0.45f, -0.7f, 1.0f, 0.0f));  // directional: w = 0
  light->setAmbient(osg::Vec4(0.4f, 0.4f, 0.4f, 1));
  light->setDiffuse(osg::Vec4(0.9f, 0.9f, 0.88f, 1));
  light->setSpecular(osg::Vec4(0.3f, 0.3f, 0.3f, 1));
  return source;
}

}  // namespace ves::render
