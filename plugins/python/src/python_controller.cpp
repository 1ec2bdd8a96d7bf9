// Controller `python`: a class in a script decides for a whole group once a
// frame, on NumPy arrays of its sensors' readings and actuators' commands
// (share/doc/python-controllers.md). One call into the interpreter a frame,
// whatever the group's size; the GIL is held only for it.
#include <pybind11/embed.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

#include "field_arrays.h"
#include "interpreter.h"
#include "ves/plugin/group_controller.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace py = pybind11;

namespace ves::plugins::python {
namespace {

// Everything that is a Python object (taken and let go with the GIL held).
struct Live {
  py::module_ host;
  py::object call;  // host.call: a controller's call, its print() on stderr
  py::object instance, control, measure, save, load;
  py::object group;  // what __init__ was given (its rng is checkpointed)
  py::list metricNames;  // the class's declared measures, for host.measured
  GroupArrays arrays;
  py::array_t<std::int64_t> modes;
  std::vector<std::vector<double>> measured;  // by metric, by position: this frame's values
  std::uint64_t measuredFrame = ~std::uint64_t(0);
};

// What the script raised, as one line naming its file and line; at bind a
// load error (Simulation adds the scenario's place), later a run error.
std::string describe(py::error_already_set& e, const std::string& path) {
  try {
    return host().attr("describe")(e.value(), path, e.trace()).cast<std::string>();
  } catch (const std::exception&) {
    return path + ": " + e.what();
  }
}

template <class F>
auto pythonCall(const std::string& path, std::optional<std::uint64_t> frame, F&& f) {
  try {
    return f();
  } catch (py::error_already_set& e) {
    std::string text = describe(e, path);
    if (frame) text += " (frame " + std::to_string(*frame) + ")";
    throw std::runtime_error(text);
  } catch (const py::cast_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

class PythonController final : public plugin::GroupController {
 public:
  explicit PythonController(const plugin::Params& p) : script_(p.text("script")), className_(p.text("class")), params_(p.others()) {
    if (script_.empty()) throw std::runtime_error("parameter 'script' names the Python file (script=\"controller.py\")");
  }
  ~PythonController() override {
    if (live_) {
      py::gil_scoped_acquire gil;
      live_.reset();
    }
  }

  void bind(plugin::GroupContext& ctx) override {
    // The framework decides whether this run may read the script, and run it.
    plugin::ScriptPolicy::Script script = ctx.scripts->read(script_, ctx.directory, ".py");
    path_ = script.path.string();
    ensureInterpreter();
    py::gil_scoped_acquire gil;
    auto live = std::make_unique<Live>();
    live->host = host();
    live->call = live->host.attr("call");
    pythonCall(path_, {}, [&] {
      py::object got = live->host.attr("load")(path_, py::bytes(script.source), className_, ctx.scripts->executes());
      if (got.is_none()) return;  // compiled, not run (ves validate)
      py::tuple loaded = got;
      py::object cls = loaded[0];
      className_ = loaded[1].cast<std::string>();
      modeNames_ = loaded[2].cast<std::vector<std::string>>();
      for (const auto& [name, doc] : loaded[3].cast<std::vector<std::pair<std::string, std::string>>>()) {
        metrics_.push_back({name, "", doc, plugin::MetricSpec::Scope::agent, true, true});
        live->metricNames.append(name);
      }
      live->arrays = GroupArrays::make(ctx.agents, live->host);
      std::vector<std::int64_t> indices;
      for (const plugin::Agent* a : ctx.agents) indices.push_back(a->index());
      py::dict params;
      for (const auto& [k, v] : params_) params[py::str(k)] = v;
      const std::uint64_t seed = ctx.seeds.stream("python." + ctx.group).next();
      live->group = live->host.attr("make_group")(ctx.group, ctx.agents.size(), params, seed, ctx.timestep, indices,
                                                  live->arrays.sensorInfo, live->arrays.actuatorInfo);
      live->modes = ownedArray<std::int64_t>({static_cast<py::ssize_t>(ctx.agents.size())});
      std::fill(live->modes.mutable_data(), live->modes.mutable_data() + ctx.agents.size(), 0);
      live->instance = live->call(live->host.attr("make_instance"), cls, live->group);
      live->control = live->instance.attr("control");
      for (const char* name : {"measure", "save", "load"})
        if (py::hasattr(live->instance, name)) (name[0] == 'm' ? live->measure : name[0] == 's' ? live->save : live->load) = live->instance.attr(name);
      live->measured.resize(metrics_.size());
    });
    if (!ctx.scripts->executes()) return;
    controlLine_ = pythonCall(path_, {}, [&] { return live->host.attr("_line_of")(live->control).cast<int>(); });
    if (live->measure)
      measureLine_ = pythonCall(path_, {}, [&] { return live->host.attr("_line_of")(live->measure).cast<int>(); });
    live_ = std::move(live);
  }

  void control(plugin::GroupContext& ctx) override {
    py::gil_scoped_acquire gil;
    Live& l = *live_;
    for (FieldArray& f : l.arrays.fields)
      if (f.spec.access == plugin::DeviceField::Access::read) f.gather();
    frame_ = ctx.frame;
    {
      // While control() runs another thread may interrupt it (interrupt()).
      Running running(*this);
      pythonCall(path_, ctx.frame, [&] { l.call(l.control, ctx.frame, l.arrays.sensors, l.arrays.actuators, l.modes); });
    }
    const std::string where = path_ + ":" + std::to_string(controlLine_);
    const std::string when = " (frame " + std::to_string(ctx.frame) + ")";
    // The arrays are VES's buffers: one resized in place (ndarray.resize)
    // would leave the devices writing where it no longer is.
    for (const FieldArray& f : l.arrays.fields)
      if (f.array.data() != f.data || static_cast<std::size_t>(f.array.size()) != f.devices.size() * f.width)
        throw std::runtime_error(where + ": " + (f.actuator ? "actuators['" : "sensors['") + f.label + "']" +
                                 (f.single ? "" : "." + f.spec.name) + " was resized; write into it, do not reshape it" + when);
    if (static_cast<std::size_t>(l.modes.size()) != ctx.agents.size() || l.modes.ndim() != 1)
      throw std::runtime_error(where + ": modes was resized; write into it, do not reshape it" + when);
    for (FieldArray& f : l.arrays.fields) {
      if (f.spec.access != plugin::DeviceField::Access::write) continue;
      py::array_t<double> values = pythonCall(path_, ctx.frame, [&] {
        return py::array_t<double>(l.host.attr("written")(l.arrays.actuators, f.label, f.spec.name, f.single,
                                                           py::tuple(py::cast(f.shape())), where));
      });
      const double* v = values.data();
      for (std::size_t i = 0; i < f.devices.size() * f.width; ++i)
        if (!std::isfinite(v[i]))
          throw std::runtime_error(where + ": actuators['" + f.label + "']" + (f.single ? "" : "." + f.spec.name) + " holds " +
                                   (std::isnan(v[i]) ? "NaN" : "an infinite value") + " for agent " +
                                   std::to_string(ctx.agents[i / f.width]->index()) + when);
      try {
        f.scatter(v);
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(where + ": actuators['" + f.label + "']" + (f.single ? "" : "." + f.spec.name) + ": " + e.what() + when);
      }
      if (values.ptr() != f.array.ptr() && !f.spec.idle) std::copy(v, v + f.devices.size() * f.width, f.data);
    }
    applyModes(ctx);
  }

  // An exception raised in the thread running control(): Python checks for
  // one between bytecodes, so an endless loop in the script ends with it.
  void interrupt(const std::string& why) override {
    if (!running_.load()) return;
    py::gil_scoped_acquire gil;  // the looping thread lets go of it every few ms
    if (!running_.load()) return;
    py::module_ h = live_->host;
    h.attr("interrupted_because") = why;
    PyThreadState_SetAsyncExc(runningThread_, h.attr("Interrupted").ptr());
  }

  std::vector<plugin::MetricSpec> metrics() const override { return metrics_; }
  // measure() is called once a frame, when the first value is asked for;
  // the values are copied out, so the other agents' are read without the GIL.
  double metric(std::size_t position, std::size_t k) const override {
    Live& l = *live_;
    if (l.measuredFrame != frame_) {
      py::gil_scoped_acquire gil;
      // Every declared measure, one real number an agent: anything else is
      // refused in one line, never read as NaN or cut short.
      const std::string where = path_ + ":" + std::to_string(measureLine_);
      py::list values = pythonCall(path_, frame_, [&] {
        return py::list(l.host.attr("measured")(l.call(l.measure), l.metricNames, l.modes.size(), where));
      });
      for (std::size_t m = 0; m < metrics_.size(); ++m) {
        auto a = values[m].cast<py::array_t<double>>();
        l.measured[m].assign(a.data(), a.data() + a.size());
      }
      l.measuredFrame = frame_;
    }
    const std::vector<double>& v = l.measured[k];
    return position < v.size() ? v[position] : std::nan("");
  }

  bool savesState() const override { return live_ && live_->save && !live_->save.is_none(); }
  std::string checkpointProblem() const override {
    return "class '" + className_ + "' in " + path_ + " has no save() and load() (share/doc/python-controllers.md)";
  }
  void saveState(plugin::PluginState& s) const override {
    py::gil_scoped_acquire gil;
    Live& l = *live_;
    pythonCall(path_, {}, [&] {
      for (const auto& [k, v] : l.host.attr("encode")(l.call(l.save)).cast<std::vector<std::pair<std::string, std::string>>>())
        s.put("saved." + k, v);
      s.put("rng", l.host.attr("rng_state")(l.group.attr("rng")).cast<std::string>());
    });
    for (const FieldArray& f : l.arrays.fields)
      if (f.spec.access == plugin::DeviceField::Access::write)
        for (std::size_t i = 0; i < f.devices.size() * f.width; ++i) s.put(arrayKey(f, i), f.data[i]);
    for (py::ssize_t i = 0; i < l.modes.size(); ++i) s.put("mode" + std::to_string(i), static_cast<std::int64_t>(l.modes.data()[i]));
  }
  void loadState(const plugin::PluginState& s) override {
    py::gil_scoped_acquire gil;
    Live& l = *live_;
    std::vector<std::pair<std::string, std::string>> saved;
    for (const auto& [k, v] : s.entries())
      if (k.rfind("saved.", 0) == 0) saved.emplace_back(k.substr(6), v);
    pythonCall(path_, {}, [&] {
      l.call(l.load, l.host.attr("decode")(saved));
      l.host.attr("set_rng_state")(l.group.attr("rng"), s.text("rng"));
    });
    for (FieldArray& f : l.arrays.fields)
      if (f.spec.access == plugin::DeviceField::Access::write)
        for (std::size_t i = 0; i < f.devices.size() * f.width; ++i) f.data[i] = s.real(arrayKey(f, i));
    for (py::ssize_t i = 0; i < l.modes.size(); ++i) l.modes.mutable_data()[i] = s.integer("mode" + std::to_string(i));
    l.measuredFrame = ~std::uint64_t(0);
  }

 private:
  static std::string arrayKey(const FieldArray& f, std::size_t i) { return "array." + f.label + "." + f.spec.name + "." + std::to_string(i); }

  void applyModes(const plugin::GroupContext& ctx) {
    const std::int64_t* m = live_->modes.data();
    for (std::size_t p = 0; p < ctx.agents.size(); ++p) {
      const std::int64_t k = m[p];
      if (modeNames_.empty()) {
        ctx.agents[p]->mode = std::to_string(k);
        continue;
      }
      if (k < 0 || k >= static_cast<std::int64_t>(modeNames_.size()))
        throw std::runtime_error(path_ + ":" + std::to_string(controlLine_) + ": modes[" + std::to_string(p) + "] is " + std::to_string(k) +
                                 "; " + className_ + ".modes has " + std::to_string(modeNames_.size()) + " names (0 to " +
                                 std::to_string(modeNames_.size() - 1) + ") (frame " + std::to_string(ctx.frame) + ")");
      ctx.agents[p]->mode = modeNames_[static_cast<std::size_t>(k)];
    }
  }

  // Marks control() running, with the GIL held, on this thread; after it no
  // interruption is left pending for a later call.
  struct Running {
    explicit Running(PythonController& c) : c(c) {
      c.runningThread_ = PyThread_get_thread_ident();
      c.running_ = true;
    }
    ~Running() {
      c.running_ = false;
      PyThreadState_SetAsyncExc(c.runningThread_, nullptr);
    }
    PythonController& c;
  };
  std::atomic<bool> running_{false};
  unsigned long runningThread_ = 0;

  std::string script_, className_;
  std::vector<std::pair<std::string, std::string>> params_;
  std::string path_;
  int controlLine_ = 0, measureLine_ = 0;
  std::vector<std::string> modeNames_;
  std::vector<plugin::MetricSpec> metrics_;
  std::uint64_t frame_ = 0;
  std::unique_ptr<Live> live_;
};

}  // namespace

VES_PLUGIN(controller, PythonController, "python",
           "A Python class decides for its whole group once a frame on NumPy arrays of the sensors' readings and the "
           "actuators' commands (share/doc/python-controllers.md).",
           ves::param::script("script", "the Python file, relative to the scenario's folder (a program: servers run it only from their --scripts folders)"),
           ves::param::text("class", "", "the class in it that controls the group (empty: its only class)"),
           ves::param::others("handed to the class as group.params (text)"))

}  // namespace ves::plugins::python
