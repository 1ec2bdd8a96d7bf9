#include "database.h"

#include <sqlite3.h>

#include <sys/statvfs.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace ves::results {

namespace {
// On a read-only mount SQLite cannot make the -shm file a WAL database needs
// even to be read; there the file cannot change under us, so it is opened as
// immutable.
bool onReadOnlyMedia(const std::string& file) {
  const std::filesystem::path dir = std::filesystem::path(file).parent_path().empty() ? "." : std::filesystem::path(file).parent_path();
  struct statvfs fs{};
  return statvfs(dir.c_str(), &fs) == 0 && (fs.f_flag & ST_RDONLY);
}

std::string uriOf(const std::string& file) {
  std::string uri = "file:";
  for (char c : std::filesystem::absolute(file).string()) {
    if (c == '%' || c == '?' || c == '#') {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(c));
      uri += hex;
    } else {
      uri += c;
    }
  }
  return uri + "?immutable=1";
}
}  // namespace

Database::Database(const std::string& file, Mode mode) : file_(file) {
  int flags = mode == Mode::readOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  std::string name = file;
  if (mode == Mode::readOnly && onReadOnlyMedia(file)) {
    name = uriOf(file);
    flags |= SQLITE_OPEN_URI;
  }
  if (sqlite3_open_v2(name.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(file + ": cannot open the database: " + msg);
  }
  sqlite3_busy_timeout(db_, 10000);
}

Database::~Database() { sqlite3_close(db_); }

int Database::changes() const { return sqlite3_changes(db_); }

void Database::fail(const std::string& what) const {
  throw std::runtime_error(file_ + ": " + what + ": " + sqlite3_errmsg(db_));
}

void Database::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "error";
    sqlite3_free(err);
    throw std::runtime_error(file_ + ": " + msg + " (in: " + sql.substr(0, 80) + ")");
  }
}

std::vector<std::vector<Value>> Database::query(const std::string& sql, const std::vector<Value>& params) {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) fail("cannot prepare \"" + sql.substr(0, 80) + "\"");
  struct Finalize {
    sqlite3_stmt* s;
    ~Finalize() { sqlite3_finalize(s); }
  } finalize{st};
  for (std::size_t i = 0; i < params.size(); ++i) {
    const int k = static_cast<int>(i) + 1;
    const Value& v = params[i];
    if (std::holds_alternative<std::int64_t>(v)) sqlite3_bind_int64(st, k, std::get<std::int64_t>(v));
    else if (std::holds_alternative<double>(v)) sqlite3_bind_double(st, k, std::get<double>(v));
    else if (std::holds_alternative<std::string>(v)) sqlite3_bind_text(st, k, std::get<std::string>(v).c_str(), -1, SQLITE_TRANSIENT);
    else sqlite3_bind_null(st, k);
  }
  std::vector<std::vector<Value>> rows;
  for (;;) {
    const int rc = sqlite3_step(st);
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) fail("query failed");
    std::vector<Value> row;
    for (int c = 0; c < sqlite3_column_count(st); ++c) {
      switch (sqlite3_column_type(st, c)) {
        case SQLITE_INTEGER: row.emplace_back(static_cast<std::int64_t>(sqlite3_column_int64(st, c))); break;
        case SQLITE_FLOAT: row.emplace_back(sqlite3_column_double(st, c)); break;
        case SQLITE_NULL: row.emplace_back(std::monostate{}); break;
        default: row.emplace_back(std::string(reinterpret_cast<const char*>(sqlite3_column_text(st, c))));
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

Value typedValue(const std::string& text) {
  if (text.empty()) return text;
  char* end = nullptr;
  const long long i = std::strtoll(text.c_str(), &end, 10);
  if (*end == '\0') return static_cast<std::int64_t>(i);
  const double d = std::strtod(text.c_str(), &end);
  if (*end == '\0') return d;
  return text;
}

std::string quoteIdentifier(const std::string& name) {
  std::string q = "\"";
  for (char c : name) {
    if (c == '"') q += '"';  // doubled inside a quoted identifier
    q += c;
  }
  q += '"';
  return q;
}

double asDouble(const Value& v) {
  if (std::holds_alternative<std::int64_t>(v)) return static_cast<double>(std::get<std::int64_t>(v));
  if (std::holds_alternative<double>(v)) return std::get<double>(v);
  if (std::holds_alternative<std::string>(v)) return std::strtod(std::get<std::string>(v).c_str(), nullptr);
  return 0;
}

std::string asText(const Value& v) {
  if (std::holds_alternative<std::int64_t>(v)) return std::to_string(std::get<std::int64_t>(v));
  if (std::holds_alternative<double>(v)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", std::get<double>(v));
    return buf;
  }
  if (std::holds_alternative<std::string>(v)) return std::get<std::string>(v);
  return "";
}

}  // namespace ves::results
