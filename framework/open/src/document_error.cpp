#include "ves/open/document_error.h"

namespace ves::open {
namespace {
std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}
}  // namespace

DocumentError::DocumentError(std::string source, int line, int column, std::string message)
    : std::runtime_error(oneLine(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                                 ": " + message)),
      source_(std::move(source)),
      line_(line),
      column_(column),
      message_(oneLine(std::move(message))) {}

DocumentError::DocumentError(std::string where, std::string message)
    : std::runtime_error(oneLine(where + ": " + message)),
      source_(std::move(where)),
      message_(oneLine(std::move(message))) {}

}  // namespace ves::open
