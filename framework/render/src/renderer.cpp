#include "ves/render/renderer.h"

#include <osgViewer/Viewer>

#include <cstring>
#include <sstream>
#include <stdexcept>

#include "osmesa_context.h"
#include "scene.h"

namespace ves::render {

CameraSpec CameraSpec::parse(const std::string& text) {
  CameraSpec c;
  if (text == "top") c.kind = Kind::top;
  else if (text == "perspective") c.kind = Kind::perspective;
  else if (text == "follow") c.kind = Kind::follow;
  else if (text.rfind("follow:", 0) == 0 && text.size() > 7 && text.size() <= 16 &&
           text.find_first_not_of("0123456789", 7) == std::string::npos) {  // at most 9 digits: fits an int
    c.kind = Kind::follow;
    c.agent = std::stoi(text.substr(7));
  } else {
    throw std::invalid_argument("camera '" + text + "' is not top, perspective, follow or follow:AGENT");
  }
  return c;
}

void RenderOptions::parseOverlays(const std::string& list) {
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "dataline") dataline = true;
    else if (item == "rays") rays = true;
    else if (item == "forces") forces = true;
    else if (!item.empty()) throw std::invalid_argument("overlay '" + item + "' is not dataline, rays or forces");
  }
}

struct Renderer::Impl {
  osg::ref_ptr<osgViewer::Viewer> viewer;
  osg::ref_ptr<OsmesaContext> context;
  std::unique_ptr<Scene> scene;
  Image image;
  osg::Matrixd view, projection;
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>()), options_(options) {
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
    throw std::invalid_argument("image size must be between 16x16 and 8192x8192");
  impl_->context = new OsmesaContext(options.width, options.height);
  impl_->scene = std::make_unique<Scene>(options, options.width, options.height);
  impl_->viewer = new osgViewer::Viewer;
  osgViewer::Viewer& v = *impl_->viewer;
  v.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  v.setKeyEventSetsDone(0);
  osg::Camera* cam = v.getCamera();
  cam->setGraphicsContext(impl_->context);
  cam->setViewport(0, 0, options.width, options.height);
  cam->setDrawBuffer(GL_FRONT);
  cam->setReadBuffer(GL_FRONT);
  cam->setClearColor(osg::Vec4(0.93f, 0.93f, 0.95f, 1));
  cam->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  v.setLightingMode(osg::View::HEADLIGHT);
  v.setSceneData(impl_->scene->root());
  v.realize();
  impl_->image.width = options.width;
  impl_->image.height = options.height;
}

Renderer::~Renderer() = default;

const Image& Renderer::render(const plugin::Simulation& sim) {
  impl_->scene->update(sim);
  const core::WorldConfig& cfg = sim.world().config();
  const double cx = (cfg.minX + cfg.maxX) / 2, cy = (cfg.minY + cfg.maxY) / 2;
  const double sx = cfg.maxX - cfg.minX, sy = cfg.maxY - cfg.minY, size = std::max(sx, sy);
  const double aspect = double(options_.width) / options_.height;
  osg::Camera* cam = impl_->viewer->getCamera();
  switch (options_.camera.kind) {
    case CameraSpec::Kind::top: {
      // The whole arena, north up, square cells whatever the aspect; a strip
      // above it keeps the HUD line off the picture.
      const double hud = options_.hud ? 26.0 / options_.height : 0.0;
      const double aw = sx * 1.02, ah = sy * 1.02;
      double h = ah / (1 - hud), w = h * aspect;
      if (w < aw) {
        w = aw;
        h = w / aspect;
      }
      const double bottom = -ah / 2 - (h * (1 - hud) - ah) / 2;  // arena centred below the strip
      impl_->projection = osg::Matrixd::ortho(-w / 2, w / 2, bottom, bottom + h, 1, 4 * size);
      impl_->view = osg::Matrixd::lookAt(osg::Vec3d(cx, cy, 2 * size), osg::Vec3d(cx, cy, 0), osg::Vec3d(0, 1, 0));
      break;
    }
    case CameraSpec::Kind::perspective: {
      const osg::Vec3d eye(cx - 0.55 * size, cy - 0.75 * size, 0.75 * size);
      impl_->projection = osg::Matrixd::perspective(40, aspect, 1, 5 * size);
      impl_->view = osg::Matrixd::lookAt(eye, osg::Vec3d(cx, cy, 0), osg::Vec3d(0, 0, 1));
      break;
    }
    case CameraSpec::Kind::follow: {
      if (options_.camera.agent < 0 || options_.camera.agent >= static_cast<int>(sim.agents().size()))
        throw std::invalid_argument("follow camera: no agent " + std::to_string(options_.camera.agent));
      const core::Vec2 p = sim.agents()[static_cast<std::size_t>(options_.camera.agent)].position(sim.world());
      impl_->projection = osg::Matrixd::perspective(50, aspect, 0.3, 4 * size);
      impl_->view = osg::Matrixd::lookAt(osg::Vec3d(p.x, p.y - 9, 7), osg::Vec3d(p.x, p.y, 0.5), osg::Vec3d(0, 0, 1));
      break;
    }
  }
  cam->setProjectionMatrix(impl_->projection);
  cam->setViewMatrix(impl_->view);
  impl_->viewer->frame();
  const auto& px = impl_->context->pixels();
  impl_->image.rgba.assign(px.begin(), px.end());
  return impl_->image;
}

std::optional<core::Vec2> Renderer::project(double x, double y, double z) const {
  const osg::Vec3d ndc = osg::Vec3d(x, y, z) * impl_->view * impl_->projection;
  if (ndc.x() < -1 || ndc.x() > 1 || ndc.y() < -1 || ndc.y() > 1) return std::nullopt;
  return core::Vec2{(ndc.x() + 1) / 2 * options_.width, (ndc.y() + 1) / 2 * options_.height};
}

}  // namespace ves::render
