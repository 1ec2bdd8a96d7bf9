#include "remote.h"

#include <optional>

#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "convert.h"
#include "raise.h"
#include "ves/corba/orb.h"
#include "ves/corba/servant_support.h"
#include "ves/corba/chunked_step.h"
#include "ves/open/output_target.h"
#include "ves/open/document_error.h"
#include "ves/open/document_reader.h"
#include "ves/open/state.h"
#include "ves/open/sweep.h"
#include "ves/open/xml_writer.h"

namespace py = pybind11;

namespace ves::python {
namespace {

// CORBA allows one ORB a process: every connection shares it, and the last
// one to go destroys it.
std::shared_ptr<corba::Orb> sharedOrb() {
  static std::mutex m;
  static std::weak_ptr<corba::Orb> shared;
  std::lock_guard<std::mutex> l(m);
  if (auto o = shared.lock()) return o;
  corba::OrbOptions o;
  o.ephemeral = true;              // the conductor calls back with events
  o.callTimeoutMs = 3'600'000;     // a step of many frames may take long
  auto orb = std::make_shared<corba::Orb>(o);
  shared = orb;
  return orb;
}

py::dict attributes(const open::Element& e) {
  py::dict d;
  for (const auto& [k, v] : e.attributes) d[py::str(k)] = v;
  return d;
}

// Events as the conductor sends them, queued until Python asks.
class EventQueue final : public ::POA_ves::Listener {
 public:
  explicit EventQueue(const open::DocumentReader& reader) : reader_(reader) {}
  void notify(const char* xml) override {
    std::string text(xml);
    {
      std::lock_guard<std::mutex> l(m_);
      queue_.push_back(std::move(text));
    }
    cv_.notify_one();
  }
  // The next event's text; nullopt after timeout seconds (< 0: wait for ever).
  std::optional<std::string> next(double timeout) {
    std::unique_lock<std::mutex> l(m_);
    auto ready = [&] { return !queue_.empty(); };
    if (timeout < 0) cv_.wait(l, ready);
    else if (!cv_.wait_for(l, std::chrono::duration<double>(timeout), ready)) return std::nullopt;
    std::string s = std::move(queue_.front());
    queue_.pop_front();
    return s;
  }
  const open::DocumentReader& reader() const { return reader_; }

 private:
  const open::DocumentReader& reader_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::string> queue_;
};

class Conductor {
 public:
  explicit Conductor(std::string address)
      : address_(std::move(address)), reader_(open::defaultSchemaFile()), orb_(sharedOrb()) {
    call([&] {
      CORBA::Object_var obj = orb_->resolve(address_);
      c_ = ::ves::Conductor::_unchecked_narrow(obj);
      CORBA::String_var s = c_->state();  // fails now, not at the first verb, if nobody answers
      (void)s;
    });
  }
  ~Conductor() {
    if (!events_) return;
    try {
      orb_->deactivate(eventsKey_);
    } catch (...) {  // the ORB is going down anyway
    }
  }

