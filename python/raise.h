#pragma once
// What the module's functions throw, turned into ves.Error (with code,
// message, line and column attributes) by the module's translator.
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

namespace ves::python {

struct VesError : std::runtime_error {
  VesError(int code, const std::string& message, int line, int column)
      : std::runtime_error(message), code(code), line(line), column(column) {}
  int code, line, column;  // code: ves::corba::ErrorCode's numbers
};

[[noreturn]] inline void raiseError(int code, const std::string& message, int line = 0, int column = 0) {
  throw VesError(code, message, line, column);
}


}  // namespace ves::python
