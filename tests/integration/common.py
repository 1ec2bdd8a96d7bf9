"""Helpers shared by the integration tests: run the real ves binary."""
import argparse
import random
import socket
import struct
import zlib
import os
import subprocess
import sys


def args():
    p = argparse.ArgumentParser()
    p.add_argument("--ves", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--build", default="")
    return p.parse_args()


def with_preload(env):
    """env for a Python interpreter that loads the ves module: under
    scripts/sanitize address that module is instrumented, and ASan's runtime
    must come first in the process (VES_PYTHON_PRELOAD names it)."""
    preload = os.environ.get("VES_PYTHON_PRELOAD")
    return dict(env, LD_PRELOAD=preload) if preload else env


def run(ves, *argv, timeout=600):
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    return subprocess.run([ves, *argv], capture_output=True, text=True, timeout=timeout, env=env)


class Checks:
    """Counts checks; prints 'N passed, M failed' and exits non-zero on failure."""

    def __init__(self, name):
        self.name, self.passed, self.failed = name, 0, 0

    def check(self, ok, what):
        if ok:
            self.passed += 1
        else:
            self.failed += 1
            print(f"FAIL: {what}", flush=True)

    def done(self):
        print(f"{self.name}: {self.passed} passed, {self.failed} failed")
        sys.exit(1 if self.failed else 0)


def read_shape(path):
    """Independent reader of a .shape file or inline rows: set of (x, y) cells, seed at (0, 0)."""
    rows = [l.rstrip() for l in open(path) if l.strip() and not l.startswith(";")]
    return shape_from_rows(rows)


def shape_from_rows(rows, seed=None):
    cells = set()
    if seed is None:
        for r, row in enumerate(rows):
            if "S" in row:
                seed = (row.index("S"), r)
    sc, sr = seed
    for r, row in enumerate(rows):
        for c, ch in enumerate(row):
            if ch in "#S":
                cells.add((c - sc, sr - r))
    return cells


def read_placements(path):
    import csv
    with open(path) as f:
        return [(int(r["frame"]), int(r["agent"]), int(r["block"]), int(r["cell_x"]), int(r["cell_y"]))
                for r in csv.DictReader(f)]


def check_build_order(shape, placements):
    """Independent of the plugin: every placement is a shape cell placed once, next to
    the structure, keeps it connected, and never breaks the separation rule."""
    problems = []
    filled = {(0, 0)}
    for (frame, agent, block, x, y) in placements:
        c = (x, y)
        if c not in shape:
            problems.append(f"frame {frame}: {c} is not in the shape")
        if c in filled:
            problems.append(f"frame {frame}: {c} filled twice")
        if not any((x + dx, y + dy) in filled for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))):
            problems.append(f"frame {frame}: {c} has no attached neighbour (structure not connected)")
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            n = (x + dx, y + dy)
            if n in filled:
                continue
            while n in shape:
                if n in filled:
                    problems.append(f"frame {frame}: {c} separated from {n} by empty shape cells (separation rule)")
                    break
                n = (n[0] + dx, n[1] + dy)
        filled.add(c)
    return filled, problems


def png_pixels(data):
    """Width, height and rows of an 8-bit RGB or RGBA PNG, each row 4 bytes a pixel (RGBA)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w, h, bpp = 8, b"", 0, 0, 4
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", chunk[:10])
            assert depth == 8 and colour in (2, 6), (depth, colour)
            bpp = 4 if colour == 6 else 3
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + n
    raw, rows, stride = zlib.decompress(idat), [], w * bpp
    prev = bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - bpp] if i >= bpp else 0
            up, ul = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + left) & 255
            elif f == 2: line[i] = (line[i] + up) & 255
            elif f == 3: line[i] = (line[i] + (left + up) // 2) & 255
            elif f == 4:
                p = left + up - ul
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - ul)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else ul)) & 255
        prev = line
        if bpp == 3:
            line = bytearray(b"".join(bytes(line[i:i + 3]) + b"\xff" for i in range(0, stride, 3)))
        rows.append(line)
    return w, h, rows


def free_port_base(count):
    """A random port with the count ports from it free on 127.0.0.1 (servers take base, base+1, ...)."""
    for _ in range(100):
        base = random.randrange(20000, 50000)
        try:
            for port in range(base, base + count):
                s = socket.socket()
                s.bind(("127.0.0.1", port))
                s.close()
            return base
        except OSError:
            continue
    raise RuntimeError("no free ports")


def read_until(proc, marker, timeout=60):
    """Lines a child prints until one starts with marker (its own readiness signal)."""
    import time
    lines, deadline = [], time.monotonic() + timeout
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        lines.append(line.strip())
        if line.startswith(marker):
            return lines
    raise RuntimeError(f"no '{marker}' from child: {lines}")


def start_session(ves, scenario, env, base, extra=(), stderr=None):
    """A `ves session` on ports base.. and what it printed (addresses, pids)."""
    proc = subprocess.Popen([ves, "session", scenario, "--port-base", str(base), *extra],
                            stdout=subprocess.PIPE, stderr=stderr, text=True, env=env)
    lines = read_until(proc, "session ready")
    return proc, dict(l.split(" ", 1) for l in lines if " " in l)


def process_gone(pid):
    """True once pid has exited (a zombie counts: it runs no more)."""
    try:
        return open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0] in "ZX"
    except (FileNotFoundError, ProcessLookupError):  # gone, or reaped between open and read
        return True


def wait_gone(pids, timeout=30):
    """Waits until every pid has exited; the ones still running after timeout."""
    import time
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        alive = [p for p in pids if not process_gone(p)]
        if not alive:
            return []
        time.sleep(0.02)  # polling the process table for the exits to land
    return [p for p in pids if not process_gone(p)]


def sweep_rows(db):
    """Every row of a results database's runs table, as dicts, in run order."""
    import sqlite3
    c = sqlite3.connect(db)
    cur = c.execute("SELECT * FROM runs ORDER BY run")
    names = [d[0] for d in cur.description]
    out = [dict(zip(names, r)) for r in cur.fetchall()]
    c.close()
    return out


def sweep_count(db):
    """Rows committed so far (0 while the database does not exist yet)."""
    import sqlite3
    if not os.path.exists(db):
        return 0
    try:
        c = sqlite3.connect(db)
        n = c.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
        c.close()
        return n
    except sqlite3.OperationalError:
        return 0
