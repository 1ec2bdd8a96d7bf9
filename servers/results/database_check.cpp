#include "database_check.h"

#include <cerrno>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "database.h"
#include "ves/open/document_error.h"

namespace ves::results {
namespace fs = std::filesystem;

namespace {
// The tables and a few columns every VES results database has (README.md).
const std::set<std::string> kTables = {"sweeps", "runs"};
const std::set<std::string> kRunColumns = {"sweep_id", "run", "repetition", "seed", "completed", "attempts"};

bool heldElsewhere(const std::string& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  close(fd);  // drops our lock, if we got it
  return held;
}
}  // namespace

void checkResultsDatabase(const std::string& where, const std::string& file, DatabaseUse use) {
  const std::string at = where.empty() ? file : where + " " + file;
  auto refuse = [&](const std::string& why) { return open::DocumentError(at, why); };
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) {
    if (use == DatabaseUse::read) throw refuse("no such database");
    const fs::path parent = fs::path(file).parent_path().empty() ? fs::path(".") : fs::path(file).parent_path();
    if (!fs::is_directory(parent, ec)) throw refuse("folder '" + parent.string() + "' does not exist");
    return;
  }
  if (!fs::is_regular_file(st)) throw refuse("is not a file");
  if (fs::file_size(file, ec) == 0 && !ec) {
    if (use == DatabaseUse::read) throw refuse("is empty: not a VES results database (made by ves sweep)");
    return;
  }
  {
    std::ifstream in(file, std::ios::binary);
    char head[16] = {};
    in.read(head, sizeof head);
    if (!in || std::string(head, 16) != std::string("SQLite format 3\0", 16))
      throw refuse("is not a VES results database (not a SQLite file at all)");
  }
  std::set<std::string> tables, columns;
  try {
    Database db(file, Database::Mode::readOnly);
    const auto check = db.query("PRAGMA quick_check");
    if (check.empty() || asText(check[0][0]) != "ok")
      throw refuse("is damaged (SQLite's integrity check: " + (check.empty() ? std::string("no answer") : asText(check[0][0])) + ")");
    for (const auto& row : db.query("SELECT name FROM sqlite_master WHERE type='table'")) tables.insert(asText(row[0]));
    if (tables.count("runs"))
      for (const auto& row : db.query("SELECT name FROM pragma_table_info('runs')")) columns.insert(asText(row[0]));
  } catch (const open::DocumentError&) {
    throw;
  } catch (const std::runtime_error& e) {
    const std::string why = e.what();
    const std::string sqlite = why.substr(why.find(": ") == std::string::npos ? 0 : why.find(": ") + 2);
    // A file SQLite finds corrupt before its own check can run (a damaged header page).
    if (why.find("malformed") != std::string::npos) throw refuse("is damaged (SQLite: " + sqlite + ")");
    throw refuse("cannot be read as a database (" + sqlite + ")");
  }
  if (tables.empty() && use == DatabaseUse::write) return;  // a new, empty SQLite file
  // The measures' table came later: a database has it, or is one of before it.
  std::set<std::string> core = tables;
  core.erase("metrics");
  bool ours = core == kTables;
  for (const std::string& c : kRunColumns) ours = ours && columns.count(c);
  if (!ours) {
    std::string list;
    for (const std::string& t : tables) list += (list.empty() ? "" : ", ") + t;
    throw refuse("is not a VES results database (made by ves sweep); it holds " + (list.empty() ? std::string("no tables") : "the tables " + list) +
                 ", and VES changes nothing in it");
  }
  if (use == DatabaseUse::write && heldElsewhere(file)) throw refuse("is in use by another sweep; wait for it, or give another --db");
}

SweepLock::SweepLock(const std::string& file) {
  fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(file + ": cannot open the database to lock it");
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    close(fd_);
    fd_ = -1;
    throw std::runtime_error(file + ": is in use by another sweep; wait for it, or give another database");
  }
}

SweepLock::~SweepLock() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace ves::results
