#pragma once
// Off-screen pictures of a running simulation: OpenSceneGraph drawing into an
// OSMesa buffer, so no X server and no GPU are needed. OSG stays behind this
// interface; users of the header do not parse OSG.
#include <memory>
#include <optional>
#include <string>

#include "ves/core/vec2.h"
#include "ves/plugin/simulation.h"
#include "ves/render/render_options.h"
#include "ves/render/image.h"

namespace ves::render {

class Renderer {
 public:
  explicit Renderer(const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the simulation as it is now. The image stays valid until the next call.
  const Image& render(const plugin::Simulation& sim);

  // Where a world point appeared in the last image (pixels, y from the bottom).
  std::optional<core::Vec2> project(double x, double y, double z) const;

  const RenderOptions& options() const { return options_; }
  // Another pose of the same kind of camera for the next picture (drawn whole,
  // as for any camera that moved): a view dragged round keeps its renderer.
  void setCamera(const CameraSpec& camera) { options_.camera = camera; }
  // The share of the last picture that was drawn again (1: all of it; less
  // when only what changed was redrawn).
  double redrawnShare() const;
  // The share of the shadow map's texels the last picture redrew (0 in a view without shadows).
  double shadowMapRedrawnShare() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderOptions options_;
};

}  // namespace ves::render
