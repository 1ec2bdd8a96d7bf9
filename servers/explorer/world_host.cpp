#include "world_host.h"

#include <cmath>

#include <malloc.h>

#include <algorithm>
#include <stdexcept>

#include "ves/corba/errors.h"
#include "ves/open/document_error.h"
#include "ves/open/event.h"
#include "ves/open/scenario.h"
#include "ves/open/scenario_loader.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/checkpoint.h"
#include "ves/plugin/parameter_catalogue.h"
#include "ves/open/xml_writer.h"

namespace ves::servers {
WorldHost::WorldHost(const open::DocumentReader& reader, const plugin::Registry& registry, plugin::ScriptPolicy scripts, Publish publish)
    : reader_(reader), registry_(registry), scripts_(std::move(scripts)), publish_(std::move(publish)), thread_([this] { loop(); }) {}

WorldHost::~WorldHost() {
  {
    std::lock_guard<std::mutex> l(m_);
    stop_ = true;
  }
  cv_.notify_all();
  // A frame that runs on (a script's endless loop) would hold the shutdown.
  while (true) {
    {
      std::unique_lock<std::mutex> l(m_);
      if (cv_.wait_for(l, std::chrono::seconds(1), [&] { return finished_; })) break;
    }
    interruptFrame("the server was shutting down");
  }
  thread_.join();
}

// Runs f on the world thread between frames and hands back its result or exception.
template <class F>
auto WorldHost::onWorld(F f, bool interrupting) -> decltype(f()) {
  using R = decltype(f());
  auto task = std::make_shared<std::packaged_task<R()>>(std::move(f));
  std::future<R> done = task->get_future();
  {
    std::lock_guard<std::mutex> l(m_);
    if (stop_) throw std::invalid_argument("the explorer is shutting down");
    tasks_.push_back([task] { (*task)(); });
  }
  cv_.notify_all();
  if (interrupting)
    while (done.wait_for(std::chrono::seconds(1)) == std::future_status::timeout) interruptFrame("the server was asked to stop the world");
  return done.get();
}

void WorldHost::interruptFrame(const std::string& why) {
  std::lock_guard<std::mutex> l(steppingM_);
  if (stepping_) stepping_->interrupt(why);
}

std::chrono::steady_clock::duration WorldHost::frameRunning() {
  std::lock_guard<std::mutex> l(steppingM_);
  return stepping_ ? std::chrono::steady_clock::now() - frameStart_ : std::chrono::steady_clock::duration::zero();
}

void WorldHost::loop() {
  std::unique_lock<std::mutex> l(m_);
  while (true) {
    cv_.wait(l, [&] { return stop_ || !tasks_.empty() || steps_ || (running_ && sim_ && !sim_->completed()); });
    if (stop_) {
      endSteps();
      // Requests that came too late are answered, not left waiting for ever.
      for (auto& task : tasks_) task();
      tasks_.clear();
      finished_ = true;
      cv_.notify_all();
      return;
    }
    if (!tasks_.empty()) {
      auto task = std::move(tasks_.front());
      tasks_.pop_front();
      l.unlock();
      task();
      l.lock();
      continue;  // requests first; the next frame waits for them
    }
    if (!steps_ && rate_ > 0 && sim_) {
      // A paced world waits for its next frame's time, still serving requests.
      using Clock = std::chrono::steady_clock;
      const double ahead = static_cast<double>(sim_->frame() - paceFrame_) * sim_->scenario().run.timestep / rate_;
      const Clock::time_point due = paceStart_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(ahead));
      const Clock::time_point now = Clock::now();
      if (now < due) {
        cv_.wait_until(l, due, [&] { return stop_ || !tasks_.empty() || steps_ || !running_; });
        continue;
      }
      // Behind (a slow world, a long request): go on from now, no burst to catch up.
      if (now - due > std::chrono::milliseconds(250)) paceStart_ = now, paceFrame_ = sim_->frame();
    }
    l.unlock();
    if (steps_) {
      if (sim_ && !sim_->completed() && steps_->remaining > 0) {
        advance();
        --steps_->remaining;
      }
      if (!stopped_.empty()) {
        steps_->done.set_exception(std::make_exception_ptr(std::invalid_argument(stopped_)));
        steps_.reset();
      } else if (!sim_ || sim_->completed() || steps_->remaining == 0) {
        endSteps();
      }
    } else {
      advance();
    }
    l.lock();
  }
}

void WorldHost::endSteps() {
  if (!steps_) return;
  steps_->done.set_value(sim_ ? sim_->frame() : 0);
  steps_.reset();
}

void WorldHost::runnable() const {
  if (!stopped_.empty()) throw std::invalid_argument(stopped_ + " (load or reset the world to go on)");
}

