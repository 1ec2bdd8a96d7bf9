#pragma once
// Whether a file may serve as a sweep's results database, decided before
// anything writes to it (a foreign or damaged SQLite file is never touched),
// and the lock that keeps a second sweep off a database in use.
#include <string>

namespace ves::results {

// Throws open::DocumentError(where + " " + file, reason) unless the file is
// missing (for writing: its folder exists), empty, or an intact VES results
// database; for writing, also while another process holds its SweepLock.
enum class DatabaseUse { read, write };
void checkResultsDatabase(const std::string& where, const std::string& file, DatabaseUse use);

// An exclusive lock on the database file for the life of this object (flock:
// released by the kernel if the process dies). Throws std::runtime_error when
// another process holds it.
class SweepLock {
 public:
  explicit SweepLock(const std::string& file);
  ~SweepLock();
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace ves::results