  void load(const std::string& file) {
    reader_.readFile(file, "scenario");  // file:line:col for local mistakes, as ves ctl load
    const std::string text = open::readTextFile(file);
    call([&] { c_->load(text.c_str(), std::filesystem::absolute(file).lexically_normal().c_str()); });
  }
  void start(std::optional<double> rate) {
    call([&] {
      if (rate) c_->setRate(*rate);
      c_->start();
    });
  }
  void setRate(double rate) { call([&] { c_->setRate(rate); }); }
  void pause() { call([&] { c_->pause(); }); }
  std::uint64_t step(std::uint32_t frames) {
    std::uint64_t f = 0;
    call([&] { f = corba::stepInChunks(c_, frames).frame; });
    return f;
  }
  void reset() { call([&] { c_->reset(); }); }
  void set(const std::string& path, const py::handle& value) {
    const std::string v = valueText(value);
    call([&] { c_->set(path.c_str(), v.c_str()); });
  }
  py::dict state() { return stateDict(stateNow()); }
  // A checkpoint of the world now, written to path (whole or not at all).
  void save(const std::string& path) {
    std::string xml;
    call([&] {
      CORBA::String_var s = c_->save();
      xml = s.in();
    });
    try {
      open::OutputTarget out("save", path, open::isCheckpointDocument());
      open::writeWhole(out, xml);
    } catch (const open::DocumentError& e) {
      raiseError(1, e.what());
    }
  }
  // Loads a checkpoint file: its scenario, at its frame, paused.
  void restore(const std::string& path) {
    reader_.readFile(path, "checkpoint");  // file:line:col for local mistakes, as load
    const std::string text = open::readTextFile(path);
    call([&] { c_->restore(text.c_str()); });
  }
  // What set() accepts: one dict per parameter (path, owner, type, value,
  // default, unit, min, max, choices, doc), the limits as numbers.
  py::list parameters() {
    std::string xml;
    call([&] {
      CORBA::String_var s = c_->parameters();
      xml = s.in();
    });
    py::list out;
    for (const open::Element& e : reader_.readString(xml, "parameters", "parameters").children) {
      py::dict d = attributes(e);
      for (const char* limit : {"min", "max"})
        if (const std::string* v = e.attribute(limit)) d[limit] = std::stod(*v);
      if (const std::string* v = e.attribute("choices")) d["choices"] = py::str(*v).attr("split")();
      d["doc"] = e.text;
      out.append(d);
    }
    return out;
  }
  py::bytes frame(const std::string& camera, std::pair<int, int> size) {
    std::string png;
    call([&] {
      ::ves::Bytes_var b = c_->frame(camera.c_str(), size.first, size.second);
      png.assign(reinterpret_cast<const char*>(b->get_buffer()), b->length());
    });
    return py::bytes(png);
  }
  // Waits until the run completes; its frame. Raises ves.Error after timeout seconds.
  std::uint64_t waitComplete(double timeout) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (true) {
      const open::State s = stateNow();
      if (s.completed) return s.frame;
      if (std::chrono::steady_clock::now() > deadline)
        raiseError(3, "not completed after " + std::to_string(timeout) + " s (frame " + std::to_string(s.frame) +
                          (s.metrics.empty() ? "" : ", " + open::metricsText(s.metrics)) + ")");
      py::gil_scoped_release free;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling the world's state, as ves ctl does
    }
  }
  std::string submit(const std::string& file) {
    open::Element doc = open::Sweep::resolve(reader_, file);
    if (const std::string* db = doc.attribute("database"))
      doc.setAttribute("database", std::filesystem::absolute(std::filesystem::path(file).parent_path() / *db).string());
    const std::string text = open::toXml(doc);
    std::string id;
    call([&] {
      CORBA::String_var s = c_->submit(text.c_str());
      id = s.in();
    });
    return id;
  }
  py::list jobs() {
    std::string xml;
    call([&] {
      CORBA::String_var s = c_->jobs();
      xml = s.in();
    });
    py::list out;
    for (const open::Element& e : reader_.readString(xml, "jobs", "jobs").children) out.append(attributes(e));
    return out;
  }
  // One event (a dict: kind, frame, ...), or None after timeout seconds. The
  // first call subscribes; events from then on are kept until read.
  py::object nextEvent(std::optional<double> timeout) {
    if (!events_) subscribe();
    std::optional<std::string> xml;
    {
      py::gil_scoped_release free;
      xml = events_->next(timeout ? *timeout : -1);
    }
    if (!xml) return py::none();
    return attributes(reader_.readString(*xml, "event", "event"));
  }
  void shutdown() { call([&] { c_->shutdown(); }); }
  const std::string& address() const { return address_; }

