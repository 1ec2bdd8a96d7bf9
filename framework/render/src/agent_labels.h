#pragma once
// Agent numbers over the agents (--overlay ids): screen-aligned text of a
// fixed pixel size, drawn over everything.
#include <osg/Geode>
#include <osgText/Text>
#include <vector>

#include "ves/plugin/simulation.h"

namespace ves::render {

class AgentLabels {
 public:
  AgentLabels(bool shown, int scale);
  osg::Geode* node() const { return geode_.get(); }
  void update(const plugin::Simulation& sim);
  // Whether the last update moved or added a label.
  bool changed() const { return changed_; }

 private:
  bool shown_;
  int scale_;
  osg::ref_ptr<osg::Geode> geode_;
  std::vector<osg::ref_ptr<osgText::Text>> texts_;
  bool changed_ = false;
};

}  // namespace ves::render
