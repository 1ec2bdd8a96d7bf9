#pragma once
// Python <-> VES values shared by the in-process and the remote API.
#include <pybind11/pybind11.h>

#include <string>

#include "ves/open/state.h"

namespace ves::python {

// A Python value as the text a --set path takes (numbers without float noise).
std::string valueText(const pybind11::handle& v);
// The values of a <state> document.
pybind11::dict stateDict(const open::State& s);

}  // namespace ves::python
