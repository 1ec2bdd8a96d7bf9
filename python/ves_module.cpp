// The `ves` Python module (pybind11): a VES world in the interpreter's own
// process. Scenarios load and validate exactly as for `ves run` (same reader,
// same plugins, same seeds), so a Simulation stepped to its end gives the
// frames and placements `ves run` gives.
#include <cmath>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <dlfcn.h>

#include <memory>
#include <optional>

#include "convert.h"
#include "raise.h"
#include "remote.h"
#include "ves/open/document_error.h"
#include "ves/open/document_reader.h"
#include "ves/open/scenario_loader.h"
#include "ves/plugin/loader.h"
#include "ves/plugin/registry.h"
#include "ves/plugin/simulation.h"
#include "ves/render/renderer.h"

namespace py = pybind11;

namespace ves::python {

std::string valueText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return std::to_string(v.cast<long long>());
  if (py::isinstance<py::float_>(v)) return py::str(py::repr(v)).cast<std::string>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  throw py::type_error("values must be str, int, float or bool");
}

// A state as Python sees it: its groups, its measures by name (also at the
// top level, state["blocks_placed"], where no other key has the name) and
// each agent with its own values of the agent measures.
py::dict stateDict(const open::State& s) {
  // A count reads as one (24, not 24.0); no value is None.
  auto value = [](const std::optional<double>& v) -> py::object {
    if (!v) return py::none();
    if (std::floor(*v) == *v && std::fabs(*v) < 9e15) return py::int_(static_cast<long long>(*v));
    return py::float_(*v);
  };
  py::dict metrics;
  for (const open::MetricResult& m : s.metrics) metrics[py::str(m.name)] = value(m.value);
  py::list groups;
  for (const open::GroupResult& g : s.groups) groups.append(py::dict(py::arg("name") = g.name, py::arg("agents") = g.agents));
  py::list agents;
  for (const open::AgentState& a : s.agents) {
    py::dict d(py::arg("index") = a.index, py::arg("group") = a.group, py::arg("x") = a.x, py::arg("y") = a.y,
               py::arg("mode") = a.mode);
    for (const open::MetricResult& m : s.metrics)
      if (static_cast<std::size_t>(a.index) < m.agents.size() && !d.contains(m.name)) d[py::str(m.name)] = value(m.agents[static_cast<std::size_t>(a.index)]);
    agents.append(d);
  }
  py::dict out(py::arg("scenario") = s.scenario, py::arg("frame") = s.frame, py::arg("running") = s.running,
               py::arg("completed") = s.completed, py::arg("progress") = s.progress, py::arg("groups") = groups, py::arg("metrics") = metrics,
               py::arg("agents") = agents);
  for (const open::MetricResult& m : s.metrics)
    if (!out.contains(m.name)) out[py::str(m.name)] = value(m.value);
  return out;
}

namespace {

class PySimulation {
 public:
  PySimulation(const std::string& scenario, std::optional<std::uint64_t> seed, const py::dict& set,
               std::optional<int> threads)
      : reader_(std::make_unique<open::DocumentReader>(open::defaultSchemaFile())),
        registry_(std::make_unique<plugin::Registry>()) {
    plugin::Loader(plugin::Loader::defaultDirectories()).loadAll(*registry_);
    std::vector<std::string> sets;
    for (const auto& [k, v] : set) sets.push_back(py::str(k).cast<std::string>() + "=" + valueText(v));
    if (seed) sets.push_back("run.seed=" + std::to_string(*seed));
    if (threads) sets.push_back("run.threads=" + std::to_string(*threads));
    open::Scenario s = open::loadScenario(*reader_, scenario, sets);
    sim_ = std::make_unique<plugin::Simulation>(s, *registry_);
  }

