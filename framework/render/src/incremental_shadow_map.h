#pragma once
// osgShadow's ShadowMap, its map redrawn only where casters changed: the
// map's camera clears nothing itself; the changed texel rectangles are
// cleared (a prelude of the passes) and the casters that meet each drawn
// under its scissor, as the picture's passes are (scissor_passes.h). The
// texels left alone hold what a whole redraw would give them: the same
// casters, the same projection. Redrawing the whole 1,024 x 1,024 map each
// frame cost a shadowed perspective picture a sixth of its time.
#include <osgShadow/ShadowMap>

#include "scissor_passes.h"

namespace ves::render {

class IncrementalShadowMap : public osgShadow::ShadowMap {
 public:
  IncrementalShadowMap(ScissorPasses* passes, int texels);
  void cull(osgUtil::CullVisitor& cv) override;
  // The light's view and projection as the last cull made them; `valid`
  // false before the first.
  const osg::Matrixd& lightViewProjection() const { return lightViewProjection_; }
  bool valid() const { return valid_; }
  // The last cull's projection differed from the one before (or was the first).
  bool lightMoved() const { return lightMoved_; }
  int texels() const { return texels_; }

 private:
  osg::ref_ptr<ScissorPasses> passes_;
  int texels_;
  osg::Matrixd lightViewProjection_;
  bool valid_ = false, lightMoved_ = true, adopted_ = false;
};

}  // namespace ves::render
