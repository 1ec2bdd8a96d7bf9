#include "scene.h"

#include <osg/LineWidth>
#include <osg/PolygonOffset>
#include <osg/Uniform>
#include <osgShadow/ShadowMap>
#include <osgShadow/ShadowedScene>
#include <algorithm>
#include <cmath>

#include "ves/render/mode_palette.h"
#include "shading.h"
#include "unit_meshes.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/avoidance.h"
#include "ves/plugin/controller.h"
#include "ves/plugin/sensor.h"

namespace ves::render {
namespace {

constexpr unsigned kReceives = 0x1, kCasts = 0x2;
constexpr float kCarriedScale = 0.62f;  // a carried block drawn smaller, so its agent shows around it

osg::Vec4 vec(const core::Colour& c) { return {c.r, c.g, c.b, c.a}; }


}  // namespace

Scene::Scene(const RenderOptions& options, int width, int height, int scale)
    : options_(options),
      lines_(options, scale),
      labels_(options.ids, scale),
      panels_(options, width, height),
      passes_(new ScissorPasses),
      width_(width),
      height_(height),
      scale_(scale) {
  root_ = new osg::Group;
  const bool threeD = options.camera.kind != CameraSpec::Kind::top;
  osg::ref_ptr<osg::LightSource> light = keyLight();
  const osg::Vec4 towards = light->getLight()->getPosition();
  lightDirection_ = osg::Vec3d(towards.x(), towards.y(), towards.z());
  lightDirection_.normalize();
  root_->addChild(light);
  if (threeD && options.shadows) {
    auto shadowed = new osgShadow::ShadowedScene;
    shadowed->setReceivesShadowTraversalMask(kReceives);
    shadowed->setCastsShadowTraversalMask(kCasts);
    // A shadow texel no larger than a pixel of a view of the whole arena: the
    // next power of two from the image's longer side (1,024 for 640 x 480).
    // Drawing the map is a depth pass of its own, so no larger than that.
    short texels = 512;
    while (texels < 4096 && texels < std::max(width, height) * scale) texels = static_cast<short>(texels * 2);
    shadowPasses_ = new ScissorPasses;
    shadowChanged_ = DirtyRects(texels, texels);
    auto technique = new IncrementalShadowMap(shadowPasses_.get(), texels);
    technique->setLight(light.get());
    technique->setTextureUnit(kShadowUnit);
    osg::ref_ptr<osg::Program> program = shadingProgram(true);
    for (unsigned i = 0; i < program->getNumShaders(); ++i) technique->addShader(program->getShader(i));
    shadowMap_ = technique;
    shadowed_ = shadowed;
    lit_ = shadowed;
  } else {
    lit_ = new osg::Group;
    lit_->getOrCreateStateSet()->setAttributeAndModes(shadingProgram(false));
  }
  lit_->getOrCreateStateSet()->addUniform(new osg::Uniform("ves_vertexColour", false));
  lit_->getOrCreateStateSet()->addUniform(new osg::Uniform("ves_edgeWidth", 0.0f));
  lit_->getOrCreateStateSet()->addUniform(new osg::Uniform("ves_colour", osg::Vec4(1, 1, 1, 1)));
  root_->addChild(lit_);
  // The lit scene and what is drawn over it, once per changed rectangle.
  osg::ref_ptr<osg::Group> litPasses = new PassGroup(passes_.get(), true, shadowPasses_.get());
  lit_->addChild(litPasses);
  boxes_ = new RectGroup;
  boxes_->setNodeMask(kReceives | kCasts);
  litPasses->addChild(boxes_);
  shadowFrame_ = new osg::Geode;
  shadowFrame_->setNodeMask(kCasts);
  litPasses->addChild(shadowFrame_);
  unitBox_ = makeUnitBox();
  // Its edges dark, so faces of one colour read as blocks: a pixel-wide band
  // inside each face (two where faces meet; one at a silhouette).
  unitBox_->getOrCreateStateSet()->addUniform(new osg::Uniform("ves_edgeWidth", 1.0f * float(scale)));
  unitCylinder_ = makeUnitCylinder();
  floor_ = new osg::Group;
  floor_->setNodeMask(kReceives);
  floor_->getOrCreateStateSet()->addUniform(new osg::Uniform("ves_vertexColour", true));
  floor_->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(float(scale)));  // grid lines a pixel wide
  // The floor's polygons pushed back in depth, so its grid lines (just above
  // it) win the depth test: with multisampling, llvmpipe's depth of a line's
  // samples and a polygon's differ enough that lines seen at a slant vanish.
  floor_->getOrCreateStateSet()->setAttributeAndModes(new osg::PolygonOffset(1, 4));
  litPasses->addChild(floor_);

