#pragma once
// The OSG scene of one simulation: a box per entity (kept in step with the
// entity store each frame), the world's floor shading and markers, agents'
// headings, optional overlays, and a HUD line.
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osgText/Text>

#include <vector>

#include "ves/plugin/simulation.h"
#include "ves/render/renderer.h"
#include "ves/render/visual_hook.h"

namespace ves::render {

class Scene {
 public:
  Scene(const RenderOptions& options, int width, int height);
  osg::Group* root() const { return root_.get(); }
  void update(const plugin::Simulation& sim);

 private:
  struct Box {
    osg::ref_ptr<osg::MatrixTransform> transform;
    osg::ref_ptr<osg::Material> material;
    core::Colour colour{-1, -1, -1, -1};
  };
  void addBox(bool round);  // a unit cube or cylinder, scaled per frame
  void updateLines(const plugin::Simulation& sim, const plugin::Visuals& v);
  void findHooks(const plugin::Simulation& sim);

  RenderOptions options_;
  osg::ref_ptr<osg::Group> root_, boxes_;
  osg::ref_ptr<osg::Geometry> unitBox_, unitCylinder_;
  osg::ref_ptr<osg::Geode> flat_;
  osg::ref_ptr<osg::Geometry> lines_;
  osg::ref_ptr<osgText::Text> hud_;
  std::vector<Box> items_;
  bool flatBuilt_ = false;
  bool hooksFound_ = false;
  std::vector<VisualHook*> hooks_;
};

}  // namespace ves::render
