// ves bench soak --minutes M: a session under load for M minutes. Eight
// clients make mixed calls through the conductor (state, step, set, frame, raw
// command, submit of a small sweep: every other one of robots controlled from
// Python), one more connects and drops mid-call, and
// every second each server's resident memory and open descriptors are sampled.
// Reports calls, errors, and memory and descriptor growth per server.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "child_process.h"
#include "cli_checks.h"
#include "commands.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"
#include "ves/open/install_layout.h"
#include "ves/open/sweep.h"
#include "ves/open/xml_writer.h"

namespace ves::cli {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A base port with `count` free ports from it on 127.0.0.1.
int freePortBase(int count) {
  for (int attempt = 0; attempt < 200; ++attempt) {
    const int base = 20000 + static_cast<int>((getpid() * 7919 + attempt * 104729) % 30000);
    bool free = true;
    for (int p = base; p < base + count && free; ++p) {
      const int s = socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      a.sin_port = htons(static_cast<std::uint16_t>(p));
      free = bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
      close(s);
    }
    if (free) return base;
  }
  throw std::runtime_error("no free ports on 127.0.0.1");
}

struct Session {
  pid_t pid = -1;
  std::map<std::string, std::string> info;  // what `ves session` printed: addresses and pids
};

Session startSession(const std::string& scenario, int base, const fs::path& db) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t parent = getpid();
  Session s;
  s.pid = fork();
  if (s.pid == 0) {
    dieWithParent(parent);
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    close(fds[1]);
    const std::string ves = binDir() + "/ves", port = std::to_string(base), dbs = db.string();
    execl(ves.c_str(), ves.c_str(), "session", scenario.c_str(), "--port-base", port.c_str(), "--db", dbs.c_str(), nullptr);
    _exit(127);
  }
  close(fds[1]);
  std::string line;
  char ch;
  while (read(fds[0], &ch, 1) == 1) {
    if (ch != '\n') {
      line += ch;
      continue;
    }
    if (line == "session ready") break;
    if (auto sp = line.find(' '); sp != std::string::npos) s.info[line.substr(0, sp)] = line.substr(sp + 1);
    line.clear();
  }
  close(fds[0]);
  if (line != "session ready") throw std::runtime_error("the session did not start");
  return s;
}

struct Sample {
  double seconds;
  long rssKiB;
  int fds;
};

Sample sample(pid_t pid, double t) {
  Sample s{t, -1, -1};
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string l; std::getline(status, l);)
    if (l.rfind("VmRSS:", 0) == 0) s.rssKiB = std::stol(l.substr(6));
  std::error_code ec;
  int n = 0;
  for (auto it = fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec); !ec && it != fs::directory_iterator();
       it.increment(ec))
    ++n;
  if (!ec) s.fds = n;
  return s;
}

// A client that goes away mid-call: a GIOP request header announcing a body it
// never sends in full, or a connection closed at once, or bytes that are not
// GIOP at all.
void dropMidCall(int port, int kind) {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    if (kind == 0) {
      const unsigned char header[12] = {'G', 'I', 'O', 'P', 1, 2, 1, 0, 0, 0, 0x10, 0};  // little-endian, 4 KiB body
      const char body[24] = {};
      (void)!write(s, header, sizeof header);
      (void)!write(s, body, sizeof body);
    } else if (kind == 1) {
      const char junk[] = "GET / HTTP/1.0\r\n\r\n";
      (void)!write(s, junk, sizeof junk - 1);
    }
  }
  close(s);
}

