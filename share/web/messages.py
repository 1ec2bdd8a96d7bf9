"""What a browser may ask of `ves web`, checked before anything reaches the
session: every message is a small JSON object whose "op" is one of the verbs
below, with typed, bounded arguments. A bad message gets one line back and
changes nothing; the conductor checks everything again."""
import json
import re

MAX_MESSAGE = 4096          # bytes of one browser message
MAX_STEP = 100000           # frames in one step request
SIZES = (16, 1920)          # frame width and height, pixels
MAX_DEPTH = 8               # nesting of a message's JSON (json.loads recurses)
# Matched whole (fullmatch): "$" would also pass "follow:1\n".
NUMBER = r"-?[0-9]{1,4}(\.[0-9]{1,3})?"
# Presets, and a perspective orbited and zoomed with the mouse.
CAMERA = re.compile(rf"top|perspective(:az={NUMBER},el={NUMBER},zoom={NUMBER})?|follow(:[0-9]{{1,6}})?")
RATES = (0.25, 0.5, 1, 2, 4, 16, 64, 0)  # 0: unlimited


class BadRequest(Exception):
    """A message refused; str() is the one line sent back."""


def _integer(msg, key, lo, hi):
    v = msg.get(key)
    if isinstance(v, bool) or not isinstance(v, int):
        raise BadRequest(f"{msg['op']}: '{key}' must be a whole number")
    if not lo <= v <= hi:
        raise BadRequest(f"{msg['op']}: '{key}' must be between {lo} and {hi}")
    return v


def _value_for(param, value):
    """The text set() is sent for a parameter, after the declared type and limits."""
    kind, path = param["type"], param["path"]
    if kind == "boolean":
        if not isinstance(value, bool):
            raise BadRequest(f"set {path}: expected true or false")
        return "true" if value else "false"
    if kind == "text":
        if not isinstance(value, str) or len(value) > 256:
            raise BadRequest(f"set {path}: expected a text of at most 256 characters")
        if param.get("choices") and value not in param["choices"]:
            raise BadRequest(f"set {path}: expected one of {', '.join(param['choices'])}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value != value:
        raise BadRequest(f"set {path}: expected a number")
    if kind == "integer" and value != int(value):
        raise BadRequest(f"set {path}: expected a whole number")
    lo, hi = param.get("min"), param.get("max")
    if (lo is not None and value < lo) or (hi is not None and value > hi):
        bounds = f"{'' if lo is None else lo} .. {'' if hi is None else hi}"
        raise BadRequest(f"set {path}: {value} is outside {bounds}")
    return str(int(value)) if kind == "integer" else repr(float(value))


def _depth(text):
    """How deeply brackets nest outside strings: checked before json.loads,
    which would raise RecursionError on thousands of '['."""
    depth = deepest = 0
    in_string = escaped = False
    for ch in text:
        if in_string:
            escaped = not escaped and ch == "\\"
            if ch == '"' and not escaped:
                in_string = False
            continue
        if ch == '"':
            in_string, escaped = True, False
        elif ch in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif ch in "]}":
            depth -= 1
    return deepest


def parse(text, parameters, scenarios=()):
    """A checked request: (op, args). parameters: the session's list, by path;
    scenarios: the names of the shipped scenarios a page may load."""
    if len(text) > MAX_MESSAGE:
        raise BadRequest(f"message longer than {MAX_MESSAGE} bytes")
    if _depth(text) > MAX_DEPTH:
        raise BadRequest(f"message nested deeper than {MAX_DEPTH} levels")
    try:
        msg = json.loads(text)
    except (ValueError, RecursionError) as e:
        raise BadRequest(f"not JSON: {e}") from None
    if not isinstance(msg, dict) or not isinstance(msg.get("op"), str):
        raise BadRequest("expected an object with an 'op'")
    op = msg["op"]
    if op == "start" or op == "rate":
        rate = msg.get("rate")
        if op == "start" and rate is None:
            return op, ()
        if isinstance(rate, bool) or not isinstance(rate, (int, float)) or rate not in RATES:
            raise BadRequest(f"{op}: 'rate' must be one of {', '.join(str(r) for r in RATES)} (0: unlimited)")
        return op, (float(rate),)
    if op in ("pause", "reset"):
        return op, ()
    if op == "load":
        name = msg.get("scenario")
        if not isinstance(name, str) or name not in scenarios:
            raise BadRequest("load: 'scenario' must be one of the shipped scenarios")
        return op, (name,)
    if op == "step":
        return op, (_integer(msg, "frames", 1, MAX_STEP),)
    if op == "set":
        path = msg.get("path")
        if not isinstance(path, str) or path not in parameters:
            raise BadRequest(f"set: unknown parameter {path!r}" if isinstance(path, str) else "set: 'path' must be text")
        return op, (path, _value_for(parameters[path], msg.get("value")))
    if op == "view":
        camera = msg.get("camera")
        if not isinstance(camera, str) or not CAMERA.fullmatch(camera):
            raise BadRequest("view: camera must be top, perspective[:az=A,el=E,zoom=Z] or follow:N")
        if ":az=" in camera:
            az, el, zoom = (float(kv.split("=")[1]) for kv in camera.split(":")[1].split(","))
            if not (-360 <= az <= 360 and 1 <= el <= 90 and 0.05 <= zoom <= 50):
                raise BadRequest("view: az within ±360, el 1 to 90, zoom 0.05 to 50")
        return op, (camera, _integer(msg, "width", *SIZES), _integer(msg, "height", *SIZES))
    raise BadRequest(f"unknown op {op[:40]!r}; known: start, rate, pause, step, reset, set, view, load")
