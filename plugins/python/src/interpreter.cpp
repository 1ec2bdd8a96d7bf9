#include "interpreter.h"

#include <dlfcn.h>
#include <pybind11/embed.h>

#include <mutex>
#include <stdexcept>

namespace py = pybind11;

namespace ves::plugins::python {

extern const char* const kHostSource;  // host_source.cpp, generated from host.py

namespace {
void openGlobally(const void* symbol) {
  Dl_info info;
  if (dladdr(symbol, &info) && info.dli_fname) dlopen(info.dli_fname, RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE);
}
}  // namespace

void ensureInterpreter() {
  static std::once_flag once;
  std::call_once(once, [] {
    // This module stays loaded: the interpreter outlives the registry that
    // opened it, and keeps pointers into it.
    openGlobally(reinterpret_cast<const void*>(&ensureInterpreter));
    if (Py_IsInitialized()) return;  // inside Python: use that interpreter
    // VES's loader opens plugins locally; NumPy's extension modules look for
    // the interpreter's symbols in the global scope.
    openGlobally(reinterpret_cast<const void*>(&Py_Initialize));
    // The interpreter VES was built for finds its own library folders from
    // its program's path: without it, the first `python3` on PATH (a
    // pyenv's, a venv's) would decide, and NumPy would be missing. Neither
    // the working folder nor Python's own signal handlers come in.
    PyConfig config;
    PyConfig_InitPythonConfig(&config);
    config.install_signal_handlers = 0;
    config.parse_argv = 0;
    // The host's C stdio is the host's: Python would set stdout's buffering
    // (setvbuf) under a server's threads that write to it (TSan saw it free
    // the buffer of the explorer's announce line).
    config.configure_c_stdio = 0;
    PyStatus status = PyConfig_SetBytesString(&config, &config.program_name, VES_PYTHON_EXECUTABLE);
    if (!PyStatus_Exception(status)) status = Py_InitializeFromConfig(&config);
    PyConfig_Clear(&config);
    if (PyStatus_Exception(status))
      throw std::runtime_error(std::string("Python (") + VES_PYTHON_EXECUTABLE + ") did not start: " + (status.err_msg ? status.err_msg : "?"));
    PyEval_SaveThread();  // each call takes the GIL; nothing holds it between
  });
}

py::module_ host() {
  py::module_ sys = py::module_::import("sys");
  py::dict modules = sys.attr("modules");
  if (modules.contains("ves_python_host")) return modules["ves_python_host"].cast<py::module_>();
  py::module_ m = py::module_::import("types").attr("ModuleType")("ves_python_host");
  py::exec(kHostSource, m.attr("__dict__"));
  modules["ves_python_host"] = m;
  return m;
}

}  // namespace ves::plugins::python
