#pragma once
// The last <state> the explorer answered, kept while the world cannot change
// without the conductor knowing: not running, and no request that changes it
// since. state() is then answered here, one hop instead of two. Every request
// that may change the world goes through the conductor, which invalidates the
// copy before and after forwarding it; an answer that raced a change (its
// epoch moved on) is not kept.
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

namespace ves::servers {

class StateCache {
 public:
  void invalidate() {
    std::lock_guard<std::mutex> l(m_);
    ++epoch_;
    valid_ = false;
  }
  void setRunning(bool running) {
    std::lock_guard<std::mutex> l(m_);
    running_ = running;
    ++epoch_;
    valid_ = false;
  }
  // A change under way (a long step) may move the world between any two
  // answers: nothing is kept or answered from the copy until it is over.
  void beginChange() {
    std::lock_guard<std::mutex> l(m_);
    ++changing_;
    ++epoch_;
    valid_ = false;
  }
  void endChange() {
    std::lock_guard<std::mutex> l(m_);
    --changing_;
    ++epoch_;
    valid_ = false;
  }
  std::optional<std::string> get() const {
    std::lock_guard<std::mutex> l(m_);
    if (valid_ && !running_ && changing_ == 0) return text_;
    return std::nullopt;
  }
  std::uint64_t epoch() const {
    std::lock_guard<std::mutex> l(m_);
    return epoch_;
  }
  // Keeps text if nothing changed since epochAtRequest was read.
  void put(std::uint64_t epochAtRequest, std::string text) {
    std::lock_guard<std::mutex> l(m_);
    if (running_ || changing_ > 0 || epoch_ != epochAtRequest) return;
    text_ = std::move(text);
    valid_ = true;
  }

 private:
  mutable std::mutex m_;
  std::uint64_t epoch_ = 0;
  bool valid_ = false, running_ = false;
  int changing_ = 0;  // changes being forwarded now
  std::string text_;
};

// Around one forwarded change: no copy is kept while it is under way.
class Changing {
 public:
  explicit Changing(StateCache& c) : c_(c) { c_.beginChange(); }
  ~Changing() { c_.endChange(); }
  Changing(const Changing&) = delete;
  Changing& operator=(const Changing&) = delete;

 private:
  StateCache& c_;
};

}  // namespace ves::servers
