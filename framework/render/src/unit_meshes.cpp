#include "unit_meshes.h"

#include <cmath>

namespace ves::render {
namespace {

// Triangles with per-vertex normals, drawn from vertex buffers.
osg::ref_ptr<osg::Geometry> meshOf(osg::Vec3Array* v, osg::Vec3Array* n, osg::DrawElementsUShort* idx) {
  auto g = osg::ref_ptr<osg::Geometry>(new osg::Geometry);
  g->setVertexArray(v);
  g->setNormalArray(n, osg::Array::BIND_PER_VERTEX);
  g->addPrimitiveSet(idx);
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  return g;
}

}  // namespace

// A unit cube centred on the origin, one normal per face, and on texture
// unit 0 each face's own coordinates, 0 to 1 across it (the shader draws
// the edges from them).
osg::ref_ptr<osg::Geometry> makeUnitBox() {
  auto v = new osg::Vec3Array;
  auto n = new osg::Vec3Array;
  auto t = new osg::Vec2Array;
  const osg::Vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const osg::Vec3& nn : normals) {
    // Two axes spanning the face.
    osg::Vec3 a = std::abs(nn.z()) > 0.5f ? osg::Vec3(1, 0, 0) : osg::Vec3(0, 0, 1);
    osg::Vec3 b = nn ^ a;
    const osg::Vec3 c = nn * 0.5f;
    a *= 0.5f;
    b *= 0.5f;
    v->push_back(c - a - b);
    v->push_back(c + a - b);
    v->push_back(c + a + b);
    v->push_back(c - a + b);
    for (int i = 0; i < 4; ++i) n->push_back(nn);
    for (osg::Vec2 c : {osg::Vec2(0, 0), osg::Vec2(1, 0), osg::Vec2(1, 1), osg::Vec2(0, 1)}) t->push_back(c);
  }
  auto idx = new osg::DrawElementsUShort(GL_TRIANGLES);
  for (unsigned short f = 0; f < 6; ++f) {
    const unsigned short o = f * 4;
    for (unsigned short i : {0, 1, 2, 0, 2, 3}) idx->push_back(static_cast<unsigned short>(o + i));
  }
  osg::ref_ptr<osg::Geometry> g = meshOf(v, n, idx);
  g->setTexCoordArray(0, t, osg::Array::BIND_PER_VERTEX);
  return g;
}

// A unit-diameter, unit-height cylinder about z, centred on the origin: sides
// with smooth normals, flat caps.
osg::ref_ptr<osg::Geometry> makeUnitCylinder() {
  constexpr int kSides = 24;
  auto v = new osg::Vec3Array;
  auto n = new osg::Vec3Array;
  auto idx = new osg::DrawElementsUShort(GL_TRIANGLES);
  for (int i = 0; i <= kSides; ++i) {  // side: pairs of bottom and top vertices
    const float a = 6.2831853f * static_cast<float>(i) / kSides;
    const osg::Vec3 r(0.5f * std::cos(a), 0.5f * std::sin(a), 0);
    v->push_back(r + osg::Vec3(0, 0, -0.5f));
    v->push_back(r + osg::Vec3(0, 0, 0.5f));
    n->push_back(r * 2);
    n->push_back(r * 2);
  }
  for (unsigned short i = 0; i < kSides; ++i) {
    const unsigned short b = static_cast<unsigned short>(2 * i);
    for (unsigned short k : {b, static_cast<unsigned short>(b + 2), static_cast<unsigned short>(b + 1),
                             static_cast<unsigned short>(b + 1), static_cast<unsigned short>(b + 2),
                             static_cast<unsigned short>(b + 3)})
      idx->push_back(k);
  }
  for (float z : {0.5f, -0.5f}) {  // caps: a centre and a ring each
    const unsigned short centre = static_cast<unsigned short>(v->size());
    v->push_back(osg::Vec3(0, 0, z));
    n->push_back(osg::Vec3(0, 0, z * 2));
    for (int i = 0; i < kSides; ++i) {
      const float a = 6.2831853f * static_cast<float>(i) / kSides;
      v->push_back(osg::Vec3(0.5f * std::cos(a), 0.5f * std::sin(a), z));
      n->push_back(osg::Vec3(0, 0, z * 2));
    }
    for (unsigned short i = 0; i < kSides; ++i) {
      const unsigned short a = static_cast<unsigned short>(centre + 1 + i);
      const unsigned short b = static_cast<unsigned short>(centre + 1 + (i + 1) % kSides);
      idx->push_back(centre);
      idx->push_back(z > 0 ? a : b);
      idx->push_back(z > 0 ? b : a);
    }
  }
  return meshOf(v, n, idx);
}

}  // namespace ves::render
