#pragma once
// Per-pixel shading for the 3-D scene: a key light and ambient, Blinn-Phong,
// and (in the perspective and follow views) the shadow map's lookup. One GLSL
// program for boxes and floor; `ves_vertexColour` picks the colour source,
// `ves_edgeWidth` (pixels, 0: none) darkens a band along each face's border
// from the face coordinates on texture unit 0 (the unit box has them).
#include <osg/LightSource>
#include <osg/Program>

namespace ves::render {

// The program for the shadowed scene (with the shadow lookup) or a plain one.
osg::ref_ptr<osg::Program> shadingProgram(bool shadows);
// The key light, high in the south-west, as a directional light (light 0).
osg::ref_ptr<osg::LightSource> keyLight();
// Texture unit the shadow map is bound to (unit 0 is left for base textures).
inline constexpr unsigned kShadowUnit = 1;

}  // namespace ves::render
