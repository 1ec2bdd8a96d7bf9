#include "scene.h"

#include <cmath>

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/Projection>

#include "ves/plugin/agent.h"
#include "ves/plugin/avoidance.h"
#include "ves/plugin/controller.h"
#include "ves/plugin/sensor.h"

namespace ves::render {
namespace {

osg::Vec4 vec(const core::Colour& c) { return {c.r, c.g, c.b, c.a}; }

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

// A unit cube centred on the origin, one normal per face.
osg::ref_ptr<osg::Geometry> makeUnitBox() {
  auto v = new osg::Vec3Array;
  auto n = new osg::Vec3Array;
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
  }
  auto idx = new osg::DrawElementsUShort(GL_TRIANGLES);
  for (unsigned short f = 0; f < 6; ++f) {
    const unsigned short o = f * 4;
    for (unsigned short i : {0, 1, 2, 0, 2, 3}) idx->push_back(static_cast<unsigned short>(o + i));
  }
  return meshOf(v, n, idx);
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

void unlit(osg::StateSet* ss) { ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE); }

}  // namespace

Scene::Scene(const RenderOptions& options, int width, int height) : options_(options) {
  root_ = new osg::Group;
  root_->getOrCreateStateSet()->setMode(GL_RESCALE_NORMAL, osg::StateAttribute::ON);
  root_->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::ON);
  boxes_ = new osg::Group;
  root_->addChild(boxes_);
  unitBox_ = makeUnitBox();
  unitCylinder_ = makeUnitCylinder();

  flat_ = new osg::Geode;
  unlit(flat_->getOrCreateStateSet());
  root_->addChild(flat_);

  lines_ = new osg::Geometry;
  lines_->setUseDisplayList(false);
  lines_->setDataVariance(osg::Object::DYNAMIC);
  lines_->setVertexArray(new osg::Vec3Array);
  lines_->setColorArray(new osg::Vec4Array, osg::Array::BIND_PER_VERTEX);
  lines_->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, 0));
  auto lineGeode = new osg::Geode;
  lineGeode->addDrawable(lines_);
  unlit(lineGeode->getOrCreateStateSet());
  lineGeode->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(2.0f));
  root_->addChild(lineGeode);

  if (options_.hud) {
    auto hudCam = new osg::Camera;
    hudCam->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    hudCam->setProjectionMatrixAsOrtho2D(0, width, 0, height);
    hudCam->setViewMatrix(osg::Matrix::identity());
    hudCam->setClearMask(GL_DEPTH_BUFFER_BIT);
    hudCam->setRenderOrder(osg::Camera::POST_RENDER);
    hudCam->setAllowEventFocus(false);
    hud_ = new osgText::Text;
    hud_->setCharacterSize(14.0f);
    hud_->setPosition(osg::Vec3(8.0f, static_cast<float>(height) - 20.0f, 0.0f));
    hud_->setColor(osg::Vec4(0.05f, 0.05f, 0.05f, 1.0f));
    hud_->setDataVariance(osg::Object::DYNAMIC);
    auto g = new osg::Geode;
    g->addDrawable(hud_);
    unlit(g->getOrCreateStateSet());
    hudCam->addChild(g);
    root_->addChild(hudCam);
  }
}

void Scene::addBox(bool round) {
  Box b;
  b.transform = new osg::MatrixTransform;
  auto geode = new osg::Geode;
  geode->addDrawable(round ? unitCylinder_ : unitBox_);
  b.transform->addChild(geode);
  b.material = new osg::Material;
  b.material->setColorMode(osg::Material::OFF);
  b.transform->getOrCreateStateSet()->setAttributeAndModes(b.material);
  boxes_->addChild(b.transform);
  items_.push_back(b);
}

VisualHook::~VisualHook() = default;

// Every plugin object of the simulation that opted in to drawing with OSG.
void Scene::findHooks(const plugin::Simulation& sim) {
  hooksFound_ = true;
  auto consider = [&](const plugin::Plugin* p) {
    if (auto* h = dynamic_cast<VisualHook*>(const_cast<plugin::Plugin*>(p))) {
      hooks_.push_back(h);
      h->attach(*root_);
    }
  };
  consider(&sim.worldPlugin());
  for (const plugin::Agent& a : sim.agents()) {
    consider(a.controller());
    consider(a.avoidance());
    for (const auto& [label, s] : a.sensors()) consider(s.get());
  }
}

