#include "ves/corba/orb.h"

#include <omniORB4/Naming.hh>

#include <omniORB4/omniURI.h>

#include <stdexcept>
#include <vector>

namespace ves::corba {

Orb::Orb(const OrbOptions& options) : options_(options) {
  std::vector<std::string> args = {"ves"};
  const bool serving = options.port > 0 || options.ephemeral;
  if (serving) {
    args.push_back("-ORBendPoint");
    args.push_back("giop:tcp:" + options.listen + ":" + (options.port > 0 ? std::to_string(options.port) : ""));
  }
  args.push_back("-ORBclientCallTimeOutPeriod");
  args.push_back(std::to_string(options.callTimeoutMs));
  // A dead peer should fail fast, not hang a client.
  args.push_back("-ORBclientConnectTimeOutPeriod");
  args.push_back("2000");
  // Above VES's own 8 MiB document limit, so an oversize document gets VES's
  // clear refusal rather than a marshalling error.
  args.push_back("-ORBgiopMaxMsgSize");
  args.push_back("33554432");
  // One dispatch thread per connection: requests from one client, oneway events
  // included, are handled in the order they were sent. Concurrent clients still
  // run concurrently, each on its own connection.
  args.push_back("-ORBmaxServerThreadPerConnection");
  args.push_back("1");
  // Concurrent callers in one client get a connection each (the default is 5),
  // so one does not queue behind another's slow call.
  args.push_back("-ORBmaxGIOPConnectionPerServer");
  args.push_back("32");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  orb_ = CORBA::ORB_init(argc, argv.data());
  if (serving) {
    CORBA::Object_var obj = orb_->resolve_initial_references("omniINSPOA");
    poa_ = PortableServer::POA::_narrow(obj);
    poa_->the_POAManager()->activate();
  }
}

Orb::~Orb() {
  try {
    orb_->destroy();
  } catch (...) {
  }
}

void Orb::activate(PortableServer::Servant servant, const std::string& key) {
  if (CORBA::is_nil(poa_)) throw std::logic_error("this ORB has no endpoint; give it a port");
  PortableServer::ObjectId_var id = PortableServer::string_to_ObjectId(key.c_str());
  poa_->activate_object_with_id(id, servant);
}

void Orb::deactivate(const std::string& key) {
  if (CORBA::is_nil(poa_)) return;
  PortableServer::ObjectId_var id = PortableServer::string_to_ObjectId(key.c_str());
  poa_->deactivate_object(id);
}

namespace {

// "corbaname::HOST:PORT[#...]" -> "HOST:PORT"
std::string namingHostPort(const std::string& url) {
  std::string s = url;
  const std::string prefix = "corbaname::";
  if (s.rfind(prefix, 0) == 0) s = s.substr(prefix.size());
  if (auto hash = s.find('#'); hash != std::string::npos) s = s.substr(0, hash);
  return s;
}

}  // namespace

void Orb::bindName(const std::string& key) const {
  try {
    CORBA::Object_var obj =
        orb_->string_to_object(("corbaloc::" + namingHostPort(options_.naming) + "/NameService").c_str());
    CosNaming::NamingContext_var ctx = CosNaming::NamingContext::_narrow(obj);
    if (CORBA::is_nil(ctx)) throw std::runtime_error(options_.naming + " is not a naming service");
    CosNaming::Name name;
    name.length(1);
    name[0].id = key.c_str();
    name[0].kind = "";
    CORBA::Object_var ref = reference(key);
    ctx->rebind(name, ref);
  } catch (const CORBA::SystemException& e) {
    throw std::runtime_error("cannot register " + key + " with the naming service at " + options_.naming + " (" +
                             e._name() + ")");
  }
}

std::string Orb::address(const std::string& key) const {
  if (!options_.naming.empty()) return "corbaname::" + namingHostPort(options_.naming) + "#" + key;
  // A port the system picked is only known to the reference itself.
  if (options_.port == 0) {
    CORBA::Object_var ref = reference(key);
    CORBA::String_var ior = orb_->object_to_string(ref);
    return ior.in();
  }
  return "corbaloc::" + options_.listen + ":" + std::to_string(options_.port) + "/" + key;
}

CORBA::Object_ptr Orb::reference(const std::string& key) const {
  PortableServer::ObjectId_var id = PortableServer::string_to_ObjectId(key.c_str());
  return poa_->id_to_reference(id);
}

CORBA::Object_ptr Orb::resolve(const std::string& reference) const { return orb_->string_to_object(reference.c_str()); }

void Orb::run() { orb_->run(); }

// Called from requests, signal waiters and watchers, perhaps more than once or
// as the ORB goes down: the second call is a no-op, never BAD_INV_ORDER.
void Orb::shutdown() {
  if (shutdownAsked_.exchange(true)) return;
  try {
    orb_->shutdown(false);
  } catch (const CORBA::BAD_INV_ORDER&) {
  }
}

}  // namespace ves::corba
