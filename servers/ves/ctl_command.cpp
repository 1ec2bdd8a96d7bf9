// ves ctl: talks to a session's conductor.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli_checks.h"
#include "commands.h"
#include "own_outputs.h"
#include "ves/corba/chunked_step.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"
#include "ves/open/document_error.h"
#include "ves/open/value_text.h"
#include "ves/open/state.h"
#include "ves/open/document_reader.h"
#include "ves/open/sweep.h"
#include "ves/open/xml_writer.h"

namespace ves::cli {
namespace {

std::string defaultConductor() {
  const char* env = std::getenv("VES_CONDUCTOR");
  return env && *env ? env : "corbaloc::127.0.0.1:17400/Conductor";
}

struct CtlArgs {
  std::string conductor = defaultConductor();
  std::string file, path, value, camera = "top", size = "640x480", until, rate;
  unsigned long frames = 1;
  double timeout = 600;
  bool noCheck = false, overwrite = false;
};

// "unlimited" (or 0) is as fast as the world goes; else real time x RATE.
double parseRate(const std::string& text) {
  if (text == "unlimited") return 0;
  const auto v = open::toDouble(text);
  if (!v || *v < 0 || *v > 1e6 || (*v > 0 && *v < 1e-3))
    throw open::DocumentError("rate " + text, "expected 0 or 'unlimited' (as fast as it can), or a number from 0.001 to 1000000 (1: real time)");
  return *v;
}

// Prints each event as one line: KIND FRAME [name=value ...].
class EventPrinter final : public POA_ves::Listener {
 public:
  EventPrinter(const open::DocumentReader& reader, std::string until, std::function<void()> done)
      : reader_(reader), until_(std::move(until)), done_(std::move(done)) {}
  void notify(const char* xml) override {
    try {
      open::Element e = reader_.readString(xml, "event");
      std::string line = e.attributeOr("kind", "?") + " " + e.attributeOr("frame", "?");
      for (const auto& [k, v] : e.attributes)
        if (k != "kind" && k != "frame") line += " " + k + "=" + v;
      std::cout << line << std::endl;
      if (!until_.empty() && e.attributeOr("kind", "") == until_) done_();
    } catch (const std::exception& x) {
      std::cerr << "ves: bad event: " << x.what() << "\n";
    }
  }

