#pragma once
// An OSG graphics context that renders into memory with OSMesa: no X server,
// no GPU. Binaries using it must link libOSMesa ahead of anything that pulls
// in GLVND's libGL, or OSG's GL lookups find the wrong library and every
// image comes out black (see REFERENCE.md).
#include <GL/osmesa.h>
#include <osg/GraphicsContext>

#include <vector>

namespace ves::render {

class OsmesaContext : public osg::GraphicsContext {
 public:
  OsmesaContext(int width, int height);

  bool valid() const override { return context_ != nullptr; }
  bool realizeImplementation() override;
  bool isRealizedImplementation() const override { return realized_; }
  void closeImplementation() override;
  bool makeCurrentImplementation() override;
  bool makeContextCurrentImplementation(osg::GraphicsContext*) override { return makeCurrentImplementation(); }
  bool releaseContextImplementation() override { return true; }
  void bindPBufferToTextureImplementation(GLenum) override {}
  void swapBuffersImplementation() override;

  // The colour buffer, bottom row first, RGBA.
  const std::vector<unsigned char>& pixels() const { return buffer_; }

 protected:
  ~OsmesaContext() override;

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
  int width_, height_;
  bool realized_ = false;
};

}  // namespace ves::render
