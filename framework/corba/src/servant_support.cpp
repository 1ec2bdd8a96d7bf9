#include "ves/corba/servant_support.h"

namespace ves::corba {

void raise(ErrorCode code, const std::string& message, int line, int column) {
  throw ::ves::Error(static_cast<CORBA::Long>(code), message.c_str(), line, column);
}

std::string describe(const ::ves::Error& e) { return std::string(e.message.in()); }

std::string describe(const CORBA::SystemException& e) {
  return std::string(e._name()) + (e.minor() ? " (minor " + std::to_string(e.minor()) + ")" : "");
}

}  // namespace ves::corba
