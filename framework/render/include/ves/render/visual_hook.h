#pragma once
// The optional way for a plugin to draw with OpenSceneGraph itself. A plugin
// object (world, sensor, controller, avoidance) that also derives from
// VisualHook gets the scene's root group once, and an update every rendered
// frame. Only plugins that want this include OSG and link ves_render; the rest
// describe their visuals as data (ves/plugin/visuals.h).
#include <osg/Group>

#include "ves/plugin/simulation.h"

namespace ves::render {

class VisualHook {
 public:
  virtual ~VisualHook();
  virtual void attach(osg::Group& root) = 0;
  virtual void update(const plugin::Simulation& sim) { (void)sim; }
};

}  // namespace ves::render
