#pragma once
// What is drawn over the picture in pixels: the HUD (frame, simulated time,
// blocks placed, agents) on a panel legible over any background, the legend
// (behaviour modes and the world's things), and the top view's scale bar.
#include <osg/Camera>
#include <osg/Geode>
#include <osg/Geometry>
#include <osgText/Text>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dirty_rects.h"
#include "ves/render/mode_palette.h"
#include "scissor_passes.h"
#include "ves/plugin/simulation.h"
#include "ves/plugin/visuals.h"
#include "ves/render/render_options.h"

namespace ves::render {

class ScreenPanels {
 public:
  ScreenPanels(const RenderOptions& options, int width, int height);
  osg::Camera* node() const { return camera_.get(); }
  void update(const plugin::Simulation& sim, const plugin::Visuals& visuals, double unitsPerPixel,
              const std::map<std::string, core::Colour>& modes);
  // Where the last update changed what the panels show (pixels of the
  // image): each quad or text that is new, gone or not as before, where it
  // was and where it is.
  void changes(std::vector<PixelRect>& out) const;
  // Draws the panels through `group` (the scissored passes of incremental
  // frames), each text only in the passes it meets; `scale`: buffer pixels
  // per image pixel.
  void drawThrough(osg::Group* group, const ScissorPasses* passes, int scale);

 private:
  osgText::Text* text(const std::string& s, float x, float y, float size = 14.0f);
  float lineOfWords(const std::string& s, float x, float y, float size = 14.0f);
  float advance(char c, float size);
  void quad(float x0, float y0, float x1, float y1, const osg::Vec4& colour);
  void panelBehind(float x0, float y0, float x1, float y1);

  RenderOptions options_;
  int width_, height_;
  osg::ref_ptr<osg::Camera> camera_;
  osg::ref_ptr<osg::Geode> geode_;
  osg::ref_ptr<osg::Geometry> quads_;
  std::vector<osg::ref_ptr<osgText::Text>> texts_;
  std::vector<osg::ref_ptr<DrawableRectCull>> textCulls_;
  osg::ref_ptr<osgText::Text> measure_;  // never drawn
  std::map<std::pair<char, float>, float> advances_;
  const ScissorPasses* passes_ = nullptr;
  int scale_ = 1;
  std::size_t used_ = 0;
  struct Piece {
    PixelRect rect;
    std::string what;  // its text or corners and colour, position and size
    bool operator==(const Piece&) const = default;
  };
  std::vector<Piece> pieces_, lastPieces_;
};

}  // namespace ves::render
