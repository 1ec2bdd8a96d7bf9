#include "ves/render/eye_view.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "osmesa_context.h"

namespace ves::render {
namespace {

// Entity id + 1 in the red, green and blue bytes; black is nothing.
osg::Vec4 idColour(core::EntityId id) {
  const std::uint32_t v = static_cast<std::uint32_t>(id) + 1;
  return {(v & 0xff) / 255.0f, ((v >> 8) & 0xff) / 255.0f, ((v >> 16) & 0xff) / 255.0f, 1};
}

osg::ref_ptr<osg::Geometry> unitBox(const osg::Vec4& colour) {
  // A unit cube centred at the origin: 6 faces, 2 triangles each.
  static const float c[8][3] = {{-.5f, -.5f, -.5f}, {.5f, -.5f, -.5f}, {.5f, .5f, -.5f}, {-.5f, .5f, -.5f},
                                {-.5f, -.5f, .5f},  {.5f, -.5f, .5f},  {.5f, .5f, .5f},  {-.5f, .5f, .5f}};
  static const unsigned short f[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                       1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  for (const auto& p : c) v->push_back({p[0], p[1], p[2]});
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(v.get());
  osg::ref_ptr<osg::Vec4Array> col = new osg::Vec4Array;
  col->push_back(colour);
  g->setColorArray(col.get(), osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(new osg::DrawElementsUShort(GL_TRIANGLES, 36, f));
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  return g;
}

}  // namespace

struct EyeView::Impl {
  int width, height;
  double fov, range;
  osg::ref_ptr<osgViewer::Viewer> viewer;
  osg::ref_ptr<OsmesaContext> context;
  osg::ref_ptr<osg::Image> target;
  osg::ref_ptr<osg::Group> root;
  std::vector<osg::ref_ptr<osg::MatrixTransform>> things;  // by entity id
  std::vector<core::Footprint> placed;                     // where each was drawn last
  std::vector<char> shownLast;
  std::vector<core::EntityId> ids;
};

EyeView::EyeView(int width, int height, double fov, double range) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.width = width;
  m.height = height;
  m.fov = fov;
  m.range = range;
  m.context = new OsmesaContext(width, height);
  m.root = new osg::Group;
  osg::StateSet* ss = m.root->getOrCreateStateSet();
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  ss->setMode(GL_BLEND, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::ON);
  ss->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
  m.viewer = new osgViewer::Viewer;
  m.viewer->setThreadingModel(osgViewer::Viewer::SingleThreaded);
  m.viewer->setKeyEventSetsDone(0);
  osg::Camera* cam = m.viewer->getCamera();
  cam->setGraphicsContext(m.context.get());
  cam->setViewport(0, 0, width, height);
  cam->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  m.target = new osg::Image;
  m.target->allocateImage(width, height, 1, GL_RGBA, GL_UNSIGNED_BYTE);
  cam->attach(osg::Camera::COLOR_BUFFER, m.target.get());
  cam->setClearColor(osg::Vec4(0, 0, 0, 1));
  cam->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  const double aspect = double(width) / height;
  const double fovy = 2 * std::atan(std::tan(fov * M_PI / 360) / aspect) * 180 / M_PI;
  cam->setProjectionMatrix(osg::Matrixd::perspective(fovy, aspect, 0.05, range));
  m.viewer->setLightingMode(osg::View::NO_LIGHT);
  m.viewer->setSceneData(m.root.get());
  m.viewer->realize();
  m.ids.assign(static_cast<std::size_t>(width * height), core::kNoEntity);
}

EyeView::~EyeView() = default;

const std::vector<core::EntityId>& EyeView::render(const core::World& world, const EyePose& pose, core::EntityId self) {
  Impl& m = *impl_;
  const auto& entities = world.entities();
  // Entities only ever join a world: add nodes for new ones, then move all.
  while (m.things.size() < entities.size()) {
    osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform;
    osg::ref_ptr<osg::Geode> g = new osg::Geode;
    g->addDrawable(unitBox(idColour(static_cast<core::EntityId>(m.things.size()))).get());
    t->addChild(g.get());
    m.root->addChild(t.get());
    m.things.push_back(t);
  }
  m.placed.resize(entities.size());
  m.shownLast.resize(entities.size(), 2);
  for (std::size_t e = 0; e < entities.size(); ++e) {
    const core::Footprint& b = entities[e].box;
    const bool shown = e != self && entities[e].inGrid;
    if (m.shownLast[e] != shown) m.things[e]->setNodeMask(shown ? ~0u : 0u), m.shownLast[e] = shown;
    if (!shown) continue;
    // Only what moved gets a new matrix (walls and the structure stay put).
    core::Footprint& was = m.placed[e];
    if (was.x == b.x && was.y == b.y && was.yaw == b.yaw && was.z0 == b.z0 && was.z1 == b.z1 && was.hx == b.hx && was.hy == b.hy &&
        m.things[e]->getMatrix() != osg::Matrixd::identity())
      continue;
    was = b;
    m.things[e]->setMatrix(osg::Matrixd::scale(2 * b.hx, 2 * b.hy, b.z1 - b.z0) * osg::Matrixd::rotate(b.yaw, osg::Vec3d(0, 0, 1)) *
                           osg::Matrixd::translate(b.x, b.y, (b.z0 + b.z1) / 2));
  }
  const osg::Vec3d eye(pose.x, pose.y, pose.z);
  const osg::Vec3d ahead(std::cos(pose.yaw) * std::cos(pose.pitch), std::sin(pose.yaw) * std::cos(pose.pitch), std::sin(pose.pitch));
  m.viewer->getCamera()->setViewMatrix(osg::Matrixd::lookAt(eye, eye + ahead, osg::Vec3d(0, 0, 1)));
  // Only the drawing: no events, no update callbacks to run.
  m.viewer->renderingTraversals();
  const unsigned char* p = m.target->data();
  for (std::size_t i = 0; i < m.ids.size(); ++i, p += 4) {
    const std::uint32_t v = p[0] | (p[1] << 8) | (p[2] << 16);
    m.ids[i] = v == 0 ? core::kNoEntity : static_cast<core::EntityId>(v - 1);
  }
  return m.ids;
}

}  // namespace ves::render

extern "C" {
void* ves_eye_view_create(int width, int height, double fov, double range, char* error, int errorSize) {
  try {
    return new ves::render::EyeView(width, height, fov, range);
  } catch (const std::exception& e) {
    if (error && errorSize > 0) std::snprintf(error, static_cast<std::size_t>(errorSize), "%s", e.what());
    return nullptr;
  }
}
const ves::core::EntityId* ves_eye_view_render(void* view, const ves::core::World* world, const ves::render::EyePose* pose,
                                                ves::core::EntityId self) {
  return static_cast<ves::render::EyeView*>(view)->render(*world, *pose, self).data();
}
void ves_eye_view_destroy(void* view) { delete static_cast<ves::render::EyeView*>(view); }
}
