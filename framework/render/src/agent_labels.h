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

 private:
  bool shown_;
  int scale_;
  osg::ref_ptr<osg::Geode> geode_;
  std::vector<osg::ref_ptr<osgText::Text>> texts_;
};

}  // namespace ves::render
