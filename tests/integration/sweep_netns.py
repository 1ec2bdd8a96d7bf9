#!/usr/bin/env python3
"""A unit in another network namespace joins the engine and runs jobs. The test
makes the namespace itself (ip netns, a veth pair, addresses only on that pair)
and removes it afterwards; where namespaces are not permitted it says so and
exits 77, which ctest reports as skipped."""
import os
import random
import sqlite3
import subprocess
import sys
import tempfile

from common import Checks, args

a = args()
checks = Checks("sweep_netns")
bindir = os.path.dirname(a.ves)
tmp = tempfile.mkdtemp(prefix="ves-netns-")
tag = f"{os.getpid() % 100000}"
ns, host_if, ns_if = f"ves{tag}", f"vh{tag}", f"vn{tag}"
octet = random.randrange(1, 250)
host_ip, ns_ip = f"10.213.{octet}.1", f"10.213.{octet}.2"


def sh(*cmd):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=30)


made = sh("ip", "netns", "add", ns)
if made.returncode != 0:
    print(f"SKIP: network namespaces are not permitted here ({made.stderr.strip()})")
    sys.exit(77)
procs = []
try:
    for cmd in (["ip", "link", "add", host_if, "type", "veth", "peer", "name", ns_if],
                ["ip", "link", "set", ns_if, "netns", ns],
                ["ip", "addr", "add", f"{host_ip}/30", "dev", host_if],
                ["ip", "link", "set", host_if, "up"],
                ["ip", "-n", ns, "addr", "add", f"{ns_ip}/30", "dev", ns_if],
                ["ip", "-n", ns, "link", "set", ns_if, "up"],
                ["ip", "-n", ns, "link", "set", "lo", "up"]):
        r = sh(*cmd)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)}: {r.stderr}")
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    port = random.randrange(20000, 50000)
    engine_addr = f"corbaloc::{host_ip}:{port}/Engine"
    ce = subprocess.Popen([os.path.join(bindir, "ves-ce"), "--listen", host_ip, "--port", str(port)],
                          stdout=subprocess.PIPE, text=True, env=env, cwd=tmp)
    procs.append(ce)
    line = ce.stdout.readline()
    checks.check(line.strip() == f"ce {engine_addr}", f"the engine listens on the veth address: {line}")
    unit = subprocess.Popen(["ip", "netns", "exec", ns, os.path.join(bindir, "ves-unit"), "--ce", engine_addr,
                             "--listen", ns_ip, "--name", "netns-unit"], stdout=subprocess.PIPE, text=True, env=env)
    procs.append(unit)
    line = unit.stdout.readline()
    checks.check(line.startswith("unit "), f"the namespaced unit registered: {line}")
    r = sh("ip", "netns", "exec", ns, "ip", "-brief", "addr")
    checks.check(ns_ip in r.stdout and host_ip not in r.stdout, f"the namespace has only its end of the pair: {r.stdout}")

    sweep = os.path.join(tmp, "ns.xml")
    db = os.path.join(tmp, "ns.sqlite")
    scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
    with open(sweep, "w") as f:
        f.write(f'<sweep name="netns" scenario="{scenario}" repetitions="3" database="{db}">'
                '<axis path="agents.count"><value>2</value><value>5</value></axis></sweep>')
    r = subprocess.run([a.ves, "sweep", sweep, "--ce", engine_addr], capture_output=True, text=True, timeout=300, env=env)
    checks.check(r.returncode == 0 and "6 runs (6 run now" in r.stdout, f"the sweep ran on the remote unit: {r.stdout} {r.stderr}")
    rows = sqlite3.connect(db).execute("SELECT unit, COUNT(*) FROM runs GROUP BY unit").fetchall()
    checks.check(rows == [("netns-unit", 6)], f"every run was done by the namespaced unit: {rows}")
finally:
    for p in procs:
        if p.poll() is None:
            p.terminate()
    for p in procs:
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            p.kill()
    sh("ip", "link", "del", host_if)
    sh("ip", "netns", "del", ns)
checks.check(ns not in sh("ip", "netns", "list").stdout, "the namespace is removed afterwards")
checks.done()
