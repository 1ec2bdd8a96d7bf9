// ves bench ctl: round trips through a running session's conductor, next to a
// raw TCP ping-pong on loopback, and calls per second from concurrent clients.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <thread>

#include "cli_checks.h"
#include "commands.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"

namespace ves::cli {
namespace {
using Clock = std::chrono::steady_clock;

struct Percentiles {
  double median, p99;
};

Percentiles percentiles(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  return {us[us.size() / 2], us[std::min(us.size() - 1, us.size() * 99 / 100)]};
}

// One byte there and back over a loopback TCP connection, n times.
std::vector<double> tcpPingPong(int n) {
  int server = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(server, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  getsockname(server, reinterpret_cast<sockaddr*>(&addr), &len);
  listen(server, 1);
  std::thread echo([server, n] {
    int c = accept(server, nullptr, nullptr);
    int one = 1;
    setsockopt(c, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    char b;
    for (int i = 0; i < n && read(c, &b, 1) == 1; ++i) (void)!write(c, &b, 1);
    close(c);
  });
  int c = socket(AF_INET, SOCK_STREAM, 0);
  connect(c, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  int one = 1;
  setsockopt(c, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  std::vector<double> us;
  char b = 'x';
  for (int i = 0; i < n; ++i) {
    auto t0 = Clock::now();
    (void)!write(c, &b, 1);
    (void)!read(c, &b, 1);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  close(c);
  echo.join();
  close(server);
  return us;
}

int benchCtl(const std::string& address, int clients, int calls) {
  corba::Orb orb(corba::OrbOptions{});
  CORBA::Object_var obj = orb.resolve(address);
  ::ves::Conductor_var c = ::ves::Conductor::_unchecked_narrow(obj);
  auto time = [&](auto call, int n) {
    std::vector<double> us;
    for (int i = 0; i < n; ++i) {
      auto t0 = Clock::now();
      call();
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
    return percentiles(us);
  };
  c->pause();
  for (int i = 0; i < 200; ++i) CORBA::String_var(c->state());  // warm connections
  const Percentiles tcp = percentiles(tcpPingPong(5000));
  const Percentiles state = time([&] { CORBA::String_var s = c->state(); }, 2000);
  const Percentiles step = time([&] { c->step(1); }, 2000);
  // A running world's state is never cached: each call goes to the explorer,
  // which answers between frames.
  c->reset();  // from frame 0, so the world is still running while it is measured
  c->start();
  std::string last;
  const Percentiles running = time([&] { CORBA::String_var s = c->state(); last = s.in(); }, 300);
  const bool stillRunning = last.find("running=\"true\"") != std::string::npos;
  c->pause();

  // Throughput of small calls: 8 clients asking for the state of a paused world (the cached copy).
  std::atomic<int> stateErrors{0};
  auto s0 = Clock::now();
  {
    std::vector<std::thread> threads;
    for (int t = 0; t < clients; ++t)
      threads.emplace_back([&] {
        for (int i = 0; i < calls; ++i) {
          try {
            CORBA::String_var s = c->state();
          } catch (const CORBA::Exception&) {
            ++stateErrors;
          }
        }
      });
    for (auto& th : threads) th.join();
  }
  const double stateSeconds = std::chrono::duration<double>(Clock::now() - s0).count();

  std::atomic<int> errors{0}, done{0};
  auto t0 = Clock::now();
  std::vector<std::thread> threads;
  for (int t = 0; t < clients; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < calls; ++i) {
        try {
          switch ((i + t) % 4) {
            case 0: { CORBA::String_var s = c->state(); break; }
            case 1: c->step(1); break;
            case 2: { CORBA::String_var s = c->command("<command name=\"state\"/>"); break; }
            case 3: { ::ves::Bytes_var png = c->frame("top", 64, 48); if (png->length() < 8) ++errors; break; }
          }
          ++done;
        } catch (const CORBA::Exception&) {
          ++errors;
        }
      }
    });
  for (auto& th : threads) th.join();
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::cout << std::fixed << std::setprecision(1) << "ctl: through the conductor at " << address << "\n"
            << "  raw TCP ping-pong  median " << tcp.median << " us, p99 " << tcp.p99 << " us\n"
            << "  state(), paused world (the conductor's cached copy)   median " << state.median << " us, p99 "
            << state.p99 << " us (" << state.median / tcp.median << "x TCP)\n"
            << "  state(), running world (forwarded to the explorer)    median " << running.median << " us, p99 "
            << running.p99 << " us" << (stillRunning ? "" : " (the world finished during the measurement)") << "\n"
            << "  step(1), paused world (the explorer steps one frame)  median " << step.median << " us, p99 "
            << step.p99 << " us\n"
            << "  " << clients << " clients x " << calls << " state() calls: " << std::setprecision(0)
            << clients * calls / stateSeconds << " calls/s (paused world, cached), errors " << stateErrors.load() << "\n"
            << "  " << clients << " clients x " << calls << " mixed calls (state, step, command, frame 64x48): "
            << std::setprecision(0) << done / seconds << " calls/s, errors " << errors.load() << "\n";
  return errors.load() == 0 && stateErrors.load() == 0 ? kOk : kFailure;
}

}  // namespace

void addBenchCtl(CLI::App& bench, int& result) {
  auto address = std::make_shared<std::string>(std::getenv("VES_CONDUCTOR") ? std::getenv("VES_CONDUCTOR")
                                                                            : "corbaloc::127.0.0.1:17400/Conductor");
  auto clients = std::make_shared<int>(8);
  auto calls = std::make_shared<int>(1000);
  auto* cmd = bench.add_subcommand("ctl", "round trips and calls/s through a running session's conductor");
  cmd->add_option("--conductor", *address, "conductor address");
  cmd->add_option("--clients", *clients, "concurrent clients")->check(wholeBetween(1, 64));
  cmd->add_option("--calls", *calls, "calls per client")->check(wholeAtLeast(1));
  cmd->callback([&result, address, clients, calls] {
    result = guarded([&] {
      try {
        return benchCtl(*address, *clients, *calls);
      } catch (const CORBA::SystemException& e) {
        std::cerr << "ves: no conductor answering at " << *address << " (" << corba::describe(e) << ")\n";
        return kFailure;
      }
    });
  });
}

}  // namespace ves::cli
