#include "ves/corba/notifier.h"

namespace ves::corba {

Notifier::Notifier(int dropAfter, std::size_t backlog) : dropAfter_(dropAfter), backlog_(backlog), thread_([this] { loop(); }) {}

Notifier::~Notifier() {
  {
    std::lock_guard<std::mutex> l(m_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void Notifier::subscribe(::ves::Listener_ptr listener) {
  std::lock_guard<std::mutex> l(m_);
  listeners_.push_back({::ves::Listener::_duplicate(listener), 0, nextId_++});
}

void Notifier::publish(std::string eventXml) {
  {
    std::lock_guard<std::mutex> l(m_);
    if (listeners_.empty()) return;
    if (queue_.size() >= backlog_) queue_.pop_front();  // a backlog means someone is slow: drop the oldest
    queue_.push_back(std::move(eventXml));
  }
  cv_.notify_one();
}

std::size_t Notifier::listeners() const {
  std::lock_guard<std::mutex> l(m_);
  return listeners_.size();
}

void Notifier::loop() {
  std::unique_lock<std::mutex> l(m_);
  while (true) {
    cv_.wait(l, [&] { return stop_ || !queue_.empty(); });
    if (stop_) return;
    std::string event = std::move(queue_.front());
    queue_.pop_front();
    std::vector<Entry> targets = listeners_;
    l.unlock();
    std::vector<bool> failed(targets.size(), false);
    for (std::size_t i = 0; i < targets.size(); ++i) {
      try {
        targets[i].ref->notify(event.c_str());
      } catch (const CORBA::Exception&) {
        failed[i] = true;
      }
    }
    l.lock();
    for (std::size_t i = 0; i < targets.size(); ++i)
      for (auto it = listeners_.begin(); it != listeners_.end(); ++it)
        if (it->id == targets[i].id) {
          it->failures = failed[i] ? it->failures + 1 : 0;
          if (it->failures >= dropAfter_) listeners_.erase(it);
          break;
        }
  }
}

}  // namespace ves::corba
