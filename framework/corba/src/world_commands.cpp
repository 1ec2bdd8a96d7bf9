#include "ves/corba/world_commands.h"

#include <functional>
#include <map>

#include "ves/corba/servant_support.h"
#include "ves/open/xml_writer.h"

namespace ves::corba {
namespace {

using Handler = std::function<void(POA_ves::World&, const open::Command&)>;

template <class T>
const T& arg(const open::Command& c, const char* name) {
  const open::DataValue* v = c.find(name);
  if (!v) raise(ErrorCode::badRequest, "command '" + c.name + "' needs data '" + name + "'");
  const T* t = std::get_if<T>(v);
  if (!t) raise(ErrorCode::badRequest, "command '" + c.name + "': data '" + name + "' has the wrong type");
  return *t;
}

const std::map<std::string, Handler>& table() {
  static const std::map<std::string, Handler> t = {
      {"load", [](POA_ves::World& w, const open::Command& c) { w.load(open::toXml(arg<open::Element>(c, "scenario")).c_str(), ""); }},
      {"start", [](POA_ves::World& w, const open::Command&) { w.start(); }},
      {"rate", [](POA_ves::World& w, const open::Command& c) { w.setRate(arg<double>(c, "rate")); }},
      {"pause", [](POA_ves::World& w, const open::Command&) { w.pause(); }},
      {"step",
       [](POA_ves::World& w, const open::Command& c) {
         const std::int64_t n = arg<std::int64_t>(c, "frames");
         if (n < 0 || n > 100000000) raise(ErrorCode::badRequest, "step: frames must be between 0 and 100000000");
         w.step(static_cast<CORBA::ULong>(n));
       }},
      {"reset", [](POA_ves::World& w, const open::Command&) { w.reset(); }},
      {"set",
       [](POA_ves::World& w, const open::Command& c) {
         w.set(arg<std::string>(c, "path").c_str(), arg<std::string>(c, "value").c_str());
       }},
      {"state", [](POA_ves::World&, const open::Command&) {}},
  };
  return t;
}

}  // namespace

std::string knownCommands() {
  std::string s;
  for (const auto& [name, _] : table()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

std::string runCommand(POA_ves::World& world, const open::DocumentReader& reader, const char* commandXml) {
  const open::Command command =
      open::Command::fromElement(reader.readString(commandXml, "command request", "command"));
  auto it = table().find(command.name);
  if (it == table().end())
    raise(ErrorCode::badRequest, "unknown command '" + command.name + "'; known: " + knownCommands());
  it->second(world, command);
  CORBA::String_var state = world.state();
  return std::string(state.in());
}

}  // namespace ves::corba
