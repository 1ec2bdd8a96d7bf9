#pragma once
// Units started by Slurm for `ves sweep --slurm`: the batch script (one job
// array, one ves-unit per task), and the three Slurm commands VES uses:
// sbatch to submit it, squeue to count its tasks, scancel to end them.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ves::cli {

struct SlurmRequest {
  std::string sweepName, engineAddress, unitListen;  // unitListen empty: each node's own address
  int units = 2;
  std::string partition, time;  // Slurm's own forms; empty: the cluster's defaults
  std::vector<std::string> sbatchArgs;
  std::vector<std::string> scripts;  // folders whose scripts the units may run
  std::filesystem::path outputDir;  // where Slurm writes each task's output
};

// Seconds in a Slurm time limit ("MM", "MM:SS", "HH:MM:SS", "D-HH", "D-HH:MM",
// "D-HH:MM:SS"); throws open::DocumentError naming --time.
long slurmSeconds(const std::string& time);

std::string batchScript(const SlurmRequest& r, const std::string& unitExecutable);

struct SlurmTasks {
  int running = 0, pending = 0;
};

class SlurmJob {
 public:
  // sbatch --parsable SCRIPT; throws std::runtime_error with sbatch's words.
  static SlurmJob submit(const std::filesystem::path& script);
  const std::string& id() const { return id_; }
  SlurmTasks tasks() const;  // from squeue (none when squeue does not answer)
  void cancel() const;       // scancel, then waits (up to 30 s) until squeue lists none of it

 private:
  explicit SlurmJob(std::string id) : id_(std::move(id)) {}
  std::string id_;
};

}  // namespace ves::cli
