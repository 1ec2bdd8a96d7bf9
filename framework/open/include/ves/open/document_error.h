#pragma once
#include <stdexcept>
#include <string>

namespace ves::open {

// Any fault in a document or in a parameter given for one. what() is the
// one-line form users see: "path:line:col: message" (or "where: message").
class DocumentError : public std::runtime_error {
 public:
  DocumentError(std::string source, int line, int column, std::string message);
  DocumentError(std::string where, std::string message);

  const std::string& source() const { return source_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string source_;
  int line_ = 0;
  int column_ = 0;
  std::string message_;
};

}  // namespace ves::open
