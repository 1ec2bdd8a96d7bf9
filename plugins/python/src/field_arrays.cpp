#include "field_arrays.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <stdexcept>

namespace py = pybind11;

namespace ves::plugins::python {

std::vector<std::size_t> FieldArray::shape() const {
  std::vector<std::size_t> s{devices.size()};
  s.insert(s.end(), spec.shape.begin(), spec.shape.end());
  return s;
}

void FieldArray::gather() {
  for (std::size_t p = 0; p < devices.size(); ++p) devices[p]->readField(index, {data + p * width, width});
}

void FieldArray::scatter(const double* values) {
  for (std::size_t p = 0; p < devices.size(); ++p) devices[p]->writeField(index, {values + p * width, width});
  if (spec.idle) std::fill(data, data + devices.size() * width, *spec.idle);
}

namespace {

void addDevices(std::span<plugin::Agent* const> agents, bool actuator, const py::module_& host, GroupArrays& out) {
  const plugin::Agent& first = *agents.front();
  auto devicesOf = [actuator](const plugin::Agent& a) {
    std::vector<std::pair<std::string, plugin::Device*>> v;
    if (actuator)
      for (const auto& [l, d] : a.actuators()) v.emplace_back(l, d.get());
    else
      for (const auto& [l, d] : a.sensors()) v.emplace_back(l, d.get());
    return v;
  };
  const auto mine = devicesOf(first);
  for (std::size_t d = 0; d < mine.size(); ++d) {
    const auto& [label, device] = mine[d];
    const std::vector<plugin::DeviceField> fields = device->fields();
    if (fields.empty()) continue;  // a device only a typed controller can use
    const std::size_t begin = out.fields.size();
    for (std::size_t k = 0; k < fields.size(); ++k) {
      FieldArray f;
      f.label = label;
      f.actuator = actuator;
      f.single = fields.size() == 1;
      f.spec = fields[k];
      f.index = k;
      f.width = fields[k].size();
      out.fields.push_back(std::move(f));
    }
    for (const plugin::Agent* a : agents) {
      const auto theirs = devicesOf(*a);
      plugin::Device* other = d < theirs.size() && theirs[d].first == label ? theirs[d].second : nullptr;
      const std::vector<plugin::DeviceField> otherFields = other ? other->fields() : std::vector<plugin::DeviceField>{};
      bool same = otherFields.size() == fields.size();
      for (std::size_t k = 0; same && k < fields.size(); ++k)
        same = otherFields[k].name == fields[k].name && otherFields[k].shape == fields[k].shape;
      if (!same)
        throw std::runtime_error(std::string(actuator ? "actuator" : "sensor") + " '" + label + "' of agent " + std::to_string(a->index()) +
                                 " has other fields than agent " + std::to_string(first.index()) +
                                 "'s: a group's arrays need the same devices and shapes for all its agents");
      for (std::size_t k = 0; k < fields.size(); ++k) out.fields[begin + k].devices.push_back(other);
    }
    py::list fieldList, constantList, arrays;
    for (std::size_t k = begin; k < out.fields.size(); ++k) {
      FieldArray& f = out.fields[k];
      std::vector<py::ssize_t> dims;
      for (std::size_t s : f.shape()) dims.push_back(static_cast<py::ssize_t>(s));
      f.array = ownedArray<double>(dims);
      f.data = f.array.mutable_data();
      std::fill(f.data, f.data + f.devices.size() * f.width, f.spec.idle.value_or(0.0));
      if (f.spec.access == plugin::DeviceField::Access::read) f.array.attr("setflags")(py::arg("write") = false);
      fieldList.append(py::make_tuple(f.spec.name, py::cast(f.spec.shape), f.spec.unit, f.spec.doc));
      arrays.append(py::make_tuple(f.spec.name, f.array));
    }
    for (const plugin::DeviceConstant& c : device->constants()) constantList.append(py::make_tuple(c.name, py::cast(c.values), py::cast(c.shape)));
    (actuator ? out.actuatorInfo : out.sensorInfo)[py::str(label)] = host.attr("device")(fieldList, constantList);
    (actuator ? out.actuators : out.sensors)[py::str(label)] = host.attr("arrays")(arrays);
  }
}

}  // namespace

GroupArrays GroupArrays::make(std::span<plugin::Agent* const> agents, const py::module_& host) {
  GroupArrays g;
  addDevices(agents, false, host, g);
  addDevices(agents, true, host, g);
  return g;
}

}  // namespace ves::plugins::python