void WorldHost::advance() {
  try {
    {
      std::lock_guard<std::mutex> l(steppingM_);
      stepping_ = sim_.get();
      frameStart_ = std::chrono::steady_clock::now();
    }
    struct Stepped {
      WorldHost& h;
      ~Stepped() {
        std::lock_guard<std::mutex> l(h.steppingM_);
        h.stepping_ = nullptr;
      }
    } stepped{*this};
    sim_->step();
  } catch (const std::exception& e) {
    // A frame that fails stops the world, not the server.
    stopped_ = "the world stopped in frame " + std::to_string(sim_->frame()) + ": " + e.what();
    running_ = false;
    publish_(open::eventXml("failed", sim_->frame(), {{"reason", e.what()}}));
    return;
  }
  const std::uint64_t f = sim_->frame();
  if (f % 600 == 0)
    publish_(open::eventXml("progress", f, {{"progress", sim_->worldPlugin().progressText()}}));
  if (completedSent_) return;
  if (sim_->completed()) {
    completedSent_ = true;
    running_ = false;
    publish_(open::eventXml("completed", f));
  } else if (auto why = sim_->cannotComplete()) {
    // A run that can no longer finish stops, as ves run's does, and says why.
    completedSent_ = true;
    running_ = false;
    publish_(open::eventXml("cannot-complete", f, {{"reason", *why}}));
  }
}

void WorldHost::build(const open::Element& tree, const std::function<void(plugin::Simulation&)>& prepare,
                      const std::optional<Restored>& restored) {
  open::Scenario scenario = open::Scenario::fromElement(tree);
  if (restored) scenario.directory = restored->directory;
  auto sim = std::make_unique<plugin::Simulation>(scenario, registry_, restored ? restored->scripts : scripts_);
  if (prepare) prepare(*sim);
  sim->world().log().listen([this](const core::Event& e) {
    if (e.kind == "attach")
      publish_(open::eventXml("attach", e.frame, {{"agent", std::to_string(e.agent)}, {"cell-x", std::to_string(e.cellX)},
                                          {"cell-y", std::to_string(e.cellY)}}));
  });
  // A renderer's scene holds the old world's boxes and its plugins' visual
  // hooks: a new world gets new renderers.
  renderers_.clear();
  endSteps();  // a step of the old world ends where it got to
  sim_ = std::move(sim);
  stopped_.clear();
  tree_ = tree;
  restored_ = restored;
  // The old world and its renderers are freed: give the memory back, or a
  // session whose world is rebuilt over and over holds every peak.
  malloc_trim(0);
  running_ = false;
  completedSent_ = false;
}

plugin::Simulation& WorldHost::loaded() {
  if (!sim_) throw corba::NotLoaded("no scenario is loaded (load one first)");
  return *sim_;
}

void WorldHost::load(const std::string& xml, const std::string& source) {
  // Validated on the caller's thread: a bad document never reaches the world.
  open::Element tree = reader_.readString(xml, source.empty() ? "load request" : source, "scenario");
  onWorld([&] { build(tree); }, true);
  publish_(open::eventXml("loaded", 0));
}

void WorldHost::start() {
  onWorld([&] {
    loaded();
    runnable();
    running_ = true;
    repace();
  });
  cv_.notify_all();
}

void WorldHost::repace() {
  paceStart_ = std::chrono::steady_clock::now();
  paceFrame_ = sim_ ? sim_->frame() : 0;
}

void WorldHost::setRate(double rate) {
  // Slower than kSlowestRate a frame's due time would pass the clock's range
  // (and wrap to "now": unlimited).
  if (!std::isfinite(rate) || rate < 0 || rate > kFastestRate || (rate > 0 && rate < kSlowestRate))
    throw std::invalid_argument("rate must be 0 (as fast as it can) or a number from 0.001 to 1000000, got " + open::formatDouble(rate));
  onWorld([&] {
    rate_ = rate;
    repace();
  });
  cv_.notify_all();
}

void WorldHost::pause() {
  onWorld([&] {
    running_ = false;
    endSteps();
  }, true);
}

std::uint64_t WorldHost::step(std::uint64_t frames) {
  auto steps = std::make_shared<Steps>();
  std::future<std::uint64_t> done = steps->done.get_future();
  onWorld([&] {
    loaded();
    runnable();
    running_ = false;
    endSteps();  // another client's step gives way to this one
    steps->remaining = frames;
    steps_ = steps;
  }, true);
  cv_.notify_all();
  try {
    while (done.wait_for(std::chrono::seconds(1)) == std::future_status::timeout)
      if (frameRunning() > kStepPatience)
        interruptFrame("a frame of a step ran for more than " + std::to_string(kStepPatience.count()) +
                       " s, longer than a step's client waits for it");
    return done.get();
  } catch (const std::future_error&) {
    throw std::invalid_argument("the explorer is shutting down");
  }
}

