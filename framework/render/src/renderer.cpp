#include "ves/render/renderer.h"

#include <osg/Texture2D>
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

// Reads the resolved colour texture back after the frame is drawn.
struct ReadTexture : osg::Camera::DrawCallback {
  ReadTexture(osg::Texture2D* t, osg::Image* i) : texture(t), image(i) {}
  void operator()(osg::RenderInfo& info) const override {
    osg::Texture::TextureObject* object = texture->getTextureObject(info.getContextID());
    if (!object) return;
    glBindTexture(GL_TEXTURE_2D, object->id());
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, image->data());
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  osg::Texture2D* texture;
  osg::Image* image;
};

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
  osg::ref_ptr<osg::Texture2D> texture;         // otherwise what the camera's framebuffer object holds
  osg::ref_ptr<osg::Image> target;              // and its pixels, read back after each frame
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
  if (multisampled) {
    impl_->multisample = new MultisampleTarget(w, h);
    impl_->multisample->attach(*cam);
  } else {
    cam->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
    impl_->target = new osg::Image;
    impl_->target->allocateImage(w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    impl_->texture = new osg::Texture2D;
    impl_->texture->setTextureSize(w, h);
    impl_->texture->setInternalFormat(GL_RGBA8);
    impl_->texture->setSourceFormat(GL_RGBA);
    impl_->texture->setSourceType(GL_UNSIGNED_BYTE);
    impl_->texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    impl_->texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    cam->attach(osg::Camera::COLOR_BUFFER, impl_->texture.get());
    cam->setFinalDrawCallback(new ReadTexture(impl_->texture.get(), impl_->target.get()));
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
  if (impl_->multisample) {
    if (!impl_->multisample->complete()) throw std::runtime_error("OSMesa: no 4-sample framebuffer for anti-aliasing (try --msaa 0 or 8)");
    impl_->image.rgba = impl_->context->pixels();
  } else {
    downsample(impl_->target->data(), impl_->scale, impl_->image);
  }
  return impl_->image;
}

std::optional<core::Vec2> Renderer::project(double x, double y, double z) const {
  const osg::Vec3d ndc = osg::Vec3d(x, y, z) * impl_->view * impl_->projection;
  if (ndc.x() < -1 || ndc.x() > 1 || ndc.y() < -1 || ndc.y() > 1) return std::nullopt;
  return core::Vec2{(ndc.x() + 1) / 2 * options_.width, (ndc.y() + 1) / 2 * options_.height};
}

}  // namespace ves::render
