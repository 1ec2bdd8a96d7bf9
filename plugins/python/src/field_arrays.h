#pragma once
// A group's devices as NumPy arrays, one a field (plugin/device.h): (N, ...)
// float64, made once at bind and reused every frame. Read fields are copied
// in from each agent's device before the script's control(); write fields are
// handed to each agent's device after it.
#include <pybind11/numpy.h>

#include <string>
#include <vector>

#include "ves/plugin/agent.h"
#include "ves/plugin/device.h"

namespace ves::plugins::python {

// An array over memory VES keeps (a capsule owns it, not the array): a
// script writes into it but can neither resize nor free it (ndarray.resize
// refuses an array that does not own its data), nor make a read-only one
// writeable again (setflags(write=True) refuses such a base).
template <class T>
pybind11::array_t<T> ownedArray(const std::vector<pybind11::ssize_t>& dims) {
  std::size_t n = 1;
  for (pybind11::ssize_t d : dims) n *= static_cast<std::size_t>(d);
  T* buffer = new T[n > 0 ? n : 1]();
  pybind11::capsule owner(buffer, [](void* p) { delete[] static_cast<T*>(p); });
  return pybind11::array_t<T>(dims, buffer, owner);
}

struct FieldArray {
  std::string label;          // the device's label
  bool actuator = false;      // in actuators[label], else sensors[label]
  bool single = false;        // the device's only field: the array is actuators[label] itself
  plugin::DeviceField spec;
  std::size_t index = 0;      // in the device's fields()
  std::vector<plugin::Device*> devices;  // by position in the group
  pybind11::array_t<double> array;
  double* data = nullptr;
  std::size_t width = 0;      // values an agent
  std::vector<std::size_t> shape() const;  // (N, ...)
  // The devices' values into the array (read fields).
  void gather();
  // `values` (N * width, checked) out to the devices; idle ones set back.
  void scatter(const double* values);
};

// Every field of every device the group's agents have, in label order of the
// first agent; each agent's devices must have the same fields and shapes.
// Python objects: call with the GIL held.
struct GroupArrays {
  std::vector<FieldArray> fields;
  pybind11::dict sensors, actuators;          // what control() is given
  pybind11::dict sensorInfo, actuatorInfo;    // group.sensors / group.actuators
  static GroupArrays make(std::span<plugin::Agent* const> agents, const pybind11::module_& host);
};

}  // namespace ves::plugins::python
