#pragma once
// The base of every plugin object. Kind interfaces (Sensor, Controller, ...)
// derive from it; the registry's factories hand out Plugin pointers.
namespace ves::plugin {

class PluginState;

class Plugin {
 public:
  virtual ~Plugin();
  // Checkpoints. A plugin that keeps anything between frames (a sweep's
  // angle, a mode, a random stream) says so and writes all of it; one that
  // keeps nothing returns true and writes nothing. The default (false) makes
  // a checkpoint refuse, naming the plugin.
  virtual bool savesState() const { return false; }
  virtual void saveState(PluginState& out) const { (void)out; }
  virtual void loadState(const PluginState& in) { (void)in; }
};

}  // namespace ves::plugin
