#include "ves/render/renderer.h"

#include <osg/Camera>
#include <osgViewer/Viewer>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "osmesa_context.h"
#include "camera_rig.h"
#include "multisample_target.h"
#include "scene.h"

namespace ves::render {

namespace {

// The average of each scale x scale block of src (RGBA rows, bottom first).
void downsample(const unsigned char* src, int scale, Image& out) {
  const std::size_t w = static_cast<std::size_t>(out.width), h = static_cast<std::size_t>(out.height);
  out.rgba.resize(w * h * 4);
  if (scale == 1) {
    std::memcpy(out.rgba.data(), src, out.rgba.size());
    return;
  }
  const std::size_t s = static_cast<std::size_t>(scale), rowIn = w * s * 4, n = s * s;
  for (std::size_t y = 0; y < h; ++y) {
    unsigned char* o = &out.rgba[y * w * 4];
    for (std::size_t x = 0; x < w; ++x, o += 4) {
      unsigned sum[4] = {0, 0, 0, 0};
      for (std::size_t dy = 0; dy < s; ++dy) {
        const unsigned char* p = src + (y * s + dy) * rowIn + x * s * 4;
        for (std::size_t dx = 0; dx < s; ++dx, p += 4)
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
      }
      for (int c = 0; c < 4; ++c) o[c] = static_cast<unsigned char>((sum[c] + n / 2) / n);
    }
  }
}

}  // namespace

struct Renderer::Impl {
  osg::ref_ptr<osgViewer::Viewer> viewer;
  osg::ref_ptr<OsmesaContext> context;
  osg::ref_ptr<MultisampleTarget> multisample;  // --msaa 2 or 4: drawn here, resolved into the context's buffer
  std::unique_ptr<Scene> scene;
  Image image;
  int scale = 1;  // supersampling: drawn at scale x the image size
  osg::Matrixd view, projection;
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>()), options_(options) {
  RenderOptions checked = options;
  checked.setSize(options.width, options.height);  // throws for a bad size or sample count
  checked.setMsaa(options.msaa);
  // 2 or 4 samples: multisampling (llvmpipe keeps 4). 8: supersampling on
  // an ordered grid, drawn at 3 x 3 the size and averaged down.
  const bool multisampled = options.msaa > 0 && options.msaa <= MultisampleTarget::kSamples;
  impl_->scale = options.msaa > MultisampleTarget::kSamples ? 3 : 1;
  while (impl_->scale > 1 && impl_->scale * std::max(options.width, options.height) > 8192) --impl_->scale;
  const int w = options.width * impl_->scale, h = options.height * impl_->scale;
  impl_->context = new OsmesaContext(w, h);
  impl_->scene = std::make_unique<Scene>(options, options.width, options.height, impl_->scale);
  impl_->viewer = new osgViewer::Viewer;
  osgViewer::Viewer& v = *impl_->viewer;
  v.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  v.setKeyEventSetsDone(0);
  osg::Camera* cam = v.getCamera();
  cam->setGraphicsContext(impl_->context);
  cam->setViewport(0, 0, w, h);
  // Into OSMesa's own buffer (no read-back), through the multisampled
  // framebuffer when there is one; the frame's swap (glFinish) completes it
  // before render() reads the buffer.
  cam->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER);
  if (multisampled) {
    impl_->multisample = new MultisampleTarget(w, h);
    impl_->multisample->attach(*cam);
  }
  cam->setClearColor(osg::Vec4(0.93f, 0.93f, 0.95f, 1));
  cam->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  v.setLightingMode(osg::View::NO_LIGHT);  // the scene's key light instead of a headlight
  v.setSceneData(impl_->scene->root());
  impl_->scene->attachShadows();
  v.realize();
  impl_->image.width = options.width;
  impl_->image.height = options.height;
}

Renderer::~Renderer() = default;

const Image& Renderer::render(const plugin::Simulation& sim) {
  const CameraPose pose = cameraPose(options_, sim);
  impl_->scene->update(sim, pose.unitsPerPixel);
  impl_->view = pose.view;
  impl_->projection = pose.projection;
  osg::Camera* cam = impl_->viewer->getCamera();
  cam->setProjectionMatrix(impl_->projection);
  cam->setViewMatrix(impl_->view);
  impl_->viewer->frame();
  if (impl_->multisample && !impl_->multisample->complete())
    throw std::runtime_error("OSMesa: no 4-sample framebuffer for anti-aliasing (try --msaa 0 or 8)");
  downsample(impl_->context->pixels().data(), impl_->scale, impl_->image);
  return impl_->image;
}

std::optional<core::Vec2> Renderer::project(double x, double y, double z) const {
  const osg::Vec3d ndc = osg::Vec3d(x, y, z) * impl_->view * impl_->projection;
  if (ndc.x() < -1 || ndc.x() > 1 || ndc.y() < -1 || ndc.y() > 1) return std::nullopt;
  return core::Vec2{(ndc.x() + 1) / 2 * options_.width, (ndc.y() + 1) / 2 * options_.height};
}

}  // namespace ves::render
