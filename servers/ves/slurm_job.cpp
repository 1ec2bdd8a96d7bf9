#include "slurm_job.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "ves/open/document_error.h"

namespace ves::cli {
namespace {

struct Output {
  int status = -1;
  std::string text;
};

// Runs a command (found on PATH) and returns its exit status and stdout+stderr.
Output capture(const std::vector<std::string>& argv) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> args;
    std::vector<std::string> copy = argv;
    for (std::string& s : copy) args.push_back(s.data());
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  Output o;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) o.text.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  o.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

// Single-quoted for bash.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

long slurmSeconds(const std::string& time) {
  auto fail = [&] {
    return open::DocumentError("--time " + time, "expected a Slurm time limit: MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS");
  };
  // At most 6 digits a field (a million days is beyond any cluster), so stol cannot overflow.
  if (time.empty() || time.size() > 20 || time.find_first_not_of("0123456789:-") != std::string::npos) throw fail();
  for (std::size_t i = 0, run = 0; i < time.size(); ++i)
    if ((run = std::isdigit(static_cast<unsigned char>(time[i])) ? run + 1 : 0) > 6) throw fail();
  long days = 0;
  std::string rest = time;
  const bool hasDays = rest.find('-') != std::string::npos;
  if (hasDays) {
    const auto dash = rest.find('-');
    if (dash == 0 || rest.find('-', dash + 1) != std::string::npos) throw fail();
    days = std::stol(rest.substr(0, dash));
    rest = rest.substr(dash + 1);
  }
  std::vector<long> parts;
  std::stringstream ss(rest);
  for (std::string p; std::getline(ss, p, ':');) {
    if (p.empty()) throw fail();
    parts.push_back(std::stol(p));
  }
  if (parts.empty() || parts.size() > 3) throw fail();
  long s = 0;
  if (hasDays) {  // D-HH[:MM[:SS]]
    const long mult[3] = {3600, 60, 1};
    for (std::size_t i = 0; i < parts.size(); ++i) s += parts[i] * mult[i];
  } else if (parts.size() == 1) {
    s = parts[0] * 60;  // minutes
  } else if (parts.size() == 2) {
    s = parts[0] * 60 + parts[1];
  } else {
    s = parts[0] * 3600 + parts[1] * 60 + parts[2];
  }
  s += days * 86400;
  if (s <= 0) throw fail();
  return s;
}

std::string batchScript(const SlurmRequest& r, const std::string& unitExecutable) {
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# Written by ves sweep --slurm for sweep " << r.sweepName << ": one ves-unit per array task,\n"
    << "# each joining the computational engine below and leaving when it goes.\n"
    << "#SBATCH --job-name=ves-" << r.sweepName << "\n"
    << "#SBATCH --array=0-" << r.units - 1 << "\n"
    << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (r.outputDir / (r.sweepName + ".slurm-%A_%a.out")).string() << "\n";
  if (!r.partition.empty()) o << "#SBATCH --partition=" << r.partition << "\n";
  if (!r.time.empty()) o << "#SBATCH --time=" << r.time << "\n";
  for (const std::string& a : r.sbatchArgs) o << "#SBATCH " << a << "\n";
  // The engine calls each unit back: on its node's own address unless told.
  o << "listen=" << (r.unitListen.empty() ? "$(hostname -I | cut -d' ' -f1)" : quoted(r.unitListen)) << "\n"
    << "exec " << quoted(unitExecutable) << " --ce " << quoted(r.engineAddress) << " --listen \"$listen\""
    << " --name \"slurm-${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"";
  if (!r.time.empty()) o << " --time-limit " << slurmSeconds(r.time);
  for (const std::string& f : r.scripts) o << " --scripts " << quoted(f);
  o << "\n";
  return o.str();
}

SlurmJob SlurmJob::submit(const std::filesystem::path& script) {
  const Output o = capture({"sbatch", "--parsable", script.string()});
  if (o.status == 127) throw std::runtime_error("--slurm: sbatch not found (is Slurm's client installed and on PATH?)");
  const std::string line = firstLine(o.text);
  const std::string id = line.substr(0, line.find(';'));  // "ID" or "ID;CLUSTER"
  if (o.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("--slurm: sbatch refused " + script.string() + ": " + firstLine(o.text));
  return SlurmJob(id);
}

SlurmTasks SlurmJob::tasks() const {
  const Output o = capture({"squeue", "-h", "-r", "-j", id_, "-o", "%t"});
  SlurmTasks t;
  if (o.status != 0) return t;
  std::stringstream ss(o.text);
  for (std::string state; std::getline(ss, state);) {
    if (state == "PD") ++t.pending;
    else if (!state.empty()) ++t.running;  // R, CG, CF, S...: holding a node
  }
  return t;
}

void SlurmJob::cancel() const {
  capture({"scancel", id_});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    const SlurmTasks t = tasks();
    if (t.running + t.pending == 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // polling Slurm until its tasks are gone
  }
}

}  // namespace ves::cli
