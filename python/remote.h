#pragma once
// ves.connect(): a session's conductor driven from Python with `ves ctl`'s
// verbs. CORBA stays in remote.cpp.
#include <pybind11/pybind11.h>

namespace ves::python {

// Adds Conductor and connect() to the module; error is ves.Error.
void addRemote(pybind11::module_& m, const pybind11::object& error);

}  // namespace ves::python
