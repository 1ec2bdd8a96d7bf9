#pragma once
// Delivers events to subscribed listeners from its own thread with oneway
// calls, so a slow or dead listener never stalls the caller. A listener whose
// calls fail `dropAfter` times in a row is dropped.
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ves/corba/ves.hh"

namespace ves::corba {

class Notifier {
 public:
  explicit Notifier(int dropAfter = 3, std::size_t backlog = 1000);
  ~Notifier();
  void subscribe(::ves::Listener_ptr listener);
  void publish(std::string eventXml);  // never blocks on a listener
  std::size_t listeners() const;

 private:
  void loop();
  struct Entry {
    ::ves::Listener_var ref;
    int failures = 0;
    std::uint64_t id = 0;  // matched by id, not by a CORBA call, after a round of sends
  };
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::string> queue_;
  std::vector<Entry> listeners_;
  int dropAfter_;
  std::size_t backlog_;
  bool stop_ = false;
  std::uint64_t nextId_ = 1;
  std::thread thread_;
};

}  // namespace ves::corba
