#pragma once
// Keeps one call open on the explorer (Explorer::hold), so the conductor learns
// the moment the explorer goes away: the call fails when its connection drops.
// Then the conductor stops trusting what it kept (its copy of the state) and
// brings a restarted explorer up to date on the next request.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "ves/corba/orb.h"
#include "ves/corba/ves.hh"

namespace ves::servers {

class ExplorerWatch {
 public:
  ExplorerWatch(corba::Orb& orb, std::string address, std::function<void()> lost);
  ~ExplorerWatch();
  ExplorerWatch(const ExplorerWatch&) = delete;
  ExplorerWatch& operator=(const ExplorerWatch&) = delete;

  // The explorer answered a request: hold it, unless that is being done.
  void answered();
  void stop();

 private:
  void loop();
  corba::Orb& orb_;
  std::string address_;
  std::function<void()> lost_;
  std::mutex m_;
  std::condition_variable cv_;
  bool holding_ = false, wanted_ = false, stop_ = false;
  std::thread thread_;
};

}  // namespace ves::servers
