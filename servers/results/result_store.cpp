#include "result_store.h"

#include <chrono>
#include <ctime>

namespace ves::results {
namespace {

std::string nowUtc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

namespace {
// Before SQLite opens (and would create or convert) it: a foreign or damaged
// file is refused untouched.
const std::string& checked(const std::string& file) {
  checkResultsDatabase("", file, DatabaseUse::write);
  return file;
}
}  // namespace

ResultStore::ResultStore(const std::string& file)
    : db_(checked(file), Database::Mode::readWrite), lock_(std::make_unique<SweepLock>(file)) {
  db_.exec("PRAGMA journal_mode=WAL");
  db_.exec("PRAGMA synchronous=NORMAL");
  db_.exec(
      "CREATE TABLE IF NOT EXISTS sweeps(id TEXT PRIMARY KEY, name TEXT NOT NULL, scenario TEXT NOT NULL,"
      " runs INTEGER NOT NULL, repetitions INTEGER NOT NULL, base_seed INTEGER NOT NULL, axes TEXT NOT NULL,"
      " document TEXT NOT NULL, submitted TEXT NOT NULL)");
  db_.exec(
      "CREATE TABLE IF NOT EXISTS runs(sweep_id TEXT NOT NULL REFERENCES sweeps(id), run INTEGER NOT NULL,"
      " repetition INTEGER NOT NULL, seed INTEGER NOT NULL, frames INTEGER, completed INTEGER NOT NULL,"
      " reason TEXT, stuck_agents INTEGER, failure TEXT,"
      " attempts INTEGER NOT NULL, wall_seconds REAL, unit TEXT, host TEXT, finished_at TEXT,"
      " PRIMARY KEY(sweep_id, run))");
  // The measures a run's world and controllers declared: one row a metric
  // (grp '') and, with several groups, one a group too. A database of an
  // older VES gains the table and keeps its own columns.
  db_.exec(
      "CREATE TABLE IF NOT EXISTS metrics(sweep_id TEXT NOT NULL, run INTEGER NOT NULL, grp TEXT NOT NULL,"
      " position INTEGER NOT NULL, name TEXT NOT NULL, unit TEXT, value REAL, PRIMARY KEY(sweep_id, run, grp, name))");
}

ResultStore::~ResultStore() {
  try {
    std::lock_guard<std::mutex> l(m_);
    db_.exec("PRAGMA wal_checkpoint(TRUNCATE)");
    db_.exec("PRAGMA journal_mode=DELETE");
  } catch (const std::exception&) {
    // Busy with a reader, or a read-only disk: the WAL stays and SQLite reads it next time.
  }
}

std::set<std::size_t> ResultStore::begin(const open::Sweep& sweep, const std::string& sweepId,
                                         const std::string& document) {
  std::lock_guard<std::mutex> l(m_);
  std::set<std::string> columns;
  for (const auto& row : db_.query("SELECT name FROM pragma_table_info('runs')")) columns.insert(asText(row[0]));
  std::string axes;
  for (const open::SweepAxis& a : sweep.axes) {
    if (!axes.empty()) axes += ',';
    axes += a.path;
    if (!columns.count(a.path)) db_.exec("ALTER TABLE runs ADD COLUMN " + quoteIdentifier(a.path));
  }
  db_.query("INSERT OR IGNORE INTO sweeps VALUES(?,?,?,?,?,?,?,?,?)",
            {sweepId, sweep.name, sweep.scenario.attributeOr("name", ""), static_cast<std::int64_t>(sweep.runCount()),
             static_cast<std::int64_t>(sweep.repetitions), static_cast<std::int64_t>(sweep.baseSeed), axes, document,
             nowUtc()});
  std::set<std::size_t> done;
  for (const auto& row : db_.query("SELECT run FROM runs WHERE sweep_id=?", {sweepId}))
    done.insert(static_cast<std::size_t>(std::get<std::int64_t>(row[0])));
  return done;
}

bool ResultStore::commit(const std::string& sweepId, const open::Sweep& sweep, const RunRecord& rec) {
  std::string sql =
      "INSERT OR IGNORE INTO runs(sweep_id, run, repetition, seed, frames, completed, reason,"
      " stuck_agents, failure, attempts, wall_seconds, unit, host, finished_at";
  std::string marks = "?,?,?,?,?,?,?,?,?,?,?,?,?,?";
  for (const open::SweepAxis& a : sweep.axes) {
    sql += ',';
    sql += quoteIdentifier(a.path);
    marks += ",?";
  }
  sql += ") VALUES(" + marks + ")";
  const open::SweepRun& r = *rec.run;
  const bool ran = rec.failure.empty();
  auto orNull = [&](Value v) { return ran ? v : Value{}; };
  std::vector<Value> p = {sweepId,
                          static_cast<std::int64_t>(r.index),
                          static_cast<std::int64_t>(r.repetition),
                          static_cast<std::int64_t>(r.seed),
                          orNull(static_cast<std::int64_t>(rec.result.frames)),
                          static_cast<std::int64_t>(ran && rec.result.completed ? 1 : 0),
                          ran && !rec.result.reason.empty() ? Value{rec.result.reason} : Value{},
                          orNull(static_cast<std::int64_t>(rec.result.stuckAgents)),
                          ran ? Value{} : Value{rec.failure},
                          static_cast<std::int64_t>(rec.attempts),
                          rec.wallSeconds,
                          rec.unit,
                          rec.host,
                          nowUtc()};
  for (const std::string& v : r.values) p.push_back(typedValue(v));
  std::lock_guard<std::mutex> l(m_);
  // The run and its measures together, or neither.
  db_.exec("BEGIN");
  try {
    db_.query(sql, p);
    const bool fresh = db_.changes() > 0;
    if (fresh && ran) {
      const auto& groups = rec.result.groups;
      for (std::size_t k = 0; k < rec.result.metrics.size(); ++k) {
        const open::MetricResult& m = rec.result.metrics[k];
        auto row = [&](const std::string& grp, const std::optional<double>& v) {
          db_.query("INSERT OR IGNORE INTO metrics VALUES(?,?,?,?,?,?,?)",
                    {sweepId, static_cast<std::int64_t>(r.index), grp, static_cast<std::int64_t>(k), m.name, m.unit,
                     v ? Value{*v} : Value{}});
        };
        row("", m.value);
        if (groups.size() > 1)
          for (std::size_t g = 0; g < m.groups.size() && g < groups.size(); ++g) row(groups[g].name, m.groups[g]);
      }
    }
    db_.exec("COMMIT");
    return fresh;
  } catch (...) {
    db_.exec("ROLLBACK");
    throw;
  }
}

}  // namespace ves::results