 private:
  template <class F>
  void call(F&& f) {
    try {
      py::gil_scoped_release free;
      f();
    } catch (const ::ves::Error& e) {
      raiseError(e.code, e.message.in(), e.line, e.column);
    } catch (const CORBA::SystemException& e) {
      raiseError(4, "no conductor answering at " + address_ + " (" + e._name() + ")");
    }
  }
  open::State stateNow() {
    std::string xml;
    call([&] {
      CORBA::String_var s = c_->state();
      xml = s.in();
    });
    return open::State::fromElement(reader_.readString(xml, "state", "state"));
  }
  void subscribe() {
    events_ = std::make_unique<EventQueue>(reader_);
    eventsKey_ = "PythonEvents" + std::to_string(reinterpret_cast<std::uintptr_t>(this));
    orb_->activate(events_.get(), eventsKey_);
    call([&] {
      CORBA::Object_var self = orb_->reference(eventsKey_);
      ::ves::Listener_var me = ::ves::Listener::_narrow(self);
      c_->subscribe(me);
    });
  }

  std::string address_;
  open::DocumentReader reader_;
  std::shared_ptr<corba::Orb> orb_;
  ::ves::Conductor_var c_;
  std::unique_ptr<EventQueue> events_;
  std::string eventsKey_;
};

struct EventIterator {
  Conductor* conductor;
  py::object keep;  // the Conductor stays alive while its iterator does
};

}  // namespace

void addRemote(py::module_& m, const py::object&) {
  py::class_<EventIterator>(m, "EventIterator")
      .def("__iter__", [](EventIterator& it) -> EventIterator& { return it; })
      .def("__next__", [](EventIterator& it) { return it.conductor->nextEvent(std::nullopt); });
  py::class_<Conductor>(m, "Conductor", "A session's conductor, driven with ves ctl's verbs.")
      .def("load", &Conductor::load, py::arg("scenario"), "load a scenario file (checked here first, then by the session)")
      .def("start", &Conductor::start, py::arg("rate") = py::none(),
           "run frames continuously; rate: real time x rate (0: as fast as it can), kept for later starts")
      .def("rate", &Conductor::setRate, py::arg("rate"), "the pace of the running world: real time x rate (0: unlimited)")
      .def("pause", &Conductor::pause)
      .def("step", &Conductor::step, py::arg("frames") = 1, "advance exactly N frames (fewer if it completes); the frame reached")
      .def("reset", &Conductor::reset)
      .def("set", &Conductor::set, py::arg("path"), py::arg("value"), "change one parameter (a --set path) and reset")
      .def("state", &Conductor::state, "the <state> document's values")
      .def("save", &Conductor::save, py::arg("path"), "write a checkpoint of the world now to path")
      .def("restore", &Conductor::restore, py::arg("path"), "load a checkpoint: its scenario, at its frame, paused")
      .def("parameters", &Conductor::parameters, "what set() accepts: path, type, value and limits of each parameter")
      .def("frame", &Conductor::frame, py::arg("camera") = "top", py::arg("size") = std::pair<int, int>{640, 480},
           "a PNG of the world now, as bytes")
      .def("wait_complete", &Conductor::waitComplete, py::arg("timeout") = 600.0, "wait for completion; its frame")
      .def("submit", &Conductor::submit, py::arg("sweep"), "submit a sweep file to the session's engine; its id")
      .def("jobs", &Conductor::jobs, "the engine's sweeps, one dict each")
      .def("next_event", &Conductor::nextEvent, py::arg("timeout") = py::none(),
           "the next event as a dict (kind, frame, ...), or None after timeout seconds")
      .def("events", [](py::object self) { return EventIterator{&self.cast<Conductor&>(), self}; },
           "an iterator over events (dicts), waiting for each: for e in c.events(): ...")
      .def("shutdown", &Conductor::shutdown, "stop the session's servers")
      .def_property_readonly("address", &Conductor::address);
  m.def("connect", [](const std::string& address) { return std::make_unique<Conductor>(address); },
        py::arg("address") = "corbaloc::127.0.0.1:17400/Conductor", "connect to a session's conductor");
}

}  // namespace ves::python