  noses_ = new osg::Geometry;
  noses_->setUseDisplayList(false);
  noses_->setDataVariance(osg::Object::DYNAMIC);
  noses_->setVertexArray(new osg::Vec3Array);
  auto white = new osg::Vec4Array;
  white->push_back(osg::Vec4(0.97f, 0.97f, 0.97f, 1));
  noses_->setColorArray(white, osg::Array::BIND_OVERALL);
  noses_->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 0));
  auto noseGeode = new osg::Geode;
  noseGeode->addDrawable(noses_);
  noseGeode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  osg::ref_ptr<osg::Group> overPasses = new PassGroup(passes_.get());
  root_->addChild(overPasses);
  overPasses->addChild(noseGeode);
  overPasses->addChild(lines_.node());
  overPasses->addChild(labels_.node());
  panels_.drawThrough(new PassGroup(passes_.get()), passes_.get(), scale);
  passes_->allow(panels_.node());
  root_->addChild(panels_.node());
}

void Scene::attachShadows() {
  // Only once the scene is the viewer's: OSG's ShadowMap crashes if asked to
  // size its GL buffers before its first cull.
  if (shadowed_ && shadowMap_) shadowed_->setShadowTechnique(shadowMap_.get());
}

void Scene::addBox(bool round) {
  Box b;
  b.transform = new osg::MatrixTransform;
  auto geode = new osg::Geode;
  geode->addDrawable(round ? unitCylinder_ : unitBox_);
  b.transform->addChild(geode);
  // Its colour as one uniform (a material would be five GL calls a box).
  b.colourUniform = new osg::Uniform("ves_colour", osg::Vec4(1, 1, 1, 1));
  b.transform->getOrCreateStateSet()->addUniform(b.colourUniform);
  b.cull = new RectCull(passes_.get(), shadowPasses_.get());
  b.transform->setCullCallback(b.cull);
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

void Scene::updateBoxes(const plugin::Simulation& sim) {
  const core::EntityStore& store = sim.world().entities();
  const plugin::WorldPlugin& world = sim.worldPlugin();
  while (items_.size() < store.size()) addBox(store[static_cast<core::EntityId>(items_.size())].box.round);
  agentOf_.assign(store.size(), -1);
  double agentHeight = 0;
  for (const plugin::Agent& a : sim.agents()) {
    agentOf_[a.body()] = a.index();
    const core::Footprint& f = store[a.body()].box;
    agentHeight = std::max(agentHeight, f.z1 - f.z0);
  }
  // Walls as low rims: tall enough to read as walls, never a pane between a
  // camera and the arena.
  rimHeight_ = agentHeight > 0 ? 1.5 * agentHeight : 1.0;
  for (std::size_t i = 0; i < store.size(); ++i) {
    const core::Entity& e = store[static_cast<core::EntityId>(i)];
    Box& b = items_[i];
    b.changed = b.visible != e.inGrid;
    b.moved = b.changed;
    b.visible = e.inGrid;
    b.transform->setNodeMask(e.inGrid ? ~0u : 0u);
    const core::Footprint& f = e.box;
    double sx = 2 * f.hx, sy = 2 * f.hy, z0 = f.z0, z1 = f.z1;
    core::Colour colour = e.colour;
    const int agent = agentOf_[i];
    if (agent >= 0) {
      const plugin::Agent& a = sim.agents()[static_cast<std::size_t>(agent)];
      colour = palette_.colour(a.mode);
      const auto& groups = sim.scenario().groups;
      if (groups.size() < 2) {
        modesSeen_.emplace(a.mode, colour);
      } else {
        // Each group a colour family: its modes' colours tinted by the group's hue.
        colour = groupTint(colour, a.group());
        modesSeen_.emplace(groups[static_cast<std::size_t>(a.group())].name + ": " + a.mode, colour);
      }
    } else if (const plugin::EntityRole role = world.roleOf(static_cast<core::EntityId>(i)); role == plugin::EntityRole::wall) {
      z1 = std::min(z1, z0 + rimHeight_);
      colour = {e.colour.r * 0.8f, e.colour.g * 0.8f, e.colour.b * 0.8f, 1};
    } else if (role == plugin::EntityRole::carried) {
      sx *= kCarriedScale;
      sy *= kCarriedScale;
      z1 = z0 + (z1 - z0) * kCarriedScale;
    }
    const osg::Matrixd m = osg::Matrix::scale(sx, sy, z1 - z0) * osg::Matrix::rotate(f.yaw, 0, 0, 1) *
                           osg::Matrix::translate(f.x, f.y, (z0 + z1) / 2);
    if (m != b.matrix) {
      b.matrix = m;
      b.transform->setMatrix(m);
      b.changed = true;
      b.moved = true;
    }
    if (!(b.colour == colour)) {
      b.changed = true;
      b.colour = colour;
      const osg::Vec4 c = vec(colour);
      b.colourUniform->set(c);
    }
  }
}

// A white arrowhead on each agent's top pointing where it is going (its
// facing when it stands still).
void Scene::updateNoses(const plugin::Simulation& sim) {
  auto* v = static_cast<osg::Vec3Array*>(noses_->getVertexArray());
  v->clear();
  const core::World& w = sim.world();
  for (const plugin::Agent& a : sim.agents()) {
    const core::Footprint& f = w.entities()[a.body()].box;
    const core::Vec2 p{f.x, f.y};
    core::Vec2 d = a.commandedVelocity().length() > 1e-9 ? a.commandedVelocity().normalized() : a.facing(w);
    const core::Vec2 side{-d.y, d.x};
    const double r = std::min(f.hx, f.hy);
    const float z = float(f.z1 + 0.01 * r);
    for (core::Vec2 q : {p + d * (0.92 * r), p - d * (0.35 * r) + side * (0.55 * r), p - d * (0.35 * r) - side * (0.55 * r)})
      v->push_back(osg::Vec3(float(q.x), float(q.y), z));
    // A nose that turned redraws its agent (the nose lies on its top).
    const std::size_t k = v->size() - 3;
    if (noseVertices_.size() < v->size()) noseVertices_.resize(v->size());
    if (!std::equal(v->begin() + std::ptrdiff_t(k), v->end(), noseVertices_.begin() + std::ptrdiff_t(k))) {
      std::copy(v->begin() + std::ptrdiff_t(k), v->end(), noseVertices_.begin() + std::ptrdiff_t(k));
      items_[a.body()].changed = true;
    }
  }
  static_cast<osg::DrawArrays*>(noses_->getPrimitiveSet(0))->setCount(static_cast<GLsizei>(v->size()));
  v->dirty();
  noses_->dirtyBound();
}

// The arena floor, the world's markings on it, and grid lines every unit and
// every five (thinned out tenfold while they would be closer than the floor
// can show).
void Scene::buildFloor(const plugin::Simulation& sim, plugin::Visuals visuals) {
  floorBuilt_ = true;
  const auto& cfg = sim.world().config();
  visuals.quads.insert(visuals.quads.begin(), plugin::VisualQuad{{(cfg.minX + cfg.maxX) / 2, (cfg.minY + cfg.maxY) / 2},
                                                                 {(cfg.maxX - cfg.minX) / 2, (cfg.maxY - cfg.minY) / 2},
                                                                 0,
                                                                 {0.6f, 0.61f, 0.64f, 1}});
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
  auto n = new osg::Vec3Array;
  n->push_back(osg::Vec3(0, 0, 1));
  g->setVertexArray(v);
  g->setColorArray(c, osg::Array::BIND_PER_VERTEX);
  g->setNormalArray(n, osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v->size())));
  auto quads = new osg::Geode;
  quads->addDrawable(g);
  floor_->addChild(quads);
  double step = 1;
  const double span = std::max(cfg.maxX - cfg.minX, cfg.maxY - cfg.minY);
  while (span / step > 300) step *= 10;
  const float z = 0.004f * float(step);
  // The lines in bands a sixteenth of the arena wide (vertical lines by x,
  // horizontal by y), so a pass over a small rectangle draws a few lines,
  // not every line of the floor.
  constexpr int kBands = 16;
  struct Band {
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
  };
  std::vector<Band> bands(2 * kBands);
  auto lineAt = [&](double a0, double a1, double b, bool vertical, bool major) {
    const double lo = vertical ? cfg.minX : cfg.minY, hi = vertical ? cfg.maxX : cfg.maxY;
    const int k = std::clamp(static_cast<int>((b - lo) / (hi - lo) * kBands), 0, kBands - 1);
    Band& band = bands[static_cast<std::size_t>(vertical ? k : kBands + k)];
    const osg::Vec4 col = major ? osg::Vec4(0.42f, 0.43f, 0.46f, 1) : osg::Vec4(0.53f, 0.54f, 0.57f, 1);
    band.v->push_back(vertical ? osg::Vec3(float(b), float(a0), z) : osg::Vec3(float(a0), float(b), z));
    band.v->push_back(vertical ? osg::Vec3(float(b), float(a1), z) : osg::Vec3(float(a1), float(b), z));
    band.c->push_back(col);
    band.c->push_back(col);
  };
  // Half a step off the origin: on the edges of cells centred on whole
  // coordinates (the construction world's blocks), so lines frame blocks.
  auto major = [&](double a) {
    const long k = std::lround(a / step - 0.5);
    return ((k % 5) + 5) % 5 == 0;
  };
  for (double x = (std::ceil(cfg.minX / step - 0.5) + 0.5) * step; x <= cfg.maxX; x += step) lineAt(cfg.minY, cfg.maxY, x, true, major(x));
  for (double y = (std::ceil(cfg.minY / step - 0.5) + 0.5) * step; y <= cfg.maxY; y += step) lineAt(cfg.minX, cfg.maxX, y, false, major(y));
  for (Band& band : bands) {
    if (band.v->empty()) continue;
    auto lines = new osg::Geometry;
    lines->setVertexArray(band.v);
    lines->setColorArray(band.c, osg::Array::BIND_PER_VERTEX);
    lines->setNormalArray(n, osg::Array::BIND_OVERALL);
    lines->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<GLsizei>(band.v->size())));
    auto geode = new osg::Geode;
    geode->addDrawable(lines);
    LineBand lb;
    for (const osg::Vec3& p : *band.v) lb.world.expandBy(osg::Vec3d(p));
    lb.cull = new RectCull(passes_.get());
    geode->setCullCallback(lb.cull);
    floor_->addChild(geode);
    lineBands_.push_back(lb);
  }
}

