#include "overlay_lines.h"

#include <osg/BlendFunc>
#include <osg/LineWidth>
#include <algorithm>
#include <cmath>

#include "ves/plugin/sensor.h"

namespace ves::render {

OverlayLines::OverlayLines(const RenderOptions& options, int scale) : options_(options), geode_(new osg::Geode), lines_(new osg::Geometry) {
  lines_->setUseDisplayList(false);
  lines_->setDataVariance(osg::Object::DYNAMIC);
  lines_->setVertexArray(new osg::Vec3Array);
  lines_->setColorArray(new osg::Vec4Array, osg::Array::BIND_PER_VERTEX);
  lines_->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, 0));
  geode_->addDrawable(lines_);
  osg::StateSet* ss = geode_->getOrCreateStateSet();
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  ss->setAttributeAndModes(new osg::LineWidth(2.0f * float(scale)));
  ss->setMode(GL_BLEND, osg::StateAttribute::ON);  // trails fade with age
  ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
}

void OverlayLines::add(core::Vec2 a, core::Vec2 b, double za, double zb, const osg::Vec4& colour) {
  auto* v = static_cast<osg::Vec3Array*>(lines_->getVertexArray());
  auto* c = static_cast<osg::Vec4Array*>(lines_->getColorArray());
  v->push_back(osg::Vec3(float(a.x), float(a.y), float(za)));
  v->push_back(osg::Vec3(float(b.x), float(b.y), float(zb)));
  c->push_back(colour);
  c->push_back(colour);
}

void OverlayLines::update(const plugin::Simulation& sim, const plugin::Visuals& visuals) {
  auto* v = static_cast<osg::Vec3Array*>(lines_->getVertexArray());
  auto* c = static_cast<osg::Vec4Array*>(lines_->getColorArray());
  v->clear();
  c->clear();
  for (const plugin::VisualSegment& s : visuals.segments)
    add(s.a, s.b, s.z, s.z, osg::Vec4(s.colour.r, s.colour.g, s.colour.b, s.colour.a));
  const core::World& w = sim.world();
  const auto& agents = sim.agents();
  // A new world, or one rewound, starts its trails again.
  if (sim.frame() < lastFrame_ && lastFrame_ != ~std::uint64_t(0)) trails_.clear();
  lastFrame_ = sim.frame();
  if (options_.trail > 0) trails_.resize(agents.size());
  for (const plugin::Agent& a : agents) {
    const core::Footprint& f = w.entities()[a.body()].box;
    const core::Vec2 p{f.x, f.y};
    const double top = f.z1 + 0.03;
    if (options_.trail > 0) {
      auto& t = trails_[static_cast<std::size_t>(a.index())];
      if (t.empty() || t.back().x != p.x || t.back().y != p.y) t.push_back(p);
      while (static_cast<int>(t.size()) > options_.trail) t.pop_front();
      for (std::size_t i = 1; i < t.size(); ++i) {
        const float age = float(i) / float(t.size());  // faint when old
        add(t[i - 1], t[i], 0.03, 0.03, osg::Vec4(0.15f, 0.25f, 0.55f, 0.25f + 0.75f * age));
      }
    }
    if (options_.forces.includes(a.index()))
      add(p, p + a.commandedVelocity() * 0.75, top, top, osg::Vec4(0.1f, 0.2f, 1, 1));
    if (options_.camera.kind == CameraSpec::Kind::follow && options_.camera.agent == a.index()) {
      const double r = 1.6 * std::max(f.hx, f.hy);  // a ring on the floor around the followed agent
      for (int k = 0; k < 32; ++k) {
        const double a0 = 2 * M_PI * k / 32, a1 = 2 * M_PI * (k + 1) / 32;
        add(p + core::Vec2{std::cos(a0), std::sin(a0)} * r, p + core::Vec2{std::cos(a1), std::sin(a1)} * r, 0.02, 0.02,
            osg::Vec4(1, 0.85f, 0.1f, 1));
      }
    }
    if (!options_.rays.includes(a.index())) continue;
    for (const auto& [label, sensor] : a.sensors()) {
      const auto* rs = dynamic_cast<const plugin::RaySetSensor*>(sensor.get());
      if (!rs) continue;
      for (const plugin::RayReading& r : rs->rays()) {
        const double len = r.hit ? r.hit.distance : std::min(r.range, 80.0);
        add(r.origin, r.origin + r.direction * len, top, top, r.hit ? osg::Vec4(1, 0.8f, 0, 1) : osg::Vec4(0.75f, 0.75f, 0.3f, 0.6f));
      }
    }
  }
  static_cast<osg::DrawArrays*>(lines_->getPrimitiveSet(0))->setCount(static_cast<GLsizei>(v->size()));
  changed_ = !std::equal(v->begin(), v->end(), lastVertices_.begin(), lastVertices_.end()) ||
             !std::equal(c->begin(), c->end(), lastColours_.begin(), lastColours_.end());
  if (changed_) {
    lastVertices_.assign(v->begin(), v->end());
    lastColours_.assign(c->begin(), c->end());
  }
  v->dirty();
  c->dirty();
  lines_->dirtyBound();
}

}  // namespace ves::render
