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
#include <osg/Uniform>
#include <osgShadow/ShadowedScene>
#include <set>
#include <string>
#include <vector>

#include "agent_labels.h"
#include "camera_rig.h"
#include "dirty_rects.h"
#include "incremental_shadow_map.h"
#include "overlay_lines.h"
#include "scissor_passes.h"
#include "screen_panels.h"
#include "ves/render/mode_palette.h"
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
  // Brings the scene up to the simulation as seen from `pose` and adds to
  // `changed` the pixels (of the drawn buffer) that differ from the last
  // update's picture. False when a change cannot be bounded (a plugin's own
  // drawing, overlay lines or labels that moved, something beyond the
  // shadow map's frame): then the whole picture is to be redrawn.
  bool update(const plugin::Simulation& sim, const CameraPose& pose, DirtyRects& changed);
  // This frame's rectangles (set before drawing).
  ScissorPasses& passes() const { return *passes_; }
  // The shadow map's passes (null in a view without shadows), and its texels
  // that changed since it was last drawn: all of them if `whole`, or if the
  // light's projection is new (unknown, moved at the last cull, or moving
  // with a box beyond the shadow frame). A camera that moved redraws the
  // picture whole, not the map.
  ScissorPasses* shadowPasses() const { return shadowPasses_.get(); }
  const std::vector<PixelRect>& shadowRects(bool whole, int maxRects, long passPixels);
  // After drawing: the changes are drawn; returns the share of the map they were.
  double shadowDrawn();
  // The last frame's cull moved the light's projection.
  bool lightMoved() const;

 private:
  struct Box {
    osg::ref_ptr<osg::MatrixTransform> transform;
    osg::ref_ptr<osg::Uniform> colourUniform;
    osg::ref_ptr<RectCull> cull;  // its pixels' rectangle, for the passes
    core::Colour colour{-1, -1, -1, -1};
    osg::Matrixd matrix;
    bool visible = false, changed = true;
    bool moved = true;  // placed, shown or hidden since the last update (what its shadow depends on)
    osg::BoundingBoxd world;  // as drawn (an agent's with its nose)
  };
  void addBox(bool round);  // a unit cube or cylinder, scaled per render
  void updateBoxes(const plugin::Simulation& sim);
  void updateNoses(const plugin::Simulation& sim);
  void buildFloor(const plugin::Simulation& sim, plugin::Visuals visuals);
  void findHooks(const plugin::Simulation& sim);
  void buildShadowFrame(const plugin::Simulation& sim);
  PixelRect screenRect(const osg::BoundingBoxd& b, const osg::Matrixd& viewProjection) const;
  PixelRect lightRect(const osg::BoundingBoxd& b) const;  // its texels in the shadow map
  void shadowsChanged();
  bool boxesChanged(const osg::Matrixd& viewProjection, DirtyRects& changed);

  RenderOptions options_;
  osg::ref_ptr<osg::Group> root_, lit_, boxes_;
  osg::ref_ptr<osg::Geometry> unitBox_, unitCylinder_, noses_;
  osg::ref_ptr<osg::Group> floor_;  // its quads, then its grid lines in bands (each drawn only in passes it meets)
  struct LineBand {
    osg::BoundingBoxd world;
    osg::ref_ptr<RectCull> cull;
  };
  std::vector<LineBand> lineBands_;
  osg::ref_ptr<osgShadow::ShadowedScene> shadowed_;
  osg::ref_ptr<IncrementalShadowMap> shadowMap_;
  osg::ref_ptr<ScissorPasses> shadowPasses_;
  DirtyRects shadowChanged_{0, 0};
  bool relight_ = true;  // every box's shadow rectangle made anew at the last update
  bool shadowsUnbounded_ = true;  // a box beyond the shadow frame, now or at the last update (the light moves)
  OverlayLines lines_;
  AgentLabels labels_;
  ScreenPanels panels_;
  ModePalette palette_;  // every mode this picture shows its own colour
  osg::ref_ptr<ScissorPasses> passes_;
  osg::ref_ptr<osg::Geode> shadowFrame_;  // fixes the shadow map's projection (see buildShadowFrame)
  osg::BoundingBoxd frame_;
  bool beyondFrame_ = false;
  osg::Vec3d lightDirection_;  // towards the key light
  int width_, height_, scale_;  // the drawn buffer is width x scale by height x scale
  double shadowTexel_ = 0;      // world units across one of its texels
  std::vector<osg::Vec3d> shadowDirections_;
  osg::Matrixd viewProjection_;  // of the last update: another camera redraws everything
  std::vector<Box> items_;
  std::vector<int> agentOf_;  // entity -> agent index, -1 for other entities
  std::vector<osg::Vec3> noseVertices_;
  std::vector<PixelRect> panelChanges_;
  double rimHeight_ = 0;      // walls are drawn this high (0: as they are)
  bool floorBuilt_ = false;
  bool hooksFound_ = false;
  std::vector<VisualHook*> hooks_;
  // For the legend: every mode shown so far ("GROUP: mode" with several
  // groups), with its colour.
  std::map<std::string, core::Colour> modesSeen_;
};

}  // namespace ves::render
