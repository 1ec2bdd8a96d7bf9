#pragma once
// Lines over the scene, rebuilt each render: the world's segments (the data
// line), sensor rays, avoidance forces, trails of past positions, and a ring
// around the followed agent. Unlit, so they read the same in any light.
#include <osg/Geode>
#include <osg/Geometry>
#include <deque>
#include <vector>

#include "ves/plugin/simulation.h"
#include "ves/plugin/visuals.h"
#include "ves/render/render_options.h"

namespace ves::render {

class OverlayLines {
 public:
  OverlayLines(const RenderOptions& options, int scale);
  osg::Geode* node() const { return geode_.get(); }
  void update(const plugin::Simulation& sim, const plugin::Visuals& visuals);
  // Whether the last update drew other lines than the one before.
  bool changed() const { return changed_; }

 private:
  void add(core::Vec2 a, core::Vec2 b, double za, double zb, const osg::Vec4& colour);
  RenderOptions options_;
  osg::ref_ptr<osg::Geode> geode_;
  osg::ref_ptr<osg::Geometry> lines_;
  std::vector<std::deque<core::Vec2>> trails_;  // per agent: positions at the last renders
  std::uint64_t lastFrame_ = ~std::uint64_t(0);
  std::vector<osg::Vec3> lastVertices_;
  std::vector<osg::Vec4> lastColours_;
  bool changed_ = true;
};

}  // namespace ves::render
