# The Python half of the `python` controller: loading a script's class,
# building the `group` it is given, checking what it writes, turning its
# errors into one line that names the script's file and line, and its saved
# state into text for checkpoints. The C++ half (python_controller.cpp) keeps
# the arrays and copies devices to and from them.
import base64
import contextlib
import inspect
import json
import os
import re
import sys
import types

import numpy as np


class HostError(Exception):
    """A problem already worded for the user (file:line: what)."""


class Interrupted(Exception):
    """Raised in a control() that ran on when its server was asked to stop it."""


interrupted_because = ""


class ProcessCallRefused(Exception):
    """A controller called what would end or split the process running the world."""


class _ToStderr:
    """A controller's standard output. VES's own (--json, a server's answers)
    is not the script's to write: print() goes to standard error, and a
    closed one (a server's) swallows it instead of failing the frame."""

    def write(self, text):
        err = sys.__stderr__
        try:
            if err is not None:
                err.write(text)
        except (OSError, ValueError):
            pass
        return len(text)

    def flush(self):
        try:
            if sys.__stderr__ is not None:
                sys.__stderr__.flush()
        except (OSError, ValueError):
            pass

    def isatty(self):
        return False


_TO_STDERR = _ToStderr()
_inside = 0  # controller calls under way (with the guards below in force)


def _guarded(name, original):
    def refuse(*args, **kwargs):
        if _inside:
            raise ProcessCallRefused(f"{name}() would end or split the process that runs the world; a controller may not call it")
        return original(*args, **kwargs)
    refuse.__name__ = getattr(original, "__name__", name)
    return refuse


def _install_guards():
    import posix
    import signal
    process = ("_exit", "abort", "fork", "forkpty", "kill", "killpg", "execv", "execve", "register_at_fork")
    signals = ("raise_signal", "pthread_kill", "alarm", "setitimer")
    for module, names in ((os, process), (posix, process), (signal, signals)):
        for name in names:
            original = getattr(module, name, None)
            if original is not None and not getattr(original, "_ves_guarded", False):
                g = _guarded(f"{module.__name__}.{name}", original)
                g._ves_guarded = True
                setattr(module, name, g)


_install_guards()


def call(fn, *args):
    """fn(*args) as a controller's call: its print() on standard error, and
    the process's end and forks refused."""
    global _inside
    _inside += 1
    try:
        with contextlib.redirect_stdout(_TO_STDERR):
            return fn(*args)
    finally:
        _inside -= 1


def _where(path, line):
    return f"{path}:{line}" if line else path


def describe(exc, path, trace=None):
    """One line: the deepest traceback entry in the script, the type, the message."""
    line = 0
    if isinstance(exc, SyntaxError) and exc.filename == path:
        line = exc.lineno or 0
    tb = trace if trace is not None else exc.__traceback__
    while tb is not None:
        if tb.tb_frame.f_code.co_filename == path:
            line = tb.tb_lineno
        tb = tb.tb_next
    if isinstance(exc, Interrupted):
        return f"{_where(path, line)}: interrupted: the call ran on when {interrupted_because or 'it was stopped'}"
    message = exc.msg if isinstance(exc, SyntaxError) else str(exc)
    text = " ".join(str(message).split()) or "(no message)"
    if isinstance(exc, HostError):
        return text
    return f"{_where(path, line)}: {type(exc).__name__}: {text}"


