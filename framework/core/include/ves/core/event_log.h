#pragma once
// What happened in a run, in order. Observers, placements files and servers
// read it; nothing in the simulation reads it back.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ves/core/entity.h"

namespace ves::core {

struct Event {
  std::uint64_t frame = 0;
  std::string kind;  // "pick-up", "attach", "completed", ...
  int agent = -1;
  EntityId entity = kNoEntity;
  int cellX = 0, cellY = 0;
  std::string detail;
};

class EventLog {
 public:
  void add(Event e) {
    for (auto& l : listeners_) l(e);
    events_.push_back(std::move(e));
  }
  const std::vector<Event>& events() const { return events_; }
  void replace(std::vector<Event> events) { events_ = std::move(events); }  // a checkpoint's, listeners not told
  void listen(std::function<void(const Event&)> f) { listeners_.push_back(std::move(f)); }

 private:
  std::vector<Event> events_;
  std::vector<std::function<void(const Event&)>> listeners_;
};

}  // namespace ves::core
