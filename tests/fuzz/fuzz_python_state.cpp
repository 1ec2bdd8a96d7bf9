// A Python controller's saved state as a checkpoint carries it (its
// "saved.KEY" values and its "rng" text; here one KEY=VALUE a line) read back
// by the controller's host code (plugins/python/src/host.py: decode,
// set_rng_state), as a restore does. A value may be refused with HostError
// (which the controller turns into one line); any other exception, a crash, a
// sanitizer report or a time-out is a finding.
#include <Python.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

namespace {

struct Host {
  PyObject* decode = nullptr;
  PyObject* setRngState = nullptr;
  PyObject* hostError = nullptr;
  PyObject* newRng = nullptr;  // numpy.random.default_rng
};

PyObject* need(PyObject* o) {
  if (!o) {
    PyErr_Print();
    __builtin_trap();
  }
  return o;
}

const Host& host() {
  static const Host h = [] {
    Py_InitializeEx(0);
    std::ifstream in(VES_FUZZ_HOST);
    std::stringstream text;
    text << in.rdbuf();
    PyObject* code = need(Py_CompileString(text.str().c_str(), VES_FUZZ_HOST, Py_file_input));
    PyObject* module = need(PyImport_ExecCodeModule("ves_host", code));
    PyObject* random = need(PyImport_ImportModule("numpy.random"));
    return Host{need(PyObject_GetAttrString(module, "decode")), need(PyObject_GetAttrString(module, "set_rng_state")),
                need(PyObject_GetAttrString(module, "HostError")), need(PyObject_GetAttrString(random, "default_rng"))};
  }();
  return h;
}

// A refusal is HostError; anything else that escapes is a finding.
void refusedOrFine(PyObject* result, const Host& h) {
  if (result) {
    Py_DECREF(result);
    return;
  }
  if (!PyErr_ExceptionMatches(h.hostError)) {
    PyErr_Print();
    __builtin_trap();
  }
  PyErr_Clear();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Host& h = host();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  PyObject* pairs = PyList_New(0);
  std::string rng;
  bool haveRng = false;
  for (std::size_t at = 0; at <= text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) continue;
    const std::string_view key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "rng") {
      rng.assign(value);
      haveRng = true;
      continue;
    }
    // A checkpoint's text is UTF-8 (the XML reader checks it); other bytes never reach host.py.
    PyObject* k = PyUnicode_DecodeUTF8(key.data(), static_cast<Py_ssize_t>(key.size()), "strict");
    PyObject* v = PyUnicode_DecodeUTF8(value.data(), static_cast<Py_ssize_t>(value.size()), "strict");
    if (!k || !v) {
      PyErr_Clear();
      Py_XDECREF(k);
      Py_XDECREF(v);
      continue;
    }
    PyObject* pair = PyTuple_Pack(2, k, v);
    Py_DECREF(k);
    Py_DECREF(v);
    PyList_Append(pairs, pair);
    Py_DECREF(pair);
  }
  refusedOrFine(PyObject_CallOneArg(h.decode, pairs), h);
  Py_DECREF(pairs);
  if (haveRng) {
    PyObject* gen = need(PyObject_CallNoArgs(h.newRng));
    PyObject* state = PyUnicode_DecodeUTF8(rng.data(), static_cast<Py_ssize_t>(rng.size()), "strict");
    if (state) {
      refusedOrFine(PyObject_CallFunctionObjArgs(h.setRngState, gen, state, nullptr), h);
      Py_DECREF(state);
    } else {
      PyErr_Clear();
    }
    Py_DECREF(gen);
  }
  return 0;
}