def load(path, source, class_name, execute):
    """The script's class named class_name (or its only class); None when the
    script is only to be compiled (ves validate runs nothing)."""
    code = compile(source, path, "exec")
    if not execute:
        return None
    folder = os.path.dirname(os.path.abspath(path))
    if folder not in sys.path:
        sys.path.insert(0, folder)  # so a script can import its neighbours
    name = "ves_controller_" + os.path.splitext(os.path.basename(path))[0]
    module = types.ModuleType(name)
    module.__file__ = path
    call(exec, code, module.__dict__)
    classes = {k: v for k, v in vars(module).items() if inspect.isclass(v) and v.__module__ == name}
    if not class_name:
        if len(classes) != 1:
            found = ", ".join(sorted(classes)) or "none"
            raise HostError(f"{path}: name the class with class=\"...\" (the script defines {len(classes)}: {found})")
        class_name = next(iter(classes))
    cls = vars(module).get(class_name)
    if not inspect.isclass(cls):
        found = ", ".join(sorted(classes)) or "none"
        raise HostError(f"{path}: no class '{class_name}' (it defines: {found})")
    line = _class_line(source, class_name) or _line_of(cls)
    control = getattr(cls, "control", None)
    if not callable(control):
        raise HostError(f"{_where(path, line)}: class '{class_name}' has no control(self, frame, sensors, actuators, modes)")
    try:
        inspect.signature(control).bind(None, 0, {}, {}, None)
    except (TypeError, ValueError):
        raise HostError(f"{_where(path, _line_of(control))}: {class_name}.control must take (self, frame, sensors, actuators, modes)")
    for optional in ("save", "load", "measure"):
        method = getattr(cls, optional, None)
        if method is not None and not callable(method):
            raise HostError(f"{_where(path, line)}: {class_name}.{optional} is not a method")
    if (getattr(cls, "save", None) is None) != (getattr(cls, "load", None) is None):
        raise HostError(f"{_where(path, line)}: class '{class_name}' has one of save() and load(); checkpoints need both")
    modes = getattr(cls, "modes", ())
    if isinstance(modes, str) or not all(isinstance(m, str) and m for m in modes):
        raise HostError(f"{_where(path, line)}: {class_name}.modes must be a tuple of names, e.g. (\"straight\", \"turn\")")
    metrics = getattr(cls, "metrics", {})
    if not isinstance(metrics, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in metrics.items()):
        raise HostError(f"{_where(path, line)}: {class_name}.metrics must be a dict of name: one-line description")
    if metrics and getattr(cls, "measure", None) is None:
        raise HostError(f"{_where(path, line)}: class '{class_name}' declares metrics but has no measure(self)")
    return cls, class_name, list(modes), list(metrics.items()), line


def _class_line(source, name):
    pattern = re.compile(rb"^\s*class\s+" + re.escape(name.encode()) + rb"\b")
    for number, text in enumerate(source.splitlines(), 1):
        if pattern.match(text):
            return number
    return 0


def _line_of(obj):
    try:
        return inspect.getsourcelines(obj)[1]
    except (OSError, TypeError):
        code = getattr(obj, "__code__", None)
        return code.co_firstlineno if code else 0


def device(fields, constants):
    """What group.sensors[label] / group.actuators[label] say about a device:
    its fields' shapes (per agent), units and docs, and its constants."""
    info = types.SimpleNamespace(fields={name: tuple(shape) for name, shape, _, _ in fields},
                                 units={name: unit for name, _, unit, _ in fields},
                                 docs={name: doc for name, _, _, doc in fields})
    if len(fields) == 1:
        info.shape = tuple(fields[0][1])
        info.unit = fields[0][2]
    for name, values, shape in constants:
        a = np.array(values, dtype=np.float64).reshape(shape if shape else (len(values),))
        a.setflags(write=False)
        setattr(info, name, a)
    return info


def arrays(fields):
    """The per-frame view of a device: its one field's array, or a namespace of them."""
    if len(fields) == 1:
        return fields[0][1]
    return types.SimpleNamespace(**{name: a for name, a in fields})


def make_instance(cls, group):
    """cls(group), or cls() for a class that takes nothing."""
    if cls.__init__ is object.__init__:
        return cls()
    return cls(group)


def make_group(name, size, params, seed, timestep, indices, sensors, actuators):
    return types.SimpleNamespace(name=name, size=size, params=dict(params), rng=np.random.default_rng(seed),
                                 timestep=timestep, indices=np.array(indices, dtype=np.int64),
                                 sensors=sensors, actuators=actuators)


def written(actuators, label, field, single, expected, where):
    """What control() left for one write field, as float64 of the expected shape."""
    holder = actuators.get(label)
    value = holder if single else getattr(holder, field, None)
    name = f"actuators['{label}']" + ("" if single else f".{field}")
    if np.iscomplexobj(value):
        raise HostError(f"{where}: {name} holds complex numbers; write real ones")
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise HostError(f"{where}: {name} is {type(value).__name__}, not numbers")
    if a.shape != expected:
        raise HostError(f"{where}: {name} has shape {a.shape}; expected {expected} (write into it: [:] = ...)")
    return np.ascontiguousarray(a)


