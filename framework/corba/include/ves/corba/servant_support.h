#pragma once
// What every servant does with errors: run the work, turn VES's exceptions into
// the one user exception, ves::Error, so a bad request never kills a server.
#include <stdexcept>
#include <string>

#include "ves/corba/errors.h"
#include "ves/corba/ves.hh"
#include "ves/open/document_error.h"

namespace ves::corba {

[[noreturn]] void raise(ErrorCode code, const std::string& message, int line = 0, int column = 0);

template <class F>
auto guarded(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const ::ves::Error&) {
    throw;
  } catch (const open::DocumentError& e) {
    raise(e.line() ? ErrorCode::badDocument : ErrorCode::badRequest, e.what(), e.line(), e.column());
  } catch (const NotLoaded& e) {
    raise(ErrorCode::notLoaded, e.what());
  } catch (const std::invalid_argument& e) {
    raise(ErrorCode::badRequest, e.what());
  } catch (const std::exception& e) {
    raise(ErrorCode::internal, e.what());
  }
}

// Text of a ves::Error or a CORBA system exception, for clients.
std::string describe(const ::ves::Error& e);
std::string describe(const CORBA::SystemException& e);

}  // namespace ves::corba