void Scene::update(const plugin::Simulation& sim) {
  if (!hooksFound_) findHooks(sim);
  for (VisualHook* h : hooks_) h->update(sim);
  const core::EntityStore& store = sim.world().entities();
  while (items_.size() < store.size()) addBox(store[static_cast<core::EntityId>(items_.size())].box.round);
  for (std::size_t i = 0; i < store.size(); ++i) {
    const core::Entity& e = store[static_cast<core::EntityId>(i)];
    Box& b = items_[i];
    b.transform->setNodeMask(e.inGrid ? ~0u : 0u);
    const core::Footprint& f = e.box;
    b.transform->setMatrix(osg::Matrix::scale(2 * f.hx, 2 * f.hy, f.z1 - f.z0) * osg::Matrix::rotate(f.yaw, 0, 0, 1) *
                           osg::Matrix::translate(f.x, f.y, (f.z0 + f.z1) / 2));
    if (!(b.colour == e.colour)) {
      b.colour = e.colour;
      const osg::Vec4 c = vec(e.colour);
      b.material->setDiffuse(osg::Material::FRONT_AND_BACK, c);
      b.material->setAmbient(osg::Material::FRONT_AND_BACK, c);
      b.material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
      osg::StateSet* ss = b.transform->getOrCreateStateSet();
      if (e.colour.a < 1) {  // translucent walls: blended, drawn after the rest
        ss->setMode(GL_BLEND, osg::StateAttribute::ON);
        ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
        ss->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0, 1, false));
        ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
      }
    }
  }

  plugin::VisualRequest request;
  request.dataline = options_.dataline;
  plugin::Visuals visuals;
  sim.worldPlugin().visuals(request, visuals);
  if (!flatBuilt_) {  // the floor and its shading do not change during a run
    flatBuilt_ = true;
    const auto& cfg = sim.world().config();
    visuals.quads.insert(visuals.quads.begin(),
                         plugin::VisualQuad{{(cfg.minX + cfg.maxX) / 2, (cfg.minY + cfg.maxY) / 2},
                                            {(cfg.maxX - cfg.minX) / 2, (cfg.maxY - cfg.minY) / 2},
                                            0,
                                            {0.45f, 0.45f, 0.47f, 1}});
    auto g = new osg::Geometry;
    auto v = new osg::Vec3Array;
    auto c = new osg::Vec4Array;
    for (const plugin::VisualQuad& q : visuals.quads) {
      const float z = static_cast<float>(q.z);
      const float x0 = float(q.centre.x - q.half.x), x1 = float(q.centre.x + q.half.x);
      const float y0 = float(q.centre.y - q.half.y), y1 = float(q.centre.y + q.half.y);
      for (osg::Vec3 p : {osg::Vec3(x0, y0, z), osg::Vec3(x1, y0, z), osg::Vec3(x1, y1, z), osg::Vec3(x0, y0, z),
                          osg::Vec3(x1, y1, z), osg::Vec3(x0, y1, z)}) {
        v->push_back(p);
        c->push_back(vec(q.colour));
      }
    }
    g->setVertexArray(v);
    g->setColorArray(c, osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v->size())));
    flat_->addDrawable(g);
  }
  updateLines(sim, visuals);
  if (hud_)
    hud_->setText("frame " + std::to_string(sim.frame()) + "   blocks " + std::to_string(sim.worldPlugin().progress()) + "/" +
                  std::to_string(sim.worldPlugin().total()) + "   agents " + std::to_string(sim.agents().size()));
}

void Scene::updateLines(const plugin::Simulation& sim, const plugin::Visuals& visuals) {
  auto* v = static_cast<osg::Vec3Array*>(lines_->getVertexArray());
  auto* c = static_cast<osg::Vec4Array*>(lines_->getColorArray());
  v->clear();
  c->clear();
  auto add = [&](core::Vec2 a, core::Vec2 b, double za, double zb, osg::Vec4 colour) {
    v->push_back(osg::Vec3(float(a.x), float(a.y), float(za)));
    v->push_back(osg::Vec3(float(b.x), float(b.y), float(zb)));
    c->push_back(colour);
    c->push_back(colour);
  };
  for (const plugin::VisualSegment& s : visuals.segments) add(s.a, s.b, s.z, s.z, vec(s.colour));
  const core::World& w = sim.world();
  for (const plugin::Agent& a : sim.agents()) {
    const core::Footprint& f = w.entities()[a.body()].box;
    const core::Vec2 p{f.x, f.y};
    const core::Vec2 dir = a.command.velocity.normalized();
    // Heading: a dark tick on the agent's top towards where it is going.
    add(p, p + dir * f.hx * 0.95, f.z1 + 0.01, f.z1 + 0.01, osg::Vec4(0.25f, 0, 0, 1));
    if (options_.forces) add(p, p + a.command.velocity * 0.75, f.z1 + 0.02, f.z1 + 0.02, osg::Vec4(0.1f, 0.2f, 1, 1));
    if (!options_.rays) continue;
    for (const auto& [label, sensor] : a.sensors()) {
      const auto* rs = dynamic_cast<const plugin::RaySetSensor*>(sensor.get());
      if (!rs) continue;
      for (const plugin::RayReading& r : rs->rays()) {
        const double len = r.hit ? r.hit.distance : std::min(r.range, 80.0);
        add(r.origin, r.origin + r.direction * len, 0.5, 0.5, r.hit ? osg::Vec4(1, 0.85f, 0, 1) : osg::Vec4(0.6f, 0.6f, 0.2f, 1));
      }
    }
  }
  static_cast<osg::DrawArrays*>(lines_->getPrimitiveSet(0))->setCount(static_cast<GLsizei>(v->size()));
  v->dirty();
  c->dirty();
  lines_->dirtyBound();
}

}  // namespace ves::render
