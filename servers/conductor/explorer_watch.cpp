#include "explorer_watch.h"

#include <omniORB4/omniORB.h>

namespace ves::servers {
namespace {
constexpr CORBA::ULong kHoldMs = 500;

// omniORB would otherwise retry a failed call, for seconds, on a fresh
// connection: the failure is the very news the watch is for.
CORBA::Boolean noRetry(void*, CORBA::ULong, const CORBA::TRANSIENT&) { return false; }
CORBA::Boolean noRetry(void*, CORBA::ULong, const CORBA::COMM_FAILURE&) { return false; }
}  // namespace

ExplorerWatch::ExplorerWatch(corba::Orb& orb, std::string address, std::function<void()> lost)
    : orb_(orb), address_(std::move(address)), lost_(std::move(lost)) {
  thread_ = std::thread([this] { loop(); });
}

ExplorerWatch::~ExplorerWatch() {
  stop();
  thread_.join();
}

void ExplorerWatch::answered() {
  std::lock_guard<std::mutex> l(m_);
  if (holding_ || wanted_) return;
  wanted_ = true;
  cv_.notify_all();
}

void ExplorerWatch::stop() {
  std::lock_guard<std::mutex> l(m_);
  stop_ = true;
  cv_.notify_all();
}

void ExplorerWatch::loop() {
  for (;;) {
    {
      std::unique_lock<std::mutex> l(m_);
      cv_.wait(l, [&] { return stop_ || wanted_; });
      if (stop_) return;
      wanted_ = false;
      holding_ = true;
    }
    try {
      CORBA::Object_var obj = orb_.resolve(address_);
      ::ves::Explorer_var e = ::ves::Explorer::_unchecked_narrow(obj);
      omniORB::setClientCallTimeout(e.in(), kHoldMs + 5000);
      omniORB::installTransientExceptionHandler(e.in(), nullptr, noRetry);
      omniORB::installCommFailureExceptionHandler(e.in(), nullptr, noRetry);
      // Bounded holds, one after another, so stopping never waits long.
      while (e->hold(kHoldMs)) {
        std::lock_guard<std::mutex> l(m_);
        if (stop_) {
          holding_ = false;
          return;
        }
      }
    } catch (const CORBA::Exception&) {
    }
    {
      std::lock_guard<std::mutex> l(m_);
      holding_ = false;
      if (stop_) return;
    }
    lost_();
  }
}

}  // namespace ves::servers
