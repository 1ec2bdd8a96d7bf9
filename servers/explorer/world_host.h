#pragma once
// One live world for a server: a Simulation on its own thread, and every
// operation on it (load, step, state, render...) run on that thread between
// frames, so requests never see or touch a half-done frame and the off-screen
// GL context stays on one thread. Knows nothing of CORBA.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <optional>
#include <functional>
#include <list>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ves/open/document_reader.h"
#include "ves/open/element.h"
#include "ves/open/state.h"
#include "ves/plugin/registry.h"
#include "ves/plugin/script_policy.h"
#include "ves/plugin/simulation.h"
#include "ves/render/renderer.h"

namespace ves::servers {

class WorldHost {
 public:
  using Publish = std::function<void(std::string eventXml)>;
  // scripts: which scripts a loaded scenario may run (script_folders.h).
  WorldHost(const open::DocumentReader& reader, const plugin::Registry& registry, plugin::ScriptPolicy scripts, Publish publish);
  ~WorldHost();
  WorldHost(const WorldHost&) = delete;
  WorldHost& operator=(const WorldHost&) = delete;

  // All throw open::DocumentError or std::invalid_argument for bad requests.
  // source: the scenario's file (relative files are found next to it), or "".
  void load(const std::string& scenarioXml, const std::string& source);
  void start();
  // Real time x rate while running (0: unpaced); throws std::invalid_argument
  // for a rate that is negative, not finite or over kFastestRate.
  void setRate(double rate);
  static constexpr double kFastestRate = 1e6;
  static constexpr double kSlowestRate = 1e-3;  // a frame of 1/60 s every 17 s
  void pause();
  std::uint64_t step(std::uint64_t frames);
  // A frame of a step that runs longer than this has no one waiting for it (a
  // conductor waits 10 s for each chunk of a step, its call timeout, and a
  // client that went away waits for nothing): it is interrupted, as a pause
  // would, so a script's endless loop cannot hold the world once its step's
  // client is gone.
  static constexpr std::chrono::seconds kStepPatience{8};
  void reset();
  void set(const std::string& path, const std::string& value);
  open::State state();
  open::Element parameters();  // the <parameters> document of the loaded scenario
  std::string save();                      // a <checkpoint> document
  void restore(const std::string& checkpointXml);
  std::vector<std::uint8_t> framePng(const std::string& camera, int width, int height);

 private:
  // Runs f on the world thread between frames. A request that stops the
  // world (interrupting: pause, reset, load, set, restore, a new step) and
  // finds a frame running on for a second interrupts it: a script's endless
  // loop then fails its frame instead of holding the server.
  template <class F>
  auto onWorld(F f, bool interrupting = false) -> decltype(f());
  void interruptFrame(const std::string& why);
  std::mutex steppingM_;
  plugin::Simulation* stepping_ = nullptr;  // the world in step(), under steppingM_
  std::chrono::steady_clock::time_point frameStart_;  // when stepping_'s frame began, under steppingM_
  // How long the frame under way has run; zero between frames.
  std::chrono::steady_clock::duration frameRunning();
  void loop();
  // World thread. prepare (e.g. a checkpoint's restore) runs on the new world
  // before it replaces the old one; if it throws, the old world stays. A
  // restored world's relative files are in the checkpoint's folder
  // (directory) and it reads only the scripts it was saved with (scripts).
  struct Restored {
    std::filesystem::path directory;
    plugin::ScriptPolicy scripts;
  };
  void build(const open::Element& tree, const std::function<void(plugin::Simulation&)>& prepare = {},
             const std::optional<Restored>& restored = {});
  std::optional<Restored> restored_;  // how the world was built, for reset
  plugin::Simulation& loaded();           // world thread; throws when nothing is loaded
  void advance();                         // one frame, with events
  void endSteps();                        // world thread: a step under way returns at the frame reached

  // A step(n) under way: the world thread runs its frames one at a time
  // between other requests, so pause, state, reset and shutdown are served
  // within a frame's time, and pause or any new world ends it.
  struct Steps {
    std::uint64_t remaining = 0;
    std::promise<std::uint64_t> done;
  };

  const open::DocumentReader& reader_;
  const plugin::Registry& registry_;
  const plugin::ScriptPolicy scripts_;
  Publish publish_;
  open::Element tree_;
  std::unique_ptr<plugin::Simulation> sim_;
  static constexpr std::size_t kKeptRenderers = 4;
  std::list<std::pair<std::string, std::unique_ptr<render::Renderer>>> renderers_;  // most recently used first
  bool running_ = false;
  bool completedSent_ = false;
  // Why the world's last frame failed (a controller's script raised): it is
  // kept to be looked at, and steps no further until loaded or reset.
  std::string stopped_;
  void runnable() const;
  // Pacing (world thread): frame paceFrame_ was due at paceStart_.
  double rate_ = 0;
  std::chrono::steady_clock::time_point paceStart_;
  std::uint64_t paceFrame_ = 0;
  void repace();
  std::shared_ptr<Steps> steps_;  // world thread only

  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> tasks_;
  bool stop_ = false;
  bool finished_ = false;  // the world thread has served its last request
  std::thread thread_;
};

}  // namespace ves::servers