bool Scene::update(const plugin::Simulation& sim, const CameraPose& pose, DirtyRects& changed) {
  if (!hooksFound_) findHooks(sim);
  for (VisualHook* h : hooks_) h->update(sim);
  updateBoxes(sim);
  updateNoses(sim);
  const osg::Matrixd viewProjection = pose.view * pose.projection;
  const bool moved = viewProjection != viewProjection_;
  if (moved) {
    viewProjection_ = viewProjection;
    for (Box& b : items_) b.changed = true;  // every rectangle is new
  }
  if (!frame_.valid()) {
    // The frame is made from where things are drawn, and the rectangles
    // (their shadows) from the frame: the boxes first, then again.
    DirtyRects ignored = changed;
    boxesChanged(viewProjection, ignored);
    buildShadowFrame(sim);
    for (Box& b : items_) b.changed = true;
  }
  const bool bounded = boxesChanged(viewProjection, changed) && !moved;
  shadowsChanged();
  plugin::VisualRequest request;
  if (!options_.worldOverlays.empty()) options_.checkWorldOverlays(sim.worldPlugin(), sim.scenario().world.plugin);
  request.overlays = options_.worldOverlays;
  plugin::Visuals visuals;
  sim.worldPlugin().visuals(request, visuals);
  const bool newFloor = !floorBuilt_;
  if (newFloor) buildFloor(sim, visuals);  // the floor and its markings do not change during a run
  if (newFloor || moved)
    for (LineBand& b : lineBands_) b.cull->rect = screenRect(b.world, viewProjection);
  lines_.update(sim, visuals);
  labels_.update(sim);
  panels_.update(sim, visuals, pose.unitsPerPixel, modesSeen_);
  panelChanges_.clear();
  panels_.changes(panelChanges_);
  for (const PixelRect& r : panelChanges_) changed.add({r.x0 * scale_, r.y0 * scale_, r.x1 * scale_, r.y1 * scale_});
  return bounded && hooks_.empty() && !lines_.changed() && !labels_.changed();
}

}  // namespace ves::render
