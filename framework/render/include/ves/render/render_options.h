#pragma once
// What a picture shows and how: camera, size, overlays, image quality. Parsed
// from the command line's --camera/--overlay text and a scenario's <render>;
// every parser throws std::invalid_argument with a one-line reason.
#include <string>

namespace ves::plugin {
class WorldPlugin;
}

namespace ves::render {

struct CameraSpec {
  enum class Kind { top, perspective, follow } kind = Kind::top;
  int agent = 0;  // for follow
  // Orbit of the perspective camera around the arena's centre: azimuth
  // (degrees, 0 = looking north from the south, counter-clockwise), elevation
  // (degrees above the floor) and distance (world units; 0 = fit the arena).
  double azimuth = 30, elevation = 38, distance = 0;
  double zoom = 1;  // the distance divided by this (a view's wheel: closer without knowing the arena's size)
  // "top", "perspective[:az=A,el=E,dist=D,zoom=Z]" (any subset), "follow" or "follow:N".
  static CameraSpec parse(const std::string& text);
};

// Who an overlay is drawn for: nobody, every agent, or one.
struct AgentChoice {
  enum class Who { none, all, one } who = Who::none;
  int agent = 0;
  bool includes(int index) const { return who == Who::all || (who == Who::one && agent == index); }
  bool any() const { return who != Who::none; }
};

struct RenderOptions {
  int width = 640, height = 480;
  CameraSpec camera;
  std::vector<std::string> worldOverlays;  // drawn by the world, by name (WorldPlugin::overlays())
  bool ids = false;       // agent numbers
  AgentChoice rays, forces;
  int trail = 0;          // positions kept per agent for trails (0: none)
  bool hud = true;        // frame, time, blocks, agents on a panel
  bool legend = false;    // behaviour modes and block states
  int msaa = 4;           // samples per pixel: 0 (off), 2, 4 or 8
  bool shadows = true;    // shadow mapping in the 3-D views
  // Redraw only the rectangles that changed since the last picture (the
  // same pixels as redrawing it all); false redraws every picture whole.
  bool incremental = true;
  // "ids,legend,rays[:N],forces[:N],trails[:K]" and the world's own overlays
  // by name (any subset; checkWorldOverlays says whether the world has them).
  void parseOverlays(const std::string& list);
  // Throws std::invalid_argument for a world overlay `world` does not draw, naming those it does.
  void checkWorldOverlays(const plugin::WorldPlugin& world, const std::string& worldName) const;
  void setMsaa(int samples);  // refuses anything but 0, 2, 4, 8
  void setSize(int w, int h);  // 16x16 .. 8192x8192
};

}  // namespace ves::render
