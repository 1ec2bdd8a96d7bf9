#pragma once
// Incremental frames: the scene is drawn once per changed rectangle, each
// pass scissored to its rectangle, and only what meets the rectangle is
// drawn in it; the rest of the picture keeps the last frame's pixels. The
// pixels drawn are the very ones a whole redraw gives (the same triangles,
// the same order, only clipped), so an incremental film is a full one.
//
// ScissorPasses holds this frame's rectangles; a PassGroup repeats its
// children once per rectangle for the cameras named; a RectCull on a node
// skips it in a pass whose rectangle its pixels do not meet. The shadow map
// is drawn the same way, by passes of its own over its changed texels
// (incremental_shadow_map.h): a node then has a rectangle in each.
#include <osg/Camera>
#include <osg/Drawable>
#include <osg/Group>
#include <osg/NodeCallback>
#include <osg/StateSet>
#include <utility>
#include <vector>

#include "dirty_rects.h"

namespace ves::render {

class ScissorPasses : public osg::Referenced {
 public:
  ScissorPasses();
  // `multisampled`: the passes are drawn into the multisample framebuffer.
  // Then each pass's scissor reaches one pixel past its rectangle's right
  // and top edges: llvmpipe leaves out the samples right of the middle of a
  // scissor's last column (and above that of its last row); those of the
  // pixel beyond that get drawn belong to no rectangle (they are a pixel
  // apart), are never resolved, and are cleared before they next are. And
  // the passes may be handed to llvmpipe a few at a time (glFlush); not when
  // drawing into OSMesa's own buffer, where each glFlush also copies the
  // whole picture out.
  void set(const std::vector<PixelRect>& rects, bool multisampled);
  const std::vector<PixelRect>& rects() const { return rects_; }
  void allow(const osg::Camera* camera) { cameras_.push_back(camera); }
  bool allows(const osg::Camera* camera) const;
  // The rectangle of the pass being culled; null outside passes.
  const PixelRect* current() const { return current_; }
  // Drawn before the passes, in every camera they are for (the shadow
  // map's clear of its changed texels).
  void setPrelude(osg::Drawable* drawable) { prelude_ = drawable; }

 private:
  friend class PassGroup;
  std::vector<PixelRect> rects_;
  std::vector<osg::ref_ptr<osg::StateSet>> states_;  // a scissor per rectangle, kept from frame to frame
  std::vector<const osg::Camera*> cameras_;
  const PixelRect* current_ = nullptr;
  bool mayFlush_ = false;
  osg::ref_ptr<osg::Drawable> flush_;
  osg::ref_ptr<osg::StateSet> flushState_;
  osg::ref_ptr<osg::Drawable> prelude_;
  osg::ref_ptr<osg::StateSet> preludeState_;
};

// `flushPoints`: this group ends every few passes with a glFlush, when the
// passes may flush (one group of the scene does, for all). `shadowPasses`:
// the shadow map's, for the group holding what casts shadows.
class PassGroup : public osg::Group {
 public:
  explicit PassGroup(ScissorPasses* passes, bool flushPoints = false, ScissorPasses* shadowPasses = nullptr)
      : passes_(passes), shadowPasses_(shadowPasses), flushPoints_(flushPoints) {}
  void traverse(osg::NodeVisitor& nv) override;

 private:
  osg::ref_ptr<ScissorPasses> passes_, shadowPasses_;
  bool flushPoints_;
};

// Cull callback: the node's pixels lie within `rect` (kept up to date by its owner).
// A RectGroup reads it too, to skip the child before visiting it at all.
struct RectCull : osg::NodeCallback {
  explicit RectCull(const ScissorPasses* p, const ScissorPasses* shadow = nullptr) : passes(p), shadowPasses(shadow) {}
  void operator()(osg::Node* node, osg::NodeVisitor* nv) override;
  // The pass being culled and this node's rectangle in its picture (null: none).
  std::pair<const PixelRect*, const PixelRect*> pass() const;
  const ScissorPasses* passes;  // owned by the scene, which owns this callback's node
  const ScissorPasses* shadowPasses;
  PixelRect rect, shadowRect;  // its pixels, its shadow map texels
};

// A group of many small nodes (the boxes), each with a RectCull: in a pass
// it visits only the children whose rectangle meets the pass's, so the
// others cost no visit (their transform and state would be set up first).
class RectGroup : public osg::Group {
 public:
  void traverse(osg::NodeVisitor& nv) override;
};

// The same for one drawable (a text: drawing one costs llvmpipe far more
// than its few pixels).
struct DrawableRectCull : osg::DrawableCullCallback {
  explicit DrawableRectCull(const ScissorPasses* p) : passes(p) {}
  bool cull(osg::NodeVisitor*, osg::Drawable*, osg::RenderInfo*) const override;
  const ScissorPasses* passes;
  PixelRect rect;
};

}  // namespace ves::render
