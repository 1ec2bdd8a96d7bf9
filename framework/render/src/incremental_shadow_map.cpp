#include "incremental_shadow_map.h"

#include <osgUtil/CullVisitor>

#include "rect_clear.h"

namespace ves::render {

namespace {

// Depth 1 in the shadow map's changed rectangles, before its passes.
struct ClearChanged : osg::Drawable {
  ClearChanged(const ScissorPasses* p, int texels) : passes(p), clear(new RectClear(texels, texels)) {
    setUseDisplayList(false);
    setCullingActive(false);
  }
  void drawImplementation(osg::RenderInfo& info) const override { (*clear)(info, passes->rects(), osg::Vec4(1, 1, 1, 1)); }
  osg::BoundingBox computeBoundingBox() const override { return {-1, -1, -1, 1, 1, 1}; }
  const ScissorPasses* passes;  // the scene's, which owns this drawable's technique
  osg::ref_ptr<RectClear> clear;
};

}  // namespace

IncrementalShadowMap::IncrementalShadowMap(ScissorPasses* passes, int texels) : passes_(passes), texels_(texels) {
  setTextureSize(osg::Vec2s(static_cast<short>(texels), static_cast<short>(texels)));
  passes_->setPrelude(new ClearChanged(passes, texels));
}

void IncrementalShadowMap::cull(osgUtil::CullVisitor& cv) {
  // The map's camera is made by the technique's first traversal.
  if (!adopted_ && _camera.valid()) {
    adopted_ = true;
    _camera->setClearMask(0);
    passes_->allow(_camera.get());
  }
  osgShadow::ShadowMap::cull(cv);
  if (!_camera.valid()) return;
  const osg::Matrixd vp = _camera->getViewMatrix() * _camera->getProjectionMatrix();
  lightMoved_ = !valid_ || vp != lightViewProjection_;
  lightViewProjection_ = vp;
  valid_ = true;
}

}  // namespace ves::render
