// What changed since the last picture, as pixel rectangles: each box's
// pixels (and in a shadowed view its shadow's) where it was and where it is.
#include "scene.h"

#include <algorithm>
#include <cmath>

namespace ves::render {

namespace {

// The bounds, in pixels of a width x height picture, of points seen through
// a view and projection; `behind` once a point is behind the eye.
struct ProjectedBounds {
  const osg::Matrixd& viewProjection;
  int width, height;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  bool behind = false;
  void add(const osg::Vec3d& p) {
    const osg::Vec4d q = osg::Vec4d(p, 1) * viewProjection;
    if (q.w() < 1e-9) {
      behind = true;
      return;
    }
    const double x = (q.x() / q.w() + 1) / 2 * width, y = (q.y() / q.w() + 1) / 2 * height;
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  }
  PixelRect around(double margin) const { return PixelRect::around(x0, y0, x1, y1, margin); }
};

}  // namespace

// The shadow map's projection is made from the bounds of what casts
// shadows, each frame; one agent leaving those bounds would move every
// shadow a little. An empty drawing spanning the arena, its walls and room
// above the agents keeps the bounds (and the shadows) still, so pixels
// away from a change stay right.
void Scene::buildShadowFrame(const plugin::Simulation& sim) {
  const core::WorldConfig& cfg = sim.world().config();
  frame_ = osg::BoundingBoxd(cfg.minX, cfg.minY, 0, cfg.maxX, cfg.maxY, 3 * rimHeight_);
  for (const Box& b : items_)
    if (b.visible) frame_.expandBy(b.world);
  auto g = new osg::Geometry;
  auto v = new osg::Vec3Array;
  v->push_back(osg::Vec3(frame_.xMin(), frame_.yMin(), frame_.zMin()));
  v->push_back(osg::Vec3(frame_.xMax(), frame_.yMax(), frame_.zMax()));
  g->setVertexArray(v);  // no primitives: it bounds, and draws nothing
  shadowFrame_->addDrawable(g);
  if (shadowMap_) shadowTexel_ = 2 * frame_.radius() / shadowMap_->texels();
  // Which way shadows fall: away from the light, as OSG's orthographic
  // shadow camera sees it (from far along the light's direction, measured
  // from the origin, towards the frame's centre); both, to be sure.
  osg::Vec3d fromCamera = frame_.center() - lightDirection_ * (20 * frame_.radius());
  fromCamera.normalize();
  shadowDirections_ = {-lightDirection_, fromCamera};
}

// A world box's pixels: its corners projected, with (in a shadowed view)
// where its shadow can fall on the floor and the shadow map's blur, and a
// margin. The whole picture if a corner is behind the camera.
PixelRect Scene::screenRect(const osg::BoundingBoxd& box, const osg::Matrixd& viewProjection) const {
  // The corners and, in a shadowed view, where each corner's shadow meets
  // the floor: what the box and its shadow cover on any receiver lies in
  // the hull of these (the floor is the lowest receiver), so its pixels lie
  // within their projections' bounds. The box is first grown by the shadow
  // map's blur.
  osg::BoundingBoxd b = box;
  if (shadowTexel_ > 0) {
    const double pad = 3 * shadowTexel_;
    b = osg::BoundingBoxd(box._min - osg::Vec3d(pad, pad, pad), box._max + osg::Vec3d(pad, pad, pad));
  }
  const int w = width_ * scale_, h = height_ * scale_;
  ProjectedBounds bounds{viewProjection, w, h};
  for (int i = 0; i < 8; ++i) {
    const osg::Vec3d c = b.corner(static_cast<unsigned>(i));
    bounds.add(c);
    if (shadowTexel_ > 0 && c.z() > 0)
      for (const osg::Vec3d& d : shadowDirections_) bounds.add(c + d * (c.z() / -d.z()));
  }
  if (bounds.behind) return {0, 0, w, h};
  // What a box draws reaches up to a pixel past its projected corners
  // (render_incremental_test fails with no margin, passes with one); one
  // more to spare.
  return bounds.around(2 * scale_);
}

// Each box's rectangle now, and for a box that changed, its rectangles
// then and now added to `changed`. False if a box is beyond the shadow
// frame (now or at the last update).
bool Scene::boxesChanged(const osg::Matrixd& viewProjection, DirtyRects& changed) {
  bool beyond = false;
  for (std::size_t i = 0; i < items_.size(); ++i) {
    Box& b = items_[i];
    if (!b.changed) continue;
    if (b.cull->rect.area() > 0) changed.add(b.cull->rect);
    b.cull->rect = {};
    if (!b.visible) continue;
    b.world = osg::BoundingBoxd();
    for (int k = 0; k < 8; ++k) {
      const osg::Vec3d c((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 0.5 : -0.5);
      b.world.expandBy(c * b.matrix);
    }
    if (agentOf_[i] >= 0) b.world.zMax() += 0.05 * (b.world.xMax() - b.world.xMin());  // its nose
    if (frame_.valid() && !(frame_.contains(b.world._min) && frame_.contains(b.world._max))) beyond = true;
    b.cull->rect = screenRect(b.world, viewProjection);
    changed.add(b.cull->rect);
  }
  const bool wasBeyond = beyondFrame_;
  beyondFrame_ = beyond;
  shadowsUnbounded_ = beyond || wasBeyond;
  return !beyond && !wasBeyond;
}

// A box's texels in the shadow map: its corners' bounds in the light's
// projection (rasterising writes only texels whose centres lie within),
// and a texel to spare (render_incremental_test passes with none).
PixelRect Scene::lightRect(const osg::BoundingBoxd& box) const {
  ProjectedBounds bounds{shadowMap_->lightViewProjection(), shadowMap_->texels(), shadowMap_->texels()};
  for (int i = 0; i < 8; ++i) bounds.add(box.corner(static_cast<unsigned>(i)));
  return bounds.around(1);
}

// The shadow map's texels that boxes placed, shown or hidden since the last
// update covered then and cover now. With the light's projection unknown or
// new, every box's rectangle is made anew (and the map is drawn whole).
// Before the first, a box may be anywhere in it.
void Scene::shadowsChanged() {
  if (!shadowMap_) return;
  if (!shadowMap_->valid()) {  // no projection yet: each box anywhere in the map (drawn whole)
    for (Box& b : items_) b.cull->shadowRect = shadowChanged_.whole();
    return;
  }
  relight_ = shadowMap_->lightMoved();
  for (Box& b : items_) {
    if (!relight_ && !b.moved) continue;
    if (!relight_ && b.cull->shadowRect.area() > 0) shadowChanged_.add(b.cull->shadowRect);
    b.cull->shadowRect = b.visible ? lightRect(b.world) : PixelRect{};
    if (!relight_ && b.cull->shadowRect.area() > 0) shadowChanged_.add(b.cull->shadowRect);
  }
}

const std::vector<PixelRect>& Scene::shadowRects(bool whole, int maxRects, long passPixels) {
  if (whole || relight_ || shadowsUnbounded_ || !shadowMap_->valid()) {
    shadowChanged_.clear();
    shadowChanged_.addWhole();
  }
  return shadowChanged_.merged(maxRects, passPixels);
}

double Scene::shadowDrawn() {
  long texels = 0;
  for (const PixelRect& r : shadowPasses_->rects()) texels += r.area();
  shadowChanged_.clear();
  return double(texels) / double(shadowChanged_.whole().area());
}

bool Scene::lightMoved() const { return shadowMap_ && shadowMap_->lightMoved(); }

}  // namespace ves::render
