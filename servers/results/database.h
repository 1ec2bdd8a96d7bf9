#pragma once
// A SQLite connection and prepared statements, closed on destruction. Errors
// are std::runtime_error naming the database file.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace ves::results {

using Value = std::variant<std::monostate, std::int64_t, double, std::string>;

class Database {
 public:
  enum class Mode { readOnly, readWrite };
  Database(const std::string& file, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const std::string& sql);
  // Runs sql with ? parameters bound in order; returns every row.
  std::vector<std::vector<Value>> query(const std::string& sql, const std::vector<Value>& params = {});
  int changes() const;  // rows changed by the last statement
  const std::string& file() const { return file_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  std::string file_;
  sqlite3* db_ = nullptr;
};

// "12" -> 12, "2.5" -> 2.5, anything else stays text, so numeric axis values sort and average as numbers.
Value typedValue(const std::string& text);
std::string quoteIdentifier(const std::string& name);
double asDouble(const Value& v);
std::string asText(const Value& v);

}  // namespace ves::results