void WorldHost::reset() {
  onWorld([&] {
    loaded();
    build(open::Element(tree_), {}, std::optional<Restored>(restored_));
  }, true);
  publish_(open::eventXml("reset", 0));
}

void WorldHost::set(const std::string& path, const std::string& value) {
  onWorld([&] {
    loaded();
    open::Element tree = tree_;
    open::applyAssignment(reader_, tree, path + "=" + value);
    // A script is a program: only the scenario's file names one.
    if (plugin::codeParameterValues(open::Scenario::fromElement(tree), registry_) != plugin::codeParameterValues(sim_->scenario(), registry_))
      throw std::invalid_argument(path + " names a script to run; a client may not set it (the scenario's file does)");
    build(tree, {}, std::optional<Restored>(restored_));  // checks plugins and parameters; on failure the old world stays
  }, true);
  publish_(open::eventXml("set", 0, {{"path", path}, {"value", value}}));
}

open::State WorldHost::state() {
  return onWorld([&] {
    if (!sim_) return open::State{};
    return sim_->state(running_);
  });
}

std::string WorldHost::save() {
  return onWorld([&] {
    plugin::Simulation& s = loaded();
    if (std::string why = plugin::checkpointProblem(s); !why.empty()) throw std::invalid_argument(why);
    return open::toXml(plugin::saveCheckpoint(s, tree_));
  });
}

void WorldHost::restore(const std::string& xml) {
  // Checked on the caller's thread, as load is.
  const open::Element doc = reader_.readString(xml, "restore request", "checkpoint");
  open::Element tree;
  Restored restored{{}, scripts_};
  try {
    // A damaged checkpoint is refused before any script of it is read; an
    // intact one reads only the scripts it was saved with, found where its
    // scenario's were, and only inside this server's folders.
    plugin::checkCheckpoint(doc);
    tree = plugin::checkpointScenario(doc);
    restored.directory = plugin::checkpointDirectory(doc, {});
    restored.scripts.only(plugin::checkpointScripts(doc));
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  onWorld([&] {
    build(tree, [&](plugin::Simulation& s) {
      try {
        plugin::restoreCheckpoint(s, doc);
      } catch (const std::runtime_error& e) {
        throw std::invalid_argument(std::string("checkpoint: ") + e.what());
      }
    }, restored);
    completedSent_ = sim_->completed();
  }, true);
  publish_(open::eventXml("loaded", 0));
}

open::Element WorldHost::parameters() {
  return onWorld([&] {
    loaded();
    return plugin::parametersDocument(tree_.attributeOr("name", ""), plugin::settableParameters(tree_, registry_));
  });
}

std::vector<std::uint8_t> WorldHost::framePng(const std::string& camera, int width, int height) {
  render::RenderOptions o;
  o.camera = render::CameraSpec::parse(camera);
  o.width = width;
  o.height = height;
  if (width < 16 || height < 16 || width > 4096 || height > 4096)
    throw std::invalid_argument("frame size must be between 16x16 and 4096x4096");
  // Drawn on the world's thread (between frames, where the GL context lives);
  // encoded here, so the world waits only for the drawing.
  const render::Image image = onWorld([&] {
    plugin::Simulation& s = loaded();
    // One renderer a kind of camera and size: a perspective dragged round (a
    // new azimuth every picture) moves its camera instead of building a scene.
    const std::string kind = o.camera.kind == render::CameraSpec::Kind::top           ? "top"
                             : o.camera.kind == render::CameraSpec::Kind::perspective ? "perspective"
                                                                                      : "follow";
    const std::string key = kind + "/" + std::to_string(width) + "x" + std::to_string(height);
    auto it = std::find_if(renderers_.begin(), renderers_.end(), [&](const auto& r) { return r.first == key; });
    if (it != renderers_.end()) it->second->setCamera(o.camera);
    if (it == renderers_.end()) {
      // A few views stay ready; a client asking for size after size must not
      // pile up off-screen buffers (up to 64 MiB each).
      if (renderers_.size() >= kKeptRenderers) renderers_.pop_back();
      renderers_.emplace_front(key, std::make_unique<render::Renderer>(o));
    } else if (it != renderers_.begin()) {
      renderers_.splice(renderers_.begin(), renderers_, it);
    }
    return renderers_.front().second->render(s);
  });
  return render::encodePng(image);
}

}  // namespace ves::servers
