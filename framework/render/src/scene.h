#pragma once
// The OSG scene of one simulation: a box per entity (kept in step with the
// entity store each render), agents coloured by behaviour mode with a nose
// showing their heading, walls drawn as low rims, the floor with its grid and
// the world's markings, the overlays, and the screen panels (HUD, legend,
// scale bar). Lit per pixel; shadowed in the 3-D views.
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/LineWidth>
#include <osg/MatrixTransform>
#include <osgShadow/ShadowedScene>
#include <set>
#include <string>
#include <vector>

#include "agent_labels.h"
#include "overlay_lines.h"
#include "screen_panels.h"
#include "ves/plugin/simulation.h"
#include "ves/render/render_options.h"
#include "ves/render/visual_hook.h"

namespace ves::render {

class Scene {
 public:
  // scale: drawn at scale x (width, height) pixels, so pixel sizes (text, lines) are scaled.
  Scene(const RenderOptions& options, int width, int height, int scale);
  osg::Group* root() const { return root_.get(); }
  void attachShadows();  // after the root is the viewer's scene
  // unitsPerPixel: the top view's scale (0 in other views: no scale bar).
  void update(const plugin::Simulation& sim, double unitsPerPixel);

 private:
  struct Box {
    osg::ref_ptr<osg::MatrixTransform> transform;
    osg::ref_ptr<osg::Material> material;
    core::Colour colour{-1, -1, -1, -1};
  };
  void addBox(bool round);  // a unit cube or cylinder, scaled per render
  void updateBoxes(const plugin::Simulation& sim);
  void updateNoses(const plugin::Simulation& sim);
  void buildFloor(const plugin::Simulation& sim, plugin::Visuals visuals);
  void findHooks(const plugin::Simulation& sim);

  RenderOptions options_;
  osg::ref_ptr<osg::Group> root_, lit_, boxes_;
  osg::ref_ptr<osg::Geometry> unitBox_, unitCylinder_, noses_;
  osg::ref_ptr<osg::Geode> floor_;
  osg::ref_ptr<osgShadow::ShadowedScene> shadowed_;
  osg::ref_ptr<osgShadow::ShadowTechnique> shadowTechnique_;
  OverlayLines lines_;
  AgentLabels labels_;
  ScreenPanels panels_;
  osg::ref_ptr<osg::LineWidth> lineWidth_;  // a pixel of the image, for box edges
  std::vector<Box> items_;
  std::vector<int> agentOf_;  // entity -> agent index, -1 for other entities
  double rimHeight_ = 0;      // walls are drawn this high (0: as they are)
  bool floorBuilt_ = false;
  bool hooksFound_ = false;
  std::vector<VisualHook*> hooks_;
  std::set<std::string> modesSeen_;  // for the legend: every mode shown so far
};

}  // namespace ves::render
