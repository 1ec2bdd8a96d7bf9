#include "ves/render/renderer.h"

#include <osg/Camera>
#include <osgText/Font>
#include <osgViewer/Viewer>

#include <malloc.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "osmesa_context.h"
#include "camera_rig.h"
#include "multisample_target.h"
#include "rect_clear.h"
#include "scene.h"
#include "scissor_passes.h"

namespace ves::render {

namespace {

// Pixels of `rect` (of the drawn buffer, multiples of scale) into the
// image: each scale x scale block of src (RGBA rows, bottom first) averaged.
void copyRect(const unsigned char* src, int scale, const PixelRect& rect, Image& out) {
  const std::size_t w = static_cast<std::size_t>(out.width), s = static_cast<std::size_t>(scale);
  const std::size_t x0 = std::size_t(rect.x0) / s, x1 = std::size_t(rect.x1) / s;
  const std::size_t y0 = std::size_t(rect.y0) / s, y1 = std::size_t(rect.y1) / s;
  if (scale == 1) {
    for (std::size_t y = y0; y < y1; ++y) std::memcpy(&out.rgba[(y * w + x0) * 4], src + (y * w + x0) * 4, (x1 - x0) * 4);
    return;
  }
  const std::size_t rowIn = w * s * 4, n = s * s;
  for (std::size_t y = y0; y < y1; ++y) {
    unsigned char* o = &out.rgba[(y * w + x0) * 4];
    for (std::size_t x = x0; x < x1; ++x, o += 4) {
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

// A pass costs about as much as drawing this many more pixels (llvmpipe on
// two cores: the floor's lines and the panels set up again); rectangles
// nearer than that are drawn as one. More than kMaxPasses are merged.
// Measured with the thesis scene's 24 agents (ves bench render, top view,
// 4x): 12 passes and 6,000 pixels gave 220 frames/s, 1,500 pixels 260-270.
// Since passes are flushed to llvmpipe as they are issued, smaller is
// better: 1,500 358, 800 367-385, 400 397 frames/s (interleaved runs; in a
// slower sitting 258 against 276); the shadowed perspective the same.
constexpr long kPassPixels = 400;
constexpr int kMaxPasses = 32;
const osg::Vec4 kBackground(0.93f, 0.93f, 0.95f, 1);

// Before the main camera draws (after the shadow map's pass): its target
// bound and the changed rectangles cleared.
struct BeginFrame : osg::Camera::DrawCallback {
  BeginFrame(MultisampleTarget* t, const ScissorPasses* p, int w, int h) : target(t), passes(p), clear(new RectClear(w, h)) {}
  void operator()(osg::RenderInfo& info) const override {
    if (target) target->bind(info);
    (*clear)(info, passes->rects(), kBackground);
  }
  osg::ref_ptr<MultisampleTarget> target;
  const ScissorPasses* passes;  // the scene's, which outlives the viewer's frames
  osg::ref_ptr<RectClear> clear;
};

// After it: the changed rectangles resolved into OSMesa's buffer.
struct EndFrame : osg::Camera::DrawCallback {
  EndFrame(MultisampleTarget* t, const ScissorPasses* p) : target(t), passes(p) {}
  void operator()(osg::RenderInfo& info) const override { target->resolve(info, passes->rects()); }
  osg::ref_ptr<MultisampleTarget> target;
  const ScissorPasses* passes;
};

}  // namespace

struct Renderer::Impl {
  osg::ref_ptr<osgViewer::Viewer> viewer;
  osg::ref_ptr<OsmesaContext> context;
  osg::ref_ptr<MultisampleTarget> multisample;  // --msaa 2 or 4: drawn here, resolved into the context's buffer
  std::unique_ptr<Scene> scene;
  Image image;
  int scale = 1;  // supersampling: drawn at scale x the image size
  osg::Matrixd view, projection;
  bool drawn = false;  // a first picture exists to change
  double redrawn = 0, shadowRedrawn = 0;
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>()), options_(options) {
  RenderOptions checked = options;
  checked.setSize(options.width, options.height);  // throws for a bad size or sample count
  checked.setMsaa(options.msaa);
  // llvmpipe allocates and frees buffers of a megabyte or so every frame;
  // with glibc's default the top of the heap goes back to the kernel after
  // each and is faulted in again the next frame (a tenth of a shadowed
  // frame's time). Kept instead, up to 64 MiB.
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  // The texts (HUD, legend, ids) are drawn at their glyphs' size or larger,
  // so without mipmaps (the same pixels). Generating them renders into the
  // glyph texture, and llvmpipe 22 then waits for every queued draw whenever
  // a text binds it (a render target of a scene it keeps for reuse).
  osgText::Font::getDefaultFont()->setMinFilterHint(osg::Texture::LINEAR);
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
  // before render() reads the buffer. The camera clears nothing: only the
  // changed rectangles are cleared (and redrawn).
  cam->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER);
  if (multisampled) impl_->multisample = new MultisampleTarget(w, h);
  cam->setPreDrawCallback(new BeginFrame(impl_->multisample.get(), &impl_->scene->passes(), w, h));
  if (multisampled) cam->setFinalDrawCallback(new EndFrame(impl_->multisample.get(), &impl_->scene->passes()));
  cam->setClearMask(0);
  impl_->scene->passes().allow(cam);
  cam->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  v.setLightingMode(osg::View::NO_LIGHT);  // the scene's key light instead of a headlight
  v.setSceneData(impl_->scene->root());
  impl_->scene->attachShadows();
  v.realize();
  impl_->image.width = options.width;
  impl_->image.height = options.height;
  impl_->image.rgba.assign(std::size_t(options.width) * std::size_t(options.height) * 4, 0);
}

Renderer::~Renderer() = default;

const Image& Renderer::render(const plugin::Simulation& sim) {
  const CameraPose pose = cameraPose(options_, sim);
  const int scale = impl_->scale;
  DirtyRects changed(options_.width * scale, options_.height * scale, scale);
  const bool bounded = impl_->scene->update(sim, pose, changed);
  const bool firstOrAlways = !impl_->drawn || !options_.incremental;
  const bool whole = !bounded || firstOrAlways;
  if (whole) {
    changed.clear();
    changed.addWhole();
  }
  impl_->drawn = true;
  const std::vector<PixelRect>& rects = changed.merged(kMaxPasses, kPassPixels);
  long pixels = 0;
  for (const PixelRect& r : rects) pixels += r.area();
  impl_->redrawn = double(pixels) / double(changed.whole().area());
  if (rects.empty()) {
    impl_->shadowRedrawn = 0;
    return impl_->image;  // the last picture still shows it (the shadow map's changes wait)
  }
  impl_->scene->passes().set(rects, impl_->multisample != nullptr);
  ScissorPasses* shadowPasses = impl_->scene->shadowPasses();
  if (shadowPasses) shadowPasses->set(impl_->scene->shadowRects(firstOrAlways, kMaxPasses, kPassPixels), false);
  impl_->view = pose.view;
  impl_->projection = pose.projection;
  osg::Camera* cam = impl_->viewer->getCamera();
  cam->setProjectionMatrix(impl_->projection);
  cam->setViewMatrix(impl_->view);
  impl_->viewer->frame();
  if (shadowPasses) {
    impl_->shadowRedrawn = impl_->scene->shadowDrawn();
    // The light's projection changed in this frame's cull, so the map's
    // changed texels were reckoned in the old one: drawn again, whole.
    if (impl_->scene->lightMoved() && impl_->shadowRedrawn < 1) {
      changed.clear();
      changed.addWhole();
      impl_->scene->passes().set(changed.merged(kMaxPasses, kPassPixels), impl_->multisample != nullptr);
      shadowPasses->set(impl_->scene->shadowRects(true, kMaxPasses, kPassPixels), false);
      impl_->viewer->frame();
      impl_->shadowRedrawn = impl_->scene->shadowDrawn();
    }
  }
  if (impl_->multisample && !impl_->multisample->complete())
    throw std::runtime_error("OSMesa: no 4-sample framebuffer for anti-aliasing (try --msaa 0 or 8)");
  const std::vector<PixelRect>& drawn = impl_->scene->passes().rects();
  for (const PixelRect& r : drawn) copyRect(impl_->context->pixels().data(), scale, r, impl_->image);
  return impl_->image;
}

double Renderer::redrawnShare() const { return impl_->redrawn; }

double Renderer::shadowMapRedrawnShare() const { return impl_->shadowRedrawn; }

std::optional<core::Vec2> Renderer::project(double x, double y, double z) const {
  const osg::Vec3d ndc = osg::Vec3d(x, y, z) * impl_->view * impl_->projection;
  if (ndc.x() < -1 || ndc.x() > 1 || ndc.y() < -1 || ndc.y() > 1) return std::nullopt;
  return core::Vec2{(ndc.x() + 1) / 2 * options_.width, (ndc.y() + 1) / 2 * options_.height};
}

}  // namespace ves::render
