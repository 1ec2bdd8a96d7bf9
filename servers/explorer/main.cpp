// ves-explorer: hosts one live World and renders it off-screen, for the
// conductor. Requests become work on the world's thread, between frames.
#include <CLI/CLI.hpp>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <iostream>
#include <random>
#include <unistd.h>

#include "world_host.h"
#include "ves/corba/notifier.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"
#include "../script_folders.h"
#include "../server_options.h"
#include "ves/corba/serve.h"
#include "ves/corba/world_commands.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/loader.h"

namespace ves::servers {
using corba::guarded;

class ExplorerServant final : public POA_ves::Explorer {
 public:
  ExplorerServant(WorldHost& host, corba::Notifier& notifier, const open::DocumentReader& reader, corba::Orb& orb)
      : host_(host), notifier_(notifier), reader_(reader), orb_(orb) {}

  void load(const char* xml, const char* source) override { guarded([&] { host_.load(xml, source); }); }
  void start() override { guarded([&] { host_.start(); }); }
  void setRate(CORBA::Double rate) override { guarded([&] { host_.setRate(rate); }); }
  void pause() override { guarded([&] { host_.pause(); }); }
  CORBA::ULongLong step(CORBA::ULong n) override { return guarded([&] { return host_.step(n); }); }
  void reset() override { guarded([&] { host_.reset(); }); }
  void set(const char* path, const char* value) override { guarded([&] { host_.set(path, value); }); }
  char* state() override {
    return guarded([&] { return CORBA::string_dup(open::toXml(host_.state().toElement()).c_str()); });
  }
  char* save() override {
    return guarded([&] { return CORBA::string_dup(host_.save().c_str()); });
  }
  void restore(const char* xml) override { guarded([&] { host_.restore(xml); }); }
  char* parameters() override {
    return guarded([&] { return CORBA::string_dup(open::toXml(host_.parameters()).c_str()); });
  }
  ::ves::Bytes* frame(const char* camera, CORBA::Long w, CORBA::Long h) override {
    return guarded([&] {
      std::vector<std::uint8_t> png = host_.framePng(camera, w, h);
      auto* bytes = new ::ves::Bytes(static_cast<CORBA::ULong>(png.size()));
      bytes->length(static_cast<CORBA::ULong>(png.size()));
      std::memcpy(bytes->get_buffer(), png.data(), png.size());
      return bytes;
    });
  }
  char* command(const char* xml) override {
    return guarded([&] {
      return CORBA::string_dup(corba::runCommand(*this, reader_, xml).c_str());
    });
  }
  void subscribe(::ves::Listener_ptr client) override { notifier_.subscribe(client); }
  CORBA::Boolean hold(CORBA::ULong ms) override {
    std::unique_lock<std::mutex> l(holdM_);
    return !holdCv_.wait_for(l, std::chrono::milliseconds(std::min<CORBA::ULong>(ms, 60000)), [&] { return closing_; });
  }
  CORBA::ULongLong instance() override { return instance_; }
  void shutdown() override {
    release();
    orb_.shutdown();
  }
  // Lets every held call return, so the ORB can stop.
  void release() {
    {
      std::lock_guard<std::mutex> l(holdM_);
      closing_ = true;
    }
    holdCv_.notify_all();
  }

 private:
  WorldHost& host_;
  corba::Notifier& notifier_;
  const open::DocumentReader& reader_;
  corba::Orb& orb_;
  std::mutex holdM_;
  std::condition_variable holdCv_;
  bool closing_ = false;
  const std::uint64_t instance_ = [] {
    std::random_device r;
    const std::uint64_t v = (static_cast<std::uint64_t>(r()) << 32) ^ r() ^ static_cast<std::uint64_t>(::getpid());
    return v ? v : 1;
  }();
};

}  // namespace ves::servers

int main(int argc, char** argv) {
  using namespace ves;
  CLI::App app{"ves-explorer: one live, rendered World, driven over CORBA"};
  corba::OrbOptions o;
  servers::addServerOptions(app, o, "Explorer", 17401);
  std::vector<std::string> scripts;
  servers::addScriptsOption(app, scripts);
  CLI11_PARSE(app, argc, argv);
  return corba::serve("explorer", o, [&scripts](corba::Orb& orb, const corba::Announce& announce) {
    open::DocumentReader reader(open::defaultSchemaFile());
    plugin::Registry registry;
    plugin::Loader(plugin::Loader::defaultDirectories()).loadAll(registry);
    corba::Notifier notifier;
    servers::WorldHost host(reader, registry, servers::scriptPolicy(scripts), [&notifier](std::string e) { notifier.publish(std::move(e)); });
    servers::ExplorerServant servant(host, notifier, reader, orb);
    orb.activate(&servant, "Explorer");
    announce("Explorer");
    orb.run();
    servant.release();  // stopped by a signal: held calls return too
  });
}