 private:
  const open::DocumentReader& reader_;
  std::string until_;
  std::function<void()> done_;
};

// Runs one call against the conductor; maps failures to a line and an exit code.
int withConductor(const CtlArgs& a, const std::function<int(::ves::Conductor_ptr)>& f) {
  corba::OrbOptions o;
  o.callTimeoutMs = static_cast<unsigned>(std::max(1.0, a.timeout) * 1000) + 5000;
  corba::Orb orb(o);
  try {
    CORBA::Object_var obj = orb.resolve(a.conductor);
    ::ves::Conductor_var c = ::ves::Conductor::_unchecked_narrow(obj);
    return f(c.in());
  } catch (const ::ves::Error& e) {
    std::cerr << "ves: " << e.message.in() << "\n";
    const auto code = static_cast<corba::ErrorCode>(e.code);
    return code == corba::ErrorCode::badDocument || code == corba::ErrorCode::badRequest ? kBadInput : kFailure;
  } catch (const CORBA::SystemException& e) {
    std::cerr << "ves: no conductor answering at " << a.conductor << " (" << corba::describe(e) << ")\n";
    return kFailure;
  }
}

}  // namespace

void addCtlCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto a = std::make_shared<CtlArgs>();
  auto* cmd = app.add_subcommand("ctl", "Drive a running session through its conductor");
  cmd->add_option("--conductor", a->conductor, "conductor address (default $VES_CONDUCTOR or corbaloc::127.0.0.1:17400/Conductor)");
  cmd->require_subcommand(1);
  auto run = [&result, a](std::function<int(::ves::Conductor_ptr)> f) {
    return [&result, a, f] { result = guarded([&] { return withConductor(*a, f); }); };
  };
  auto* load = cmd->add_subcommand("load", "load a scenario document");
  load->add_option("file", a->file)->required();
  load->add_flag("--no-check", a->noCheck, "send the file unchecked (the server still validates it)");
  load->callback([&ctx, &result, a, run] {
    result = guarded([&] {
      if (!a->noCheck) ctx.reader().readFile(a->file, "scenario");  // file:line:col for local mistakes
      const std::string text = open::readTextFile(a->file);
      const std::string source = std::filesystem::absolute(a->file).lexically_normal().string();
      return withConductor(*a, [&](::ves::Conductor_ptr c) { c->load(text.c_str(), source.c_str()); return kOk; });
    });
  });
  auto* start = cmd->add_subcommand("start", "run frames continuously (at the session's pace; --rate sets it first)");
  start->add_option("--rate", a->rate, "real time x RATE, or 'unlimited' (as fast as it can)");
  start->callback(run([a](auto c) {
    if (!a->rate.empty()) c->setRate(parseRate(a->rate));
    c->start();
    return kOk;
  }));
  auto* rate = cmd->add_subcommand("rate", "the pace of the running world: real time x RATE, or 'unlimited'");
  rate->add_option("rate", a->rate, "e.g. 1 (real time), 0.5, 10, unlimited")->required();
  rate->callback(run([a](auto c) {
    c->setRate(parseRate(a->rate));
    return kOk;
  }));
  cmd->add_subcommand("pause", "stop running")->callback(run([](auto c) { c->pause(); return kOk; }));
  auto* step = cmd->add_subcommand("step", "advance exactly N frames");
  step->add_option("frames", a->frames)->required()->check(wholeBetween(0, 4294967295LL));
  step->callback(run([a](auto c) {
    const corba::StepOutcome o = corba::stepInChunks(c, a->frames);
    std::cout << "frame " << o.frame << "\n";
    if (!o.cut) return kOk;
    CORBA::String_var s = c->state();
    const bool ended = std::string(s.in()).find(" completed=\"true\"") != std::string::npos;
    std::cerr << "ves: the step stopped at frame " << o.frame
              << (ended ? ": the run has ended" : ": another client paused, reset or replaced the world") << "\n";
    return kFailure;
  }));
  cmd->add_subcommand("reset", "back to frame 0 of the loaded scenario")->callback(run([](auto c) { c->reset(); return kOk; }));
  auto* set = cmd->add_subcommand("set", "change one parameter (a --set path) and reset");
  set->add_option("path", a->path)->required();
  set->add_option("value", a->value)->required();
  set->callback(run([a](auto c) { c->set(a->path.c_str(), a->value.c_str()); return kOk; }));
  cmd->add_subcommand("state", "print the <state> document")->callback(run([](auto c) {
    CORBA::String_var s = c->state();
    std::cout << s.in();
    return kOk;
  }));
  auto* save = cmd->add_subcommand("save", "write a checkpoint of the world now");
  save->add_option("file", a->file)->required();
  save->add_flag("--overwrite", a->overwrite, "replace a file VES did not write");
  save->callback([&result, a] {
    result = guarded([&] {
      open::OutputStream out("save", a->file, open::isCheckpointDocument(), {a->overwrite, false});
      return withConductor(*a, [&](::ves::Conductor_ptr c) {
        CORBA::String_var s = c->save();
        out.stream() << s.in();
        out.commit();
        return kOk;
      });
    });
  });
  auto* restore = cmd->add_subcommand("restore", "load a checkpoint: its scenario, at its frame, paused");
  restore->add_option("file", a->file)->required();
  restore->callback([&ctx, &result, a] {
    result = guarded([&] {
      ctx.reader().readFile(a->file, "checkpoint");  // file:line:col for local mistakes, as load
      const std::string text = open::readTextFile(a->file);
      return withConductor(*a, [&](::ves::Conductor_ptr c) {
        c->restore(text.c_str());
        return kOk;
      });
    });
  });
  cmd->add_subcommand("parameters", "print what set accepts: the <parameters> document")->callback(run([](auto c) {
    CORBA::String_var s = c->parameters();
    std::cout << s.in();
    return kOk;
  }));
  auto* frame = cmd->add_subcommand("frame", "write a PNG of the world now");
  frame->add_option("out", a->file)->required();
  frame->add_option("--camera", a->camera, "top | perspective | follow[:N]");
  frame->add_option("--size", a->size, "WxH");
  frame->add_flag("--overwrite", a->overwrite, "replace a file VES did not write");
  frame->callback([&result, a] {
    result = guarded([&] {
      int w = 0, h = 0;
      char x = 0;
      std::stringstream ss(a->size);
      if (!(ss >> w >> x >> h) || x != 'x' || !ss.eof())
        throw open::DocumentError("--size " + a->size, "expected WxH, e.g. 640x480");
      open::OutputTarget out("frame", a->file, ownPng(), {a->overwrite, false});  // before asking the explorer to render
      // The explorer sends PNG bytes; another extension would name them wrongly.
      if (std::filesystem::path(a->file).extension() != ".png" && std::filesystem::path(a->file).extension() != ".PNG")
        throw open::DocumentError("frame " + a->file, "a session's pictures are PNG: name a .png file");
      return withConductor(*a, [&](::ves::Conductor_ptr c) {
        ::ves::Bytes_var png = c->frame(a->camera.c_str(), w, h);
        open::writeWhole(out, {reinterpret_cast<const char*>(png->get_buffer()), png->length()});
        return kOk;
      });
    });
  });
  auto* wait = cmd->add_subcommand("wait-complete", "wait until the run completes");
  wait->add_option("--timeout", a->timeout, "seconds")->check(realAtLeast(0));
  wait->callback(run([a](auto c) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(a->timeout);
    while (true) {
      CORBA::String_var s = c->state();
      static open::DocumentReader reader(open::defaultSchemaFile());
      open::State st = open::State::fromElement(reader.readString(s.in(), "state", "state"));
      if (st.completed) {
        std::cout << "completed at frame " << st.frame << "\n";
        return kOk;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        std::cerr << "ves: not completed after " << a->timeout << " s (frame " << st.frame
                  << (st.metrics.empty() ? "" : ", " + open::metricsText(st.metrics)) << ")\n";
        return kFailure;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling the world's state, not standing in for it
    }
  }));
  auto* raw = cmd->add_subcommand("raw", "send a <command> document as is; prints the answer");
  raw->add_option("file", a->file)->required();
  raw->callback([&result, a] {
    result = guarded([&] {
      const std::string text = open::readTextFile(a->file);
      return withConductor(*a, [&](::ves::Conductor_ptr c) {
        CORBA::String_var s = c->command(text.c_str());
        std::cout << s.in();
        return kOk;
      });
    });
  });
  auto* watch = cmd->add_subcommand("watch", "print the session's events, one a line");
  watch->add_option("--until", a->until, "stop after an event of this kind (e.g. completed)");
  watch->callback([&ctx, &result, a] {
    result = guarded([&] {
      corba::OrbOptions o;
      o.ephemeral = true;  // the conductor calls us back
      corba::Orb orb(o);
      EventPrinter printer(ctx.reader(), a->until, [&orb] { orb.shutdown(); });
      orb.activate(&printer, "Watcher");
      try {
        CORBA::Object_var obj = orb.resolve(a->conductor);
        ::ves::Conductor_var c = ::ves::Conductor::_unchecked_narrow(obj);
        CORBA::Object_var self = orb.reference("Watcher");
        ::ves::Listener_var me = ::ves::Listener::_narrow(self);
        c->subscribe(me);
      } catch (const CORBA::SystemException& e) {
        std::cerr << "ves: no conductor answering at " << a->conductor << " (" << corba::describe(e) << ")\n";
        return kFailure;
      }
      std::cout << "watching" << std::endl;
      orb.run();
      return kOk;
    });
  });
  auto* submit = cmd->add_subcommand("submit", "submit a sweep to the session's engine; prints its id");
  submit->add_option("file", a->file)->required();
  submit->callback([&ctx, &result, a] {
    result = guarded([&] {
      open::Element doc = open::Sweep::resolve(ctx.reader(), a->file);
      if (const std::string* db = doc.attribute("database"))
        doc.setAttribute("database", std::filesystem::absolute(*db).string());
      const std::string text = open::toXml(doc);
      return withConductor(*a, [&](::ves::Conductor_ptr c) {
        CORBA::String_var id = c->submit(text.c_str());
        std::cout << id.in() << "\n";
        return kOk;
      });
    });
  });
  cmd->add_subcommand("jobs", "print the engine's <jobs> document")->callback(run([](auto c) {
    CORBA::String_var s = c->jobs();
    std::cout << s.in();
    return kOk;
  }));
  cmd->add_subcommand("shutdown", "stop the session's servers")->callback(run([](auto c) { c->shutdown(); return kOk; }));
}

}  // namespace ves::cli
