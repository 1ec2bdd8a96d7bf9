#pragma once
// Where `ves report` writes: an --out folder that exists or whose parent does,
// and a hidden staging folder of this process's own inside it, so a file
// appears in --out only when it is complete and a failure leaves nothing half
// written.
#include <filesystem>
#include <string>

namespace ves::cli {

class ReportFolder {
 public:
  // Checks --out (throws open::DocumentError naming it) and makes it and the
  // staging folder ("." + tag + ".partial-PID").
  ReportFolder(const std::string& out, const std::string& tag);
  ~ReportFolder();  // removes the staging folder and whatever is left in it
  ReportFolder(const ReportFolder&) = delete;
  ReportFolder& operator=(const ReportFolder&) = delete;

  // The check alone, making nothing: callers run it before any other work so
  // a bad --out is named first.
  static void check(const std::string& out);

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& out() const { return out_; }
  void moveOut() const;  // every file in the staging folder into --out

 private:
  std::filesystem::path out_, staging_;
  bool created_ = false;
};

}  // namespace ves::cli
