#include "camera_rig.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ves::render {

CameraPose cameraPose(const RenderOptions& o, const plugin::Simulation& sim) {
  const core::WorldConfig& cfg = sim.world().config();
  const double cx = (cfg.minX + cfg.maxX) / 2, cy = (cfg.minY + cfg.maxY) / 2;
  const double sx = cfg.maxX - cfg.minX, sy = cfg.maxY - cfg.minY, size = std::max(sx, sy);
  const double aspect = double(o.width) / o.height;
  CameraPose pose;
  switch (o.camera.kind) {
    case CameraSpec::Kind::top: {
      // The arena and its walls fill the image (a 1 % margin), north up,
      // square cells whatever the aspect; HUD and legend are panels over the
      // margins, not strips that shrink the arena.
      double w = sx * 1.02, h = sy * 1.02;
      if (w / h < aspect) w = h * aspect;
      else h = w / aspect;
      pose.projection = osg::Matrixd::ortho(-w / 2, w / 2, -h / 2, h / 2, 1, 4 * size);
      pose.view = osg::Matrixd::lookAt(osg::Vec3d(cx, cy, 2 * size), osg::Vec3d(cx, cy, 0), osg::Vec3d(0, 1, 0));
      pose.unitsPerPixel = w / o.width;
      break;
    }
    case CameraSpec::Kind::perspective: {
      const double az = o.camera.azimuth * M_PI / 180, el = o.camera.elevation * M_PI / 180;
      const double d = (o.camera.distance > 0 ? o.camera.distance : 1.2 * size) / o.camera.zoom;
      const osg::Vec3d eye(cx + d * std::cos(el) * std::sin(az), cy - d * std::cos(el) * std::cos(az), d * std::sin(el));
      // Up is north for a camera straight above, the sky otherwise.
      const osg::Vec3d up = el > 89.5 * M_PI / 180 ? osg::Vec3d(-std::sin(az), std::cos(az), 0) : osg::Vec3d(0, 0, 1);
      pose.projection = osg::Matrixd::perspective(40, aspect, std::max(0.01, d / 100), d + 2 * size);
      pose.view = osg::Matrixd::lookAt(eye, osg::Vec3d(cx, cy, 0), up);
      break;
    }
    case CameraSpec::Kind::follow: {
      const auto& agents = sim.agents();
      if (o.camera.agent < 0 || o.camera.agent >= static_cast<int>(agents.size()))
        throw std::invalid_argument("follow camera: no agent " + std::to_string(o.camera.agent));
      const plugin::Agent& a = agents[static_cast<std::size_t>(o.camera.agent)];
      const core::Footprint& f = sim.world().entities()[a.body()].box;
      // Behind and above the agent, south of it (a steady view, not one that
      // swings with every turn), at a distance scaled to the agent.
      const double r = std::max(f.hx, f.hy);
      pose.projection = osg::Matrixd::perspective(50, aspect, 0.3 * r, 8 * size);
      pose.view = osg::Matrixd::lookAt(osg::Vec3d(f.x, f.y - 18 * r, 14 * r), osg::Vec3d(f.x, f.y, f.z1 / 2),
                                       osg::Vec3d(0, 0, 1));
      break;
    }
  }
  return pose;
}

}  // namespace ves::render
