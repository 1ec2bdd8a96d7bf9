#include "scissor_passes.h"

#include <osg/GL>
#include <osg/Scissor>
#include <osgUtil/CullVisitor>
#include <algorithm>

namespace ves::render {

void ScissorPasses::set(const std::vector<PixelRect>& rects, int reach) {
  rects_ = rects;
  while (states_.size() < rects_.size()) {
    auto ss = osg::ref_ptr<osg::StateSet>(new osg::StateSet);
    ss->setAttributeAndModes(new osg::Scissor, osg::StateAttribute::ON);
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

void ScissorPasses::clear(const osg::Vec4& colour) const {
  glPushAttrib(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_SCISSOR_BIT);
  glEnable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(colour.r(), colour.g(), colour.b(), colour.a());
  glClearDepth(1.0);
  for (const PixelRect& r : rects_) {
    glScissor(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  glPopAttrib();
}

void PassGroup::traverse(osg::NodeVisitor& nv) {
  auto* cv = dynamic_cast<osgUtil::CullVisitor*>(&nv);
  if (!cv || !passes_->allows(cv->getCurrentCamera())) {
    osg::Group::traverse(nv);
    return;
  }
  ScissorPasses& p = *passes_;
  for (std::size_t i = 0; i < p.rects_.size(); ++i) {
    cv->pushStateSet(p.states_[i].get());
    p.current_ = &p.rects_[i];
    osg::Group::traverse(nv);
    cv->popStateSet();
  }
  p.current_ = nullptr;
}

void RectCull::operator()(osg::Node* node, osg::NodeVisitor* nv) {
  const PixelRect* pass = passes->current();
  if (pass && !pass->meets(rect)) return;
  traverse(node, nv);
}

void RectGroup::traverse(osg::NodeVisitor& nv) {
  const PixelRect* pass = passes_->current();
  if (!pass || nv.getVisitorType() != osg::NodeVisitor::CULL_VISITOR) {
    osg::Group::traverse(nv);
    return;
  }
  for (const osg::ref_ptr<osg::Node>& child : _children) {
    const auto* c = dynamic_cast<const RectCull*>(child->getCullCallback());
    if (!c || pass->meets(c->rect)) child->accept(nv);
  }
}

bool DrawableRectCull::cull(osg::NodeVisitor*, osg::Drawable*, osg::RenderInfo*) const {
  const PixelRect* pass = passes->current();
  return pass && !pass->meets(rect);
}

}  // namespace ves::render