  // Up to `frames` frames; stops early at completion or at the frame limit,
  // as `ves run` does. Returns the frames run.
  std::uint64_t step(std::uint64_t frames) {
    if (!stopped_.empty()) raiseError(1, stopped_ + " (make a new Simulation to go on)");
    std::uint64_t n = 0;
    try {
      py::gil_scoped_release free;  // a long step does not hold up other Python threads
      while (n < frames && !done()) sim_->step(), ++n;
    } catch (const std::exception& e) {
      // A frame that failed (a controller's script raised) stops this world.
      stopped_ = e.what();
      raiseError(1, stopped_);
    }
    return n;
  }

  bool run() {
    step(framesMax() - std::min(framesMax(), sim_->frame()));
    return sim_->completed();
  }

  std::uint64_t frame() const { return sim_->frame(); }
  bool completed() const { return sim_->completed(); }
  std::uint64_t framesMax() const { return sim_->scenario().run.framesMax; }
  bool done() const { return sim_->completed() || sim_->frame() >= framesMax(); }

  // frame, agent, block, cell_x, cell_y of every attach so far (--placements).
  py::array_t<std::int64_t> placements() const {
    std::vector<std::int64_t> flat;
    for (const core::Event& e : sim_->world().log().events())
      if (e.kind == "attach") flat.insert(flat.end(), {static_cast<std::int64_t>(e.frame), e.agent, static_cast<std::int64_t>(e.entity), e.cellX, e.cellY});
    py::array_t<std::int64_t> out({static_cast<py::ssize_t>(flat.size() / 5), py::ssize_t{5}});
    std::copy(flat.begin(), flat.end(), out.mutable_data());
    return out;
  }

  // x, y, heading (rad) of every agent.
  py::array_t<double> poses() const {
    const auto agents = sim_->agents();
    py::array_t<double> out({static_cast<py::ssize_t>(agents.size()), py::ssize_t{3}});
    double* d = out.mutable_data();
    for (const plugin::Agent& a : agents) {
      const core::Vec2 p = a.position(sim_->world());
      *d++ = p.x, *d++ = p.y, *d++ = a.heading(sim_->world());
    }
    return out;
  }

  std::vector<std::string> modes() const {
    std::vector<std::string> out;
    for (const plugin::Agent& a : sim_->agents()) out.push_back(a.mode);
    return out;
  }

  // The values of the <state> document `ves ctl state` returns.
  py::dict state() const { return stateDict(sim_->state()); }

  // An off-screen picture of the world now (OSMesa), H x W x 3 uint8, top row
  // first: the image `ves run --snapshot` writes at this frame.
  py::array_t<std::uint8_t> render(const std::string& camera, std::pair<int, int> size, const std::string& overlays) {
    const auto [w, h] = size;
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
      raiseError(2, "size: expected (width, height) between (16, 16) and (8192, 8192), got (" + std::to_string(w) + ", " +
                        std::to_string(h) + ")");
    render::RenderOptions o;
    try {
      o.camera = render::CameraSpec::parse(camera);
      o.parseOverlays(overlays);
    } catch (const std::invalid_argument& e) {
      raiseError(2, std::string("camera/overlays: ") + e.what());
    }
    if (o.camera.kind == render::CameraSpec::Kind::follow && o.camera.agent >= static_cast<int>(sim_->agents().size()))
      raiseError(2, "camera " + camera + ": there are only " + std::to_string(sim_->agents().size()) + " agents");
    o.width = w;
    o.height = h;
    const std::string key = camera + "|" + std::to_string(w) + "x" + std::to_string(h) + "|" + overlays;
    if (!renderer_ || key != rendererKey_) renderer_ = std::make_unique<render::Renderer>(o), rendererKey_ = key;
    const render::Image* img = nullptr;
    {
      py::gil_scoped_release free;
      img = &renderer_->render(*sim_);
    }
    py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(img->height), static_cast<py::ssize_t>(img->width), py::ssize_t{3}});
    std::uint8_t* d = out.mutable_data();
    for (int y = img->height - 1; y >= 0; --y)
      for (int x = 0; x < img->width; ++x) {
        const std::uint8_t* p = img->pixel(x, y);
        *d++ = p[0], *d++ = p[1], *d++ = p[2];
      }
    return out;
  }

  std::size_t agentCount() const { return sim_->agents().size(); }
  std::string scenarioName() const { return sim_->scenario().name; }

 private:
  // The registry holds the plugins' code: it must outlive the simulation.
  std::unique_ptr<open::DocumentReader> reader_;
  std::unique_ptr<plugin::Registry> registry_;
  std::string stopped_;  // why a frame failed; the world steps no further
  std::unique_ptr<plugin::Simulation> sim_;
  std::unique_ptr<render::Renderer> renderer_;  // kept while the look stays the same
  std::string rendererKey_;
};

}  // namespace
}  // namespace ves::python

