// ves sweep SWEEP.xml: checks the sweep, starts an engine and N local units
// (or uses --ce), submits, shows progress until every run is committed, and
// says where the results are. ves unit --ce ADDRESS: joins a unit from here.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <chrono>
#include <optional>
#include <iostream>
#include <thread>

#include "child_process.h"
#include "database.h"
#include "database_check.h"
#include "cli_checks.h"
#include "../script_folders.h"
#include "../unit_options.h"
#include "commands.h"
#include "ves/open/output_target.h"
#include "slurm_job.h"
#include "sweep_progress.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"
#include "ves/open/document_error.h"
#include "ves/open/scenario_loader.h"
#include "ves/open/sweep.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/sweep_check.h"

namespace ves::cli {
namespace {
namespace fs = std::filesystem;

struct SweepArgs {
  std::string file, db, ce, listen = "127.0.0.1";
  std::vector<std::string> sets;  // --set PATH=VALUE on the sweep's scenario
  int units = 0;
  bool resume = false;
  // --slurm: the units are a Slurm job array
  bool slurm = false, dryRun = false;
  std::string partition, time, unitListen;
  std::vector<std::string> sbatchArgs;
  int slurmUnits() const { return units > 0 ? units : 2; }  // --slurm's default: two tasks
};

// The batch script goes next to the database; one VES did not write is never replaced.
fs::path writeBatchScript(const SweepArgs& a, const open::Sweep& spec, const std::string& db, const std::string& engine,
                          const std::vector<std::string>& scriptFolders) {
  SlurmRequest r;
  r.scripts = scriptFolders;
  r.sweepName = spec.name;
  r.engineAddress = engine;
  r.unitListen = !a.unitListen.empty() ? a.unitListen : a.listen.rfind("127.", 0) == 0 ? a.listen : "";
  r.units = a.slurmUnits();
  r.partition = a.partition;
  r.time = a.time;
  r.sbatchArgs = a.sbatchArgs;
  r.outputDir = fs::path(db).parent_path();
  const fs::path script = fs::path(db).replace_extension(".slurm.sh");
  auto ours = [](const fs::path& p) {
    std::ifstream in(p);
    std::string first, second;
    std::getline(in, first);
    std::getline(in, second);
    return second.rfind("# Written by ves sweep --slurm", 0) == 0;
  };
  open::OutputStream out("--slurm", script, ours);
  out.stream() << batchScript(r, binDir() + "/ves-unit");
  out.commit();
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  return script;
}

SweepCounts parseCounts(const open::DocumentReader& reader, const std::string& jobsXml, std::string& state) {
  open::Element jobs = reader.readString(jobsXml, "engine status", "jobs");
  const open::Element* s = jobs.child("sweep");
  if (!s) throw std::runtime_error("the engine no longer knows the sweep");
  auto n = [&](const char* k) { return static_cast<std::size_t>(std::stoull(s->attributeOr(k, "0"))); };
  SweepCounts c;
  c.total = n("total");
  c.done = n("done");
  c.skipped = n("skipped");
  c.failed = n("failed");
  c.running = n("running");
  c.retried = n("retried");
  c.unwritten = n("unwritten");
  c.writeError = s->attributeOr("write-error", "");
  c.units = static_cast<std::size_t>(std::stoull(jobs.attributeOr("units", "0")));
  c.elapsed = std::stod(s->attributeOr("elapsed", "0"));
  state = s->attributeOr("state", "");
  return c;
}

int sweep(CliContext& ctx, const SweepArgs& a) {
  // Everything about the sweep is checked here, before anything starts.
  open::Element doc = open::Sweep::resolve(ctx.reader(), a.file);
  // --set changes the sweep's scenario before its axes vary it (a new sweep id).
  if (!a.sets.empty()) {
    open::Element* scenario = doc.child("scenario");
    if (!scenario) throw open::DocumentError(doc.where(), "the sweep holds no scenario to --set");
    for (const std::string& set : a.sets) open::applyAssignment(ctx.reader(), *scenario, set);
  }
  if (!a.db.empty()) doc.setAttribute("database", a.db);
  std::string db = doc.attributeOr("database", "");
  if (db.empty()) throw open::DocumentError(doc.where(), "the sweep names no database; give database=\"FILE\" or --db");
  if (a.ce.empty()) db = std::filesystem::absolute(db).string();  // the engine may run elsewhere
  doc.setAttribute("database", db);
  const open::Sweep spec = open::Sweep::fromElement(doc);
  // The engine and units started here run the scripts of the user's own
  // sweep, from where they are (compiled for the check, never run by it).
  std::vector<std::string> scriptFolders;
  for (const plugin::ScriptUse& u : plugin::checkSweep(spec, ctx.reader(), ctx.registry()))
    scriptFolders.push_back(std::filesystem::path(u.path).parent_path().string());
  auto withScripts = [&](std::vector<std::string> args) { return servers::withScripts(std::move(args), scriptFolders); };
  if (a.resume && a.ce.empty() && !std::filesystem::exists(db))
    throw open::DocumentError("--resume", "there is nothing to resume: " + db + " does not exist");
  // A database VES may not write (a missing folder, a foreign or damaged file,
  // one another sweep is using) is refused before any server starts. An
  // engine given with --ce checks its own files.
  if (a.ce.empty()) results::checkResultsDatabase(a.db.empty() ? "database" : "--db", db, results::DatabaseUse::write);
  const std::string sweepXml = open::toXml(doc);
  if (a.slurm && !a.ce.empty()) throw open::DocumentError("--slurm", "starts its own engine; drop --ce");
  if (a.dryRun && !a.slurm) throw open::DocumentError("--dry-run", "goes with --slurm");
  if (!a.time.empty()) slurmSeconds(a.time);  // a bad --time fails before anything starts
  if (a.dryRun) {
    const fs::path script = writeBatchScript(a, spec, db, "corbaloc::" + a.listen + ":PORT/Engine", scriptFolders);
    std::cout << "wrote " << script.string() << " (not submitted; a real run puts the engine's address in it)\n";
    return kOk;
  }

  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  Child engine;
  std::vector<Child> units;
  auto stopUnits = [&] {
    for (Child& u : units) stop(u);
  };
  std::string address = a.ce;
  const int unitCount = a.slurm ? 0 : a.units > 0 ? a.units : (a.ce.empty() ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : 0);
  std::optional<SlurmJob> slurm;
  try {
    if (address.empty()) {
      engine = spawn(binDir() + "/ves-ce", withScripts({"--port", "0", "--listen", a.listen}), 20000);
      address = engine.address;
      std::cout << "engine-pid " << engine.pid << std::endl;
    }
    if (a.slurm) {
      const fs::path script = writeBatchScript(a, spec, db, address, scriptFolders);
      slurm = SlurmJob::submit(script);
      std::cout << "slurm job " << slurm->id() << ": " << a.slurmUnits() << " units (" << script.string()
                << ")" << std::endl;
    }
    for (int k = 0; k < unitCount; ++k) {
      units.push_back(spawn(binDir() + "/ves-unit", withScripts({"--ce", address, "--listen", a.listen}), 20000));
      std::cout << "unit-pid " << units.back().pid << std::endl;
    }
  } catch (...) {
    stopUnits();
    stop(engine);
    throw;
  }
  // Nothing of the sweep is left queued or running on the cluster, however it ends.
  struct CancelSlurm {
    std::optional<SlurmJob>& job;
    ~CancelSlurm() {
      if (job) job->cancel();
    }
  } cancelSlurm{slurm};
  std::string slurmNote;
  auto lastSlurmLook = std::chrono::steady_clock::time_point{};

  corba::Orb orb(corba::OrbOptions{});
  CORBA::Object_var obj = orb.resolve(address);
  ::ves::Engine_var ce = ::ves::Engine::_narrow(obj);
  int code = kOk;
  bool interrupted = false;
  std::size_t committed = 0, total = 0;
  std::string sweepId;
  try {
    CORBA::String_var id = ce->submit(sweepXml.c_str());
    sweepId = id.in();
    std::cout << "sweep " << spec.name << " " << id.in() << ": " << spec.runCount() << " runs into " << db << std::endl;
    SweepProgress progress(isatty(STDERR_FILENO));
    // Every run may crash its unit on each of its tries, and no more.
    const std::size_t maxUnitRestarts = servers::kMaxRunAttempts * spec.runCount() + units.size();
    std::size_t unitRestarts = 0;
    SweepCounts c;
    std::string state;
    timespec tick{0, 250'000'000};  // how often the display refreshes; signals end the wait early
    for (;;) {
      CORBA::String_var st = ce->status(id.in());
      c = parseCounts(ctx.reader(), st.in(), state);
      const bool over = state != "running";
      if (slurm && std::chrono::steady_clock::now() - lastSlurmLook > std::chrono::seconds(2)) {
        lastSlurmLook = std::chrono::steady_clock::now();
        const SlurmTasks t = slurm->tasks();
        slurmNote = "slurm: " + std::to_string(t.running) + " running, " + std::to_string(t.pending) + " pending, " +
                    std::to_string(std::max(0, a.slurmUnits() - t.running - t.pending)) + " gone";
      }
      progress.show(c, over, slurmNote);
      if (over) break;
      // A local unit that died (a run that crashes its unit) is replaced, so
      // the run's retries and the rest of the sweep go on: the engine records
      // a run that failed its last try as failed, with the reason.
      for (Child& u : units) {
        int status = 0;
        if (u.pid <= 0 || waitpid(u.pid, &status, WNOHANG) != u.pid) continue;
        u.pid = -1;
        if (unitRestarts >= maxUnitRestarts) continue;
        ++unitRestarts;
        try {
          u = spawn(binDir() + "/ves-unit", withScripts({"--ce", address, "--listen", a.listen}), 20000);
          std::cout << "unit-pid " << u.pid << std::endl;
        } catch (const std::exception& e) {
          std::cerr << "ves: a unit died and another could not be started: " << e.what() << "\n";
        }
      }
      if (!units.empty() && std::none_of(units.begin(), units.end(), [](const Child& u) { return u.pid > 0; })) {
        progress.show(c, true);
        std::cerr << "ves: every unit died (" << unitRestarts << " restarted); " << (c.done + c.skipped + c.failed) << " of "
                  << c.total << " runs are committed in " << db << "\n";
        code = kFailure;
        break;
      }
      siginfo_t info;
      if (sigtimedwait(&signals, &info, &tick) > 0) {
        progress.show(c, true);
        interrupted = true;  // said once the engine has stopped, from the database itself
        committed = c.done + c.skipped + c.failed;
        total = c.total;
        code = kFailure;
        break;
      }
    }
    if (code == kOk)
      std::cout << "sweep " << spec.name << ": " << c.total << " runs (" << c.done << " run now, " << c.skipped
                << " already done, " << c.failed << " failed, " << c.retried << " retried) in "
                << formatDuration(c.elapsed) << "; results in " << db << std::endl;
    if (code == kOk && c.unwritten)
      std::cerr << "ves: " << c.unwritten << " finished runs could not be written to the database (" << c.writeError
                << "); run again with --resume once it can take them\n";
    if (c.failed || c.unwritten) code = kFailure;
  } catch (const ::ves::Error& e) {
    stopUnits();
    stop(engine);
    throw std::runtime_error("the engine refused the sweep: " + corba::describe(e));
  } catch (const CORBA::SystemException& e) {
    std::cerr << "ves: the computational engine at " << (a.ce.empty() ? "pid " + std::to_string(engine.pid) : a.ce)
              << " stopped answering (" << corba::describe(e) << "); what was committed is in " << db
              << "; run again with --resume to finish\n";
    code = kFailure;
  }
  // A local engine stops its units when it stops.
  if (engine.pid > 0) {
    try {
      ce->shutdown();
    } catch (const CORBA::Exception&) {
    }
    int status = 0;
    waitpid(engine.pid, &status, 0);
    engine.pid = -1;
  }
  stopUnits();
  if (interrupted) {
    // A run may be committed between the last status and the engine's stop:
    // what the database holds is the count, when the database is here.
    if (a.ce.empty()) {
      try {
        results::Database d(db, results::Database::Mode::readOnly);
        committed = static_cast<std::size_t>(
            std::get<std::int64_t>(d.query("SELECT COUNT(*) FROM runs WHERE sweep_id=?", {sweepId}).at(0).at(0)));
      } catch (const std::exception&) {
      }
    }
    std::cerr << "ves: interrupted; " << committed << " of " << total << " runs are committed in " << db
              << "; run again with --resume to finish\n";
  }
  return code;
}

}  // namespace

void addSweepCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto a = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Run a parameter sweep on worker units; results in SQLite");
  cmd->add_option("sweep", a->file, "sweep document")->required();
  cmd->add_option("--units", a->units, "local units to start (default: one per core; none with --ce)")
      ->check(wholeBetween(1, 256));
  cmd->add_option("--set", a->sets, "PATH=VALUE on the sweep's scenario before its axes, e.g. world.placement=uniform")->take_all();
  cmd->add_option("--db", a->db, "results database (default: the sweep's database attribute)");
  cmd->add_option("--ce", a->ce, "submit to a running engine (corbaloc::HOST:PORT/Engine) instead of starting one");
  cmd->add_option("--listen", a->listen, "address local servers listen on");
  cmd->add_flag("--resume", a->resume, "finish a sweep begun on this database (re-running does the same)");
  cmd->add_flag("--slurm", a->slurm, "start the units as a Slurm job array (--units tasks, default 2); the engine runs here");
  cmd->add_option("--partition", a->partition, "--slurm: the partition to submit to");
  cmd->add_option("--time", a->time, "--slurm: each unit's time limit (Slurm's forms, e.g. 2:00:00); units leave before it");
  cmd->add_option("--sbatch-arg", a->sbatchArgs, "--slurm: one more #SBATCH line, e.g. --sbatch-arg=--mem=1G")
      ->allow_extra_args(false);
  cmd->add_option("--unit-listen", a->unitListen, "--slurm: address units listen on (default: each node's own)");
  cmd->add_flag("--dry-run", a->dryRun, "--slurm: write the batch script next to the database and stop");
  cmd->callback([&ctx, &result, a] { result = guarded([&] { return sweep(ctx, *a); }); });

  auto unitOptions = std::make_shared<servers::UnitOptions>();
  auto* unit = app.add_subcommand("unit", "Join a worker unit to an engine: ves unit --ce corbaloc::HOST:PORT/Engine");
  servers::addUnitOptions(*unit, *unitOptions);
  unit->callback([unitOptions, &result] {
    // ves-unit itself, so a unit never loads the rendering libraries this command links.
    std::vector<std::string> args = {binDir() + "/ves-unit"};
    for (const std::string& s : unitOptions->toArgs()) args.push_back(s);
    std::vector<char*> argv;
    for (std::string& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    std::cerr << "ves: cannot start " << args[0] << "\n";
    result = kFailure;
  });
}

}  // namespace ves::cli
