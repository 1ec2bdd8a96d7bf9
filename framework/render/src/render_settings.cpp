#include "ves/render/render_settings.h"

#include <stdexcept>
#include <string>

#include "ves/open/document_error.h"

namespace ves::render {

RenderSettings renderSettings(const open::Scenario& scenario) {
  RenderSettings s;
  if (!scenario.render) return s;
  const open::Element& e = *scenario.render;
  try {
    s.look.camera = CameraSpec::parse(e.attributeOr("camera", "top"));
    s.look.setSize(std::stoi(e.attributeOr("width", "640")), std::stoi(e.attributeOr("height", "480")));
    s.look.parseOverlays(e.attributeOr("overlays", ""));
    s.look.setMsaa(std::stoi(e.attributeOr("msaa", "4")));
    const std::string shadows = e.attributeOr("shadows", "true");
    s.look.shadows = shadows == "true" || shadows == "1";
    s.every = std::stoull(e.attributeOr("every", "1"));
  } catch (const std::out_of_range&) {
    throw open::DocumentError(e.source, e.line, e.column, "<render>: a number too large for a picture");
  } catch (const std::invalid_argument& x) {
    throw open::DocumentError(e.source, e.line, e.column, std::string("<render>: ") + x.what());
  }
  return s;
}

}  // namespace ves::render
