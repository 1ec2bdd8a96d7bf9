#pragma once
// The ORB bootstrap every VES server and client shares: one ORB per process,
// an endpoint on a fixed address and port, objects under fixed keys in the
// omniINSPOA so they are reachable as corbaloc::HOST:PORT/KEY without a
// naming service. CORBA headers stay in framework/corba and servers/.
#include <omniORB4/CORBA.h>

#include <atomic>
#include <string>

namespace ves::corba {

struct OrbOptions {
  std::string listen = "127.0.0.1";  // address to listen on (servers only)
  int port = 0;                      // 0: client only, no endpoint...
  bool ephemeral = false;            // ...unless set: serve on a port the system picks (callbacks)
  unsigned callTimeoutMs = 10000;    // client calls give up after this long
  // corbaname::HOST:PORT of an omniNames: servers also bind their objects there,
  // by key, and announce corbaname::HOST:PORT#KEY instead of a corbaloc.
  std::string naming;
};

class Orb {
 public:
  explicit Orb(const OrbOptions& options);
  ~Orb();
  Orb(const Orb&) = delete;
  Orb& operator=(const Orb&) = delete;

  CORBA::ORB_ptr orb() const { return orb_.in(); }
  // Makes servant reachable at corbaloc::listen:port/key.
  void activate(PortableServer::Servant servant, const std::string& key);
  // Undoes activate(): the servant gets no more calls and may be deleted.
  void deactivate(const std::string& key);
  // corbaloc::listen:port/key, corbaname::HOST:PORT#key with a naming service,
  // or a stringified IOR when the port was picked by the system.
  std::string address(const std::string& key) const;
  // Binds the object activated under key in the naming service, by its key.
  void bindName(const std::string& key) const;
  // A reference to the object activated under key (for callbacks: pass it on).
  CORBA::Object_ptr reference(const std::string& key) const;
  // Resolve "corbaloc::host:port/key" (or any stringified reference).
  CORBA::Object_ptr resolve(const std::string& reference) const;
  void run();       // serve until shutdown()
  void shutdown();  // from any thread, including inside a request

 private:
  OrbOptions options_;
  CORBA::ORB_var orb_;
  PortableServer::POA_var poa_;
  std::atomic<bool> shutdownAsked_{false};
};

}  // namespace ves::corba