def measured(values, names, size, where):
    """measure()'s dict as one float64 array of `size` values a declared metric."""
    if not isinstance(values, dict):
        raise HostError(f"{where}: measure() returned {type(values).__name__}; return a dict of name: {size} numbers (one an agent)")
    out = []
    for name in names:
        if name not in values:
            raise HostError(f"{where}: measure() gave no '{name}' (declared in metrics)")
        value = values[name]
        text = f"measure()['{name}']"
        if isinstance(value, (str, bytes)) or np.iscomplexobj(value):
            raise HostError(f"{where}: {text} is {type(value).__name__}; give {size} real numbers, one an agent")
        try:
            a = np.asarray(value, dtype=np.float64)
        except (TypeError, ValueError):
            raise HostError(f"{where}: {text} is {type(value).__name__}, not numbers")
        if a.shape != (size,):
            raise HostError(f"{where}: {text} has shape {a.shape}; expected ({size},), one value an agent")
        out.append(np.ascontiguousarray(a))
    return out


def encode(saved):
    """save()'s dict as (key, text) pairs: numbers, strings, arrays, nested lists of numbers."""
    if not isinstance(saved, dict):
        raise HostError(f"save() must return a dict, not {type(saved).__name__}")
    out = []
    for key, value in saved.items():
        if not isinstance(key, str):
            raise HostError(f"save(): keys must be strings, got {key!r}")
        out.append((key, _encode_value(key, value)))
    return out


def _encode_value(key, value):
    if isinstance(value, np.ndarray):
        if value.dtype.hasobject:
            raise HostError(f"save(): '{key}' is an array of Python objects; save numbers")
        a = np.ascontiguousarray(value)
        shape = ",".join(str(d) for d in a.shape)
        return f"array:{a.dtype.str}:{shape}:" + base64.b64encode(a.tobytes()).decode()
    if isinstance(value, (bool, np.bool_)):
        return "bool:" + ("1" if value else "0")
    if isinstance(value, (int, np.integer)):
        return f"int:{int(value)}"
    if isinstance(value, (float, np.floating)):
        return "float:" + float(value).hex()
    if isinstance(value, str):
        return "str:" + value
    try:
        return "json:" + json.dumps(value)
    except (TypeError, ValueError):
        raise HostError(f"save(): '{key}' is {type(value).__name__}; save numbers, strings, arrays or lists of them")


def decode(pairs):
    """encode()'s pairs back into save()'s dict. They come from a checkpoint,
    which anyone may have written: anything encode() could not have made is
    refused in one line naming the value."""
    out = {}
    for key, text in pairs:
        try:
            out[key] = _decode_value(text)
        except HostError:
            raise
        except Exception as e:  # numpy's dtype parser alone raises SyntaxError, ValueError, TypeError..
            raise HostError(f"the checkpoint's value '{key}' cannot be read back: {type(e).__name__}: {e}") from None
    return out


def _decode_value(text):
    kind, _, rest = text.partition(":")
    if kind == "array":
        dtype, shape, data = rest.split(":", 2)
        dt = np.dtype(dtype)
        # encode() writes plain numbers, booleans and strings only.
        if dt.kind not in "biufcSU" or dt.fields is not None or dt.subdtype is not None:
            raise ValueError(f"an array of {dtype!r} is not one save() could have written")
        dims = tuple(int(d) for d in shape.split(",") if d)
        raw = base64.b64decode(data, validate=True)
        if any(d < 0 for d in dims) or len(raw) != dt.itemsize * int(np.prod(dims, dtype=object)):
            raise ValueError(f"shape {shape} does not hold {len(raw)} bytes of {dtype}")
        return np.frombuffer(raw, dtype=dt).reshape(dims).copy()
    if kind == "bool":
        return rest == "1"
    if kind == "int":
        return int(rest)
    if kind == "float":
        return float.fromhex(rest)
    if kind == "str":
        return rest
    if kind == "json":
        return json.loads(rest)
    raise HostError("the checkpoint's value is not one a python controller saved")


def rng_state(rng):
    return json.dumps(rng.bit_generator.state)


def set_rng_state(rng, text):
    try:
        state = json.loads(text)
        if not isinstance(state, dict):
            raise ValueError("not a generator's state")
        rng.bit_generator.state = state
    except Exception as e:
        raise HostError(f"the checkpoint's random generator state cannot be read back: {type(e).__name__}: {e}") from None