PYBIND11_MODULE(ves, m) {
  using ves::python::PySimulation;
  // Python loads extension modules with their libraries in a local scope, but
  // OSG looks GL entry points up in the global one: put libOSMesa there, or
  // pictures come out black.
  dlopen(VES_OSMESA_LIBRARY_PATH, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);
  m.doc() = "VES in Python: load a scenario, step it, read its agents and placements as NumPy arrays.";
  // Its arrays are NumPy's: a Python without NumPy (a pyenv one first on PATH)
  // is told so at import, in one line, not at the first array it reads.
  try {
    py::module_::import("numpy");
  } catch (py::error_already_set&) {
    const std::string python = py::str(py::module_::import("sys").attr("executable"));
    throw py::import_error("ves: this Python (" + python +
                           ") has no NumPy, which the ves module's arrays need: run the Python VES was built with "
                           "(/usr/bin/python3, with Debian's python3-numpy) or install numpy into this one");
  }
  // Bad scenarios, paths and values, and a session's refusals: ves.Error with
  // the one-line message and code, line and column attributes (0 when none).
  static py::exception<ves::python::VesError> error(m, "Error");
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](const std::string& message, int code, int line, int column) {
      py::object e = py::handle(error.ptr())(message);
      e.attr("code") = code;
      e.attr("message") = message;
      e.attr("line") = line;
      e.attr("column") = column;
      PyErr_SetObject(error.ptr(), e.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ves::python::VesError& e) {
      raise(e.what(), e.code, e.line, e.column);
    } catch (const ves::open::DocumentError& e) {
      raise(e.what(), 1, e.line(), e.column());
    }
  });
  ves::python::addRemote(m, error);
  py::class_<PySimulation>(m, "Simulation")
      .def(py::init<const std::string&, std::optional<std::uint64_t>, const py::dict&, std::optional<int>>(),
           py::arg("scenario"), py::arg("seed") = py::none(), py::arg("set") = py::dict(), py::arg("threads") = py::none(),
           "Load and check a scenario file; set= is a dict of --set paths to values.")
      .def("step", &PySimulation::step, py::arg("frames") = 1,
           "Run up to `frames` frames, stopping at completion or the frame limit; returns the frames run.")
      .def("run", &PySimulation::run, "Run to completion or the frame limit; returns whether it completed.")
      .def_property_readonly("frame", &PySimulation::frame)
      .def_property_readonly("completed", &PySimulation::completed)
      .def_property_readonly("frames_max", &PySimulation::framesMax)
      .def_property_readonly("agent_count", &PySimulation::agentCount)
      .def_property_readonly("scenario", &PySimulation::scenarioName)
      .def_property_readonly("placements", &PySimulation::placements,
                             "int64 array, one row per attach: frame, agent, block, cell_x, cell_y")
      .def_property_readonly("poses", &PySimulation::poses, "float64 array, one row per agent: x, y, heading (rad)")
      .def_property_readonly("modes", &PySimulation::modes, "what each agent's controller says it is doing")
      .def("state", &PySimulation::state, "the values of the <state> document, as a dict")
      .def("render", &PySimulation::render, py::arg("camera") = "top", py::arg("size") = std::pair<int, int>{640, 480},
           py::arg("overlays") = "",
           "an off-screen picture of the world now: H x W x 3 uint8, top row first; camera top | perspective | "
           "follow[:N], overlays a comma list of dataline, rays, forces");
}
