#include "agent_labels.h"

#include <osg/Depth>
#include <string>

namespace ves::render {

AgentLabels::AgentLabels(bool shown, int scale) : shown_(shown), scale_(scale), geode_(new osg::Geode) {
  osg::StateSet* ss = geode_->getOrCreateStateSet();
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  ss->setRenderBinDetails(100, "RenderBin");  // after the scene, so nothing covers a number
}

void AgentLabels::update(const plugin::Simulation& sim) {
  changed_ = false;
  if (!shown_) return;
  const auto& agents = sim.agents();
  while (texts_.size() < agents.size()) {
    auto t = osg::ref_ptr<osgText::Text>(new osgText::Text);
    t->setText(std::to_string(texts_.size()));
    t->setCharacterSizeMode(osgText::Text::SCREEN_COORDS);
    t->setCharacterSize(13.0f * float(scale_));
    t->setAxisAlignment(osgText::Text::SCREEN);
    t->setAlignment(osgText::Text::CENTER_BOTTOM);
    t->setColor(osg::Vec4(0.05f, 0.05f, 0.08f, 1));
    t->setBackdropType(osgText::Text::OUTLINE);  // legible on any floor or agent colour
    t->setBackdropColor(osg::Vec4(1, 1, 1, 1));
    t->setDataVariance(osg::Object::DYNAMIC);
    geode_->addDrawable(t);
    texts_.push_back(t);
    changed_ = true;
  }
  for (const plugin::Agent& a : agents) {
    const core::Footprint& f = sim.world().entities()[a.body()].box;
    const osg::Vec3 at(float(f.x), float(f.y + f.hy * 1.1), float(f.z1 + 0.05));
    osgText::Text& t = *texts_[static_cast<std::size_t>(a.index())];
    if (t.getPosition() != at) {
      t.setPosition(at);
      changed_ = true;
    }
  }
}

}  // namespace ves::render
