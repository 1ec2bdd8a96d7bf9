#include "ves/open/document_error.h"

namespace ves::open {
namespace {
// Messages quote what the user gave (names, values, paths); a hostile
// megabyte-long name must not become a megabyte-long line.
std::string clipWords(const std::string& s) {
  constexpr std::size_t kLongest = 300, kKeep = 80;
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t j = s.find(' ', i);
    if (j == std::string::npos) j = s.size();
    if (j - i > kLongest)
      out.append(s, i, kKeep).append("...(" + std::to_string(j - i) + " characters)");
    else
      out.append(s, i, j - i);
    if (j < s.size()) out += ' ';
    i = j + 1;
  }
  return out;
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return clipWords(s);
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
