#pragma once
// The base of every plugin object. Kind interfaces (Sensor, Controller, ...)
// derive from it; the registry's factories hand out Plugin pointers.
namespace ves::plugin {

class Plugin {
 public:
  virtual ~Plugin();
};

}  // namespace ves::plugin