int soak(CliContext& ctx, const std::string& scenario, double minutes) {
  const fs::path dir = fs::temp_directory_path() / ("ves-soak-" + std::to_string(getpid()));
  fs::create_directory(dir);
  struct RemoveDir {
    fs::path d;
    ~RemoveDir() {
      std::error_code ec;
      for (const char* f : {"soak.sqlite", "soak.sqlite-wal", "soak.sqlite-shm", "sweep.xml", "sweep-python.xml"}) fs::remove(d / f, ec);
      fs::remove(d, ec);
    }
  } removeDir{dir};
  const int base = freePortBase(3);
  Session session = startSession(scenario, base, dir / "soak.sqlite");
  const std::string address = session.info.at("conductor");
  const std::vector<std::pair<std::string, pid_t>> servers = {
      {"conductor", std::stoi(session.info.at("conductor-pid"))},
      {"explorer", std::stoi(session.info.at("explorer-pid"))},
      {"engine", std::stoi(session.info.at("engine-pid"))},
      {"unit", std::stoi(session.info.at("unit-pid"))}};
  // The same small sweep each time, its scenario inline as ves ctl submit sends it.
  std::ofstream(dir / "sweep.xml") << "<sweep name=\"soak\" scenario=\"" << fs::absolute(scenario).string()
                                   << "\" repetitions=\"2\" database=\"" << (dir / "soak.sqlite").string()
                                   << "\"><axis path=\"agents.count\"><value>2</value><value>3</value></axis></sweep>";
  const std::string sweep = open::toXml(open::Sweep::resolve(ctx.reader(), dir / "sweep.xml"));
  // Every other submit: robots controlled from Python (the shipped example, whose folder every server allows).
  std::ofstream(dir / "sweep-python.xml") << "<sweep name=\"soak-python\" scenario=\""
                                          << (open::shareDir() / "examples/python-controllers/diffusion-100.xml").string()
                                          << "\" repetitions=\"2\" database=\"" << (dir / "soak.sqlite").string()
                                          << "\"><axis path=\"run.frames-max\"><value>100</value></axis>"
                                             "<axis path=\"agents.count\"><value>10</value><value>20</value></axis></sweep>";
  const std::string pythonSweep = open::toXml(open::Sweep::resolve(ctx.reader(), dir / "sweep-python.xml"));

  corba::Orb orb(corba::OrbOptions{});
  CORBA::Object_var obj = orb.resolve(address);
  ::ves::Conductor_var c = ::ves::Conductor::_unchecked_narrow(obj);
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(minutes * 60));
  std::atomic<bool> stop{false};
  std::atomic<long> calls{0}, drops{0}, submits{0};
  std::mutex errorsM;
  std::map<std::string, long> errors;

  // Warm-up ends once every client has made each kind of call once and the
  // first sweep has been run through (so the database is open and the unit
  // has built a world), or after the first minute (a third of a shorter
  // soak), whichever is later: under a sanitizer a third of a short soak can
  // pass before the first sweep, and its first use was taken for growth.
  std::atomic<int> warmed{0};
  std::atomic<double> warmedAt{0};
  auto firstRound = [&](int t) {
    for (int kind = 0; kind < 20 && !stop; ++kind) {
      try {
        if (kind == 16 && t == 0) {
          CORBA::String_var id = c->submit(sweep.c_str());
          for (;;) {  // the first sweep through, before anything is measured
            CORBA::String_var jobs = c->jobs();
            if (std::string(jobs.in()).find("state=\"running\"") == std::string::npos || stop) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));  // polling the engine's status
          }
        } else if (kind < 6) {
          CORBA::String_var st = c->state();
        } else if (kind < 13 && kind >= 11) {
          ::ves::Bytes_var png = c->frame("top", 160, 120);
        } else if (kind < 10 && kind >= 6) {
          c->step(1);
        }
        ++calls;
      } catch (const CORBA::Exception& e) {
        std::lock_guard<std::mutex> l(errorsM);
        ++errors[e._name()];
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> l(errorsM);
        ++errors[e.what()];
      }
    }
    if (++warmed == 8) warmedAt = std::chrono::duration<double>(Clock::now() - start).count();
  };

  std::vector<std::thread> clients;
  for (int t = 0; t < 8; ++t)
    clients.emplace_back([&, t] {
      firstRound(t);
      for (long i = 0; !stop; ++i) {
        const int kind = static_cast<int>((i * 7 + t) % 20);
        try {
          if (kind < 6) {
            CORBA::String_var s = c->state();
          } else if (kind < 10) {
            c->step(static_cast<CORBA::ULong>(1 + i % 3));
          } else if (kind == 10) {
            c->set("agents.count", std::to_string(8 + (i + t) % 17).c_str());
          } else if (kind < 13) {
            ::ves::Bytes_var png = c->frame("top", 160, 120);
            if (png->length() < 8) throw std::runtime_error("empty frame");
          } else if (kind < 16) {
            CORBA::String_var s = c->command("<command name=\"step\"><data name=\"frames\"><integer>2</integer></data></command>");
          } else if (kind == 16 && i % 25 == 0) {
            CORBA::String_var id = c->submit(submits++ % 2 ? pythonSweep.c_str() : sweep.c_str());
          } else {
            CORBA::String_var s = c->command("<command name=\"state\"/>");
          }
          ++calls;
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> l(errorsM);
          ++errors[e.what()];
        } catch (const ::ves::Error& e) {
          std::lock_guard<std::mutex> l(errorsM);
          ++errors[e.message.in()];
        } catch (const CORBA::Exception& e) {
          std::lock_guard<std::mutex> l(errorsM);
          ++errors[e._name()];
        }
      }
    });
  std::thread dropper([&] {
    for (int i = 0; !stop; ++i) {
      dropMidCall(base, i % 3);
      ++drops;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));  // pacing the drops, not waiting on anything
    }
  });

  std::map<std::string, std::vector<Sample>> samples;
  while (Clock::now() < end) {
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    for (const auto& [name, pid] : servers) samples[name].push_back(sample(pid, t));
    std::this_thread::sleep_until(std::min(end, Clock::now() + std::chrono::seconds(1)));  // the sampling period
  }
  stop = true;
  for (auto& th : clients) th.join();
  dropper.join();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  for (const auto& [name, pid] : servers) samples[name].push_back(sample(pid, seconds));

  long errorCount = 0;
  for (const auto& [what, n] : errors) errorCount += n;
  // Growth is measured after warm-up (above), when caches, connection pools
  // and the database are there.
  const bool warmedUp = warmed == 8;
  const double warm = std::max(std::min(60.0, seconds / 3), warmedUp ? warmedAt.load() : seconds);
  bool flat = true, small = true;
  std::cout << std::fixed << std::setprecision(1) << "soak: " << seconds << " s, 8 clients of mixed calls + 1 dropping "
            << "mid-call, through " << address << "\n"
            << "  calls " << calls.load() << " (" << std::setprecision(0) << calls.load() / seconds << "/s), errors "
            << errorCount << ", dropped connections " << drops.load() << ", sweeps submitted " << submits.load()
            << " (every other one of Python-controlled robots)\n";
  for (const auto& [what, n] : errors) std::cout << "  error x" << n << ": " << what << "\n";
  for (const auto& [name, pid] : servers) {
    const auto& ss = samples[name];
    const auto warmIt = std::find_if(ss.begin(), ss.end(), [&](const Sample& s) { return s.seconds >= warm; });
    const Sample& w = warmIt == ss.end() ? ss.front() : *warmIt;
    const Sample& last = ss.back();
    int fdMin = w.fds, fdMax = w.fds;
    long rssMax = w.rssKiB;
    for (auto it = warmIt; it != ss.end(); ++it) {
      fdMin = std::min(fdMin, it->fds);
      fdMax = std::max(fdMax, it->fds);
      rssMax = std::max(rssMax, it->rssKiB);
    }
    const double growth = w.rssKiB > 0 ? 100.0 * static_cast<double>(last.rssKiB - w.rssKiB) / static_cast<double>(w.rssKiB) : 0;
    if (last.rssKiB < 0 || last.fds < 0) flat = false;  // the server died
    if (last.fds > w.fds + 4) flat = false;
    if (growth > 5) small = false;
    std::cout << std::setprecision(1) << "  " << std::left << std::setw(9) << name << std::right << " RSS "
              << w.rssKiB / 1024.0 << " MiB at " << w.seconds << " s -> " << last.rssKiB / 1024.0 << " MiB at end ("
              << std::showpos << growth << std::noshowpos << " %, peak " << rssMax / 1024.0 << " MiB); fds " << w.fds
              << " -> " << last.fds << " (range " << fdMin << ".." << fdMax << ")\n";
  }
  if (!warmedUp) {
    std::cout << "  warm-up (every call once, the first sweep through) did not end: growth not measured; soak longer\n";
    small = flat = false;
  } else {
    std::cout << std::setprecision(1) << "  warm-up over at " << warm << " s\n";
  }
  std::cout << "  targets: 0 errors " << (errorCount == 0 ? "met" : "MISSED") << ", RSS growth <= 5 % after warm-up "
            << (small ? "met" : "MISSED") << ", fd count flat " << (flat ? "met" : "MISSED") << "\n";
  try {
    c->shutdown();
  } catch (const CORBA::Exception&) {
  }
  waitpid(session.pid, nullptr, 0);
  return errorCount == 0 && flat ? kOk : kFailure;
}

}  // namespace

void addBenchSoak(CLI::App& bench, CliContext& ctx, int& result) {
  auto minutes = std::make_shared<double>(10);
  auto scenario = std::make_shared<std::string>((open::shareDir() / "scenarios" / "thesis-testcase.xml").string());
  auto* cmd = bench.add_subcommand("soak", "a session under mixed load: errors, memory and descriptor growth per server");
  cmd->add_option("--minutes", *minutes, "how long (default 10)")->check(realAtLeast(0.05));
  cmd->add_option("--scenario", *scenario, "scenario (default: thesis-testcase)");
  cmd->callback([&ctx, &result, minutes, scenario] { result = guarded([&] { return soak(ctx, *scenario, *minutes); }); });
}

}  // namespace ves::cli
