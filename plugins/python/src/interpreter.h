#pragma once
// The one CPython interpreter of a process (CPython allows no second): started
// by the first python controller unless the process is Python itself (the
// `ves` module), with the GIL released between calls.
#include <pybind11/pybind11.h>

namespace ves::plugins::python {

void ensureInterpreter();
// host.py (built in), imported once per process; call with the GIL held.
pybind11::module_ host();

}  // namespace ves::plugins::python
