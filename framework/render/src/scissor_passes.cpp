#include "scissor_passes.h"

#include <osg/GL>
#include <osg/Scissor>
#include <osgUtil/CullVisitor>
#include <algorithm>

namespace ves::render {

namespace {

// Hands llvmpipe what was issued so far, so its threads rasterise those
// passes while the next ones are issued (else nothing is drawn before the
// frame's end, and one core waits while the other issues).
struct Flush : osg::Drawable {
  Flush() {
    setUseDisplayList(false);
    setCullingActive(false);
  }
  void drawImplementation(osg::RenderInfo&) const override { glFlush(); }
  osg::BoundingBox computeBoundingBox() const override { return {-1, -1, -1, 1, 1, 1}; }
};

// After this many passes. Measured in the top view with 4x multisampling
// (ves bench render, interleaved runs): none 299-317, every 2 passes 349,
// every 3 346 frames/s; the shadowed perspective, bound by rasterising, the
// same with or without.
constexpr std::size_t kPassesPerFlush = 2;

}  // namespace

ScissorPasses::ScissorPasses() : flush_(new Flush), flushState_(new osg::StateSet), preludeState_(new osg::StateSet) {
  flushState_->setRenderBinDetails(1000, "RenderBin");      // after all else of its pass
  preludeState_->setRenderBinDetails(-2000, "RenderBin");  // before the first pass
}

void ScissorPasses::set(const std::vector<PixelRect>& rects, bool multisampled) {
  rects_ = rects;
  mayFlush_ = multisampled;
  const int reach = multisampled ? 1 : 0;
  while (states_.size() < rects_.size()) {
    auto ss = osg::ref_ptr<osg::StateSet>(new osg::StateSet);
    ss->setAttributeAndModes(new osg::Scissor, osg::StateAttribute::ON);
    // A bin per pass, in their order, so each pass is drawn whole (scene,
    // overlays, panels) before the next and can be flushed alone.
    ss->setRenderBinDetails(-1000 + int(states_.size()), "RenderBin");
    states_.push_back(ss);
  }
  for (std::size_t i = 0; i < rects_.size(); ++i) {
    auto* s = static_cast<osg::Scissor*>(states_[i]->getAttribute(osg::StateAttribute::SCISSOR));
    const PixelRect& r = rects_[i];
    s->setScissor(r.x0, r.y0, r.x1 - r.x0 + reach, r.y1 - r.y0 + reach);
  }
}

bool ScissorPasses::allows(const osg::Camera* camera) const {
  return std::find(cameras_.begin(), cameras_.end(), camera) != cameras_.end();
}

void PassGroup::traverse(osg::NodeVisitor& nv) {
  auto* cv = dynamic_cast<osgUtil::CullVisitor*>(&nv);
  ScissorPasses* chosen = nullptr;
  if (cv && passes_->allows(cv->getCurrentCamera())) chosen = passes_.get();
  if (cv && shadowPasses_ && shadowPasses_->allows(cv->getCurrentCamera())) chosen = shadowPasses_.get();
  if (!chosen) {
    osg::Group::traverse(nv);
    return;
  }
  ScissorPasses& p = *chosen;
  if (p.prelude_) {
    cv->pushStateSet(p.preludeState_.get());
    cv->addDrawable(p.prelude_.get(), cv->getModelViewMatrix());
    cv->popStateSet();
  }
  for (std::size_t i = 0; i < p.rects_.size(); ++i) {
    cv->pushStateSet(p.states_[i].get());
    p.current_ = &p.rects_[i];
    osg::Group::traverse(nv);
    if (flushPoints_ && p.mayFlush_ && (i + 1) % kPassesPerFlush == 0 && i + 1 < p.rects_.size()) {
      cv->pushStateSet(p.flushState_.get());
      cv->addDrawable(p.flush_.get(), cv->getModelViewMatrix());
      cv->popStateSet();
    }
    cv->popStateSet();
  }
  p.current_ = nullptr;
}

std::pair<const PixelRect*, const PixelRect*> RectCull::pass() const {
  if (const PixelRect* p = passes->current()) return {p, &rect};
  if (const PixelRect* p = shadowPasses ? shadowPasses->current() : nullptr) return {p, &shadowRect};
  return {nullptr, nullptr};
}

void RectCull::operator()(osg::Node* node, osg::NodeVisitor* nv) {
  const auto [pass, mine] = this->pass();
  if (pass && !pass->meets(*mine)) return;
  traverse(node, nv);
}

void RectGroup::traverse(osg::NodeVisitor& nv) {
  if (nv.getVisitorType() != osg::NodeVisitor::CULL_VISITOR) {
    osg::Group::traverse(nv);
    return;
  }
  for (const osg::ref_ptr<osg::Node>& child : _children) {
    const auto* c = dynamic_cast<const RectCull*>(child->getCullCallback());
    const auto [pass, mine] = c ? c->pass() : std::pair<const PixelRect*, const PixelRect*>{};
    if (!pass || pass->meets(*mine)) child->accept(nv);
  }
}

bool DrawableRectCull::cull(osg::NodeVisitor*, osg::Drawable*, osg::RenderInfo*) const {
  const PixelRect* pass = passes->current();
  return pass && !pass->meets(rect);
}

}  // namespace ves::render
