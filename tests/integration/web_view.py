#!/usr/bin/env python3
"""`ves web` against a real session on 127.0.0.1, seen in a real browser
(Debian's chromium, headless, driven through chromedriver by selenium):
clicking start makes the frame counter and the picture change, pause stops
the counter, step N advances exactly N frames, a parameter set from the form
resets the world with the new value, the camera choice changes the picture; a
screenshot of the page is saved. Around it: bad options and an unreachable
conductor end `ves web` with one line and exit 2; with --token, requests
without it are refused; a page from another origin cannot open the socket;
hostile messages get one-line errors and change nothing; a browser that
stops reading, or vanishes, never stalls the world or the other browsers."""
import os
import sys

# Debian's interpreter (selenium and aiohttp are Debian's); under scripts/sanitize
# address with ASan's runtime first, since this process loads the ves module.
_preload = os.environ.get("VES_PYTHON_PRELOAD")
if os.path.exists("/usr/bin/python3") and (os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3") or
                                           (_preload and os.environ.get("LD_PRELOAD") != _preload)):
    os.execve("/usr/bin/python3", ["/usr/bin/python3", *sys.argv], dict(os.environ, **({"LD_PRELOAD": _preload} if _preload else {})))

import asyncio
import json
import time
import shutil
import socket
import subprocess
import tempfile
import urllib.error
import urllib.request

import aiohttp
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.support.ui import Select, WebDriverWait

from common import Checks, args, free_port_base, read_until, run, start_session

a = args()
checks = Checks("web_view")
tmp = tempfile.mkdtemp(prefix="ves-web-")
build = os.path.dirname(os.path.dirname(a.ves))
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))
env.pop("DISPLAY", None)
shot = os.environ.get("VES_WEB_SCREENSHOT", os.path.join(tmp, "web-view.png"))


def start_web(conductor, *extra):
    p = subprocess.Popen([a.ves, "web", "--conductor", conductor, "--port", "0", *extra], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env)
    line = [l for l in read_until(p, "web ") if l.startswith("web ")]
    checks.check(bool(line), "ves web prints its address")
    return p, line[0].split(" ", 1)[1].strip()


def refused(*argv):
    r = run(a.ves, "web", *argv, timeout=60)
    return r.returncode, r.stderr.strip()


# Refusals before anything is served.
rc, err = refused("--listen", "0.0.0.0")
checks.check(rc == 2 and err.count("\n") == 0 and "--token" in err, f"--listen 0.0.0.0 without --token: {rc} {err}")
rc, err = refused("--listen", "0.0.0.0", "--token", "short")
checks.check(rc == 2 and "at least 16" in err, f"a short token: {rc} {err}")
rc, err = refused("--listen", "not-an-address")
checks.check(rc == 2 and "not an IP address" in err, f"a bad --listen: {rc} {err}")
rc, err = refused("--conductor", "corbaloc::127.0.0.1:1/Conductor", "--port", "0")
checks.check(rc == 2 and err.count("\n") == 0 and "no conductor answering" in err, f"nobody at the conductor address: {rc} {err}")

base = free_port_base(3)
session, info = start_session(a.ves, scenario, env, base)
conductor = f"corbaloc::127.0.0.1:{base}/Conductor"
sys.path.insert(0, os.path.join(build, "python"))
import ves  # noqa: E402  (the build tree's module, after the path is known)

c = ves.connect(conductor)
webs = []
try:
    web, url = start_web(conductor)
    webs.append(web)
    port = int(url.rsplit(":", 1)[1].strip("/"))
    # The port taken: a second server on it says so.
    r = run(a.ves, "web", "--conductor", conductor, "--port", str(port), timeout=60)
    checks.check(r.returncode == 2 and "cannot listen on 127.0.0.1:" in r.stderr, f"a port in use: {r.returncode} {r.stderr.strip()}")

    # What the conductor says set() accepts, the list the page's form is built from.
    params = {p["path"]: p for p in c.parameters()}
    rng = params.get("agents.sensor[block].range", {})
    checks.check(params.get("agents.count", {}).get("value") == "24" and rng.get("unit") == "ft"
                 and rng.get("value") == "70" and rng.get("min") == 0.0,
                 f"parameters(): the scenario's values with units and limits: {params.get('agents.count')} {rng}")

    r = run(a.ves, "ctl", "--conductor", conductor, "parameters")
    checks.check(r.returncode == 0 and '<parameter path="agents.sensor[obstacle].range"' in r.stdout,
                 f"ves ctl parameters prints the same list as a document: {r.stdout[:200]} {r.stderr}")

    async def hostile():
        """Bad messages over a real WebSocket: each gets one error line, none changes the world."""
        answers = {}
        async with aiohttp.ClientSession() as s:
            try:
                async with s.ws_connect(f"ws://127.0.0.1:{port}/ws", headers={"Origin": "http://evil.example"}):
                    answers["origin"] = "accepted"
            except aiohttp.WSServerHandshakeError as e:
                answers["origin"] = e.status
            # DNS rebinding: a name someone pointed at 127.0.0.1 is not this server's.
            async with s.get(f"http://127.0.0.1:{port}/", headers={"Host": f"rebound.example:{port}"}) as r:
                answers["host"] = r.status
            try:
                async with s.ws_connect(f"ws://127.0.0.1:{port}/ws", headers={"Host": f"rebound.example:{port}"}):
                    answers["host-ws"] = "accepted"
            except aiohttp.WSServerHandshakeError as e:
                answers["host-ws"] = e.status
            async with s.get(f"http://localhost:{port}/") as r:
                answers["localhost"] = r.status
            async with s.ws_connect(f"ws://127.0.0.1:{port}/ws") as ws:
                bad = {"json": "{not json", "op": json.dumps({"op": "explode"}), "noop": json.dumps([1, 2]),
                       "step": json.dumps({"op": "step", "frames": -5}), "stepbool": json.dumps({"op": "step", "frames": True}),
                       "path": json.dumps({"op": "set", "path": "agents.nothing", "value": 1}),
                       "range": json.dumps({"op": "set", "path": "agents.count", "value": 0}),
                       "type": json.dumps({"op": "set", "path": "agents.count", "value": "six"}),
                       "camera": json.dumps({"op": "view", "camera": "../../etc", "width": 640, "height": 480}),
                       "size": json.dumps({"op": "view", "camera": "top", "width": 100000, "height": 480}),
                       "long": json.dumps({"op": "start", "pad": "x" * 5000}),
                       "deep": "[" * 3000 + "]" * 3000, "deepobj": '{"op": "start", "x": ' + "[" * 1500 + "]" * 1500 + "}",
                       "camera-newline": json.dumps({"op": "view", "camera": "follow:1\n", "width": 64, "height": 48}),
                       "rate": json.dumps({"op": "rate", "rate": 3}), "ratebool": json.dumps({"op": "start", "rate": True}),
                       "load": json.dumps({"op": "load", "scenario": "../../etc/passwd"}),
                       "orbit": json.dumps({"op": "view", "camera": "perspective:az=999,el=1,zoom=1", "width": 64, "height": 48})}
                for name, text in bad.items():
                    await ws.send_str(text)
                    while True:
                        m = await ws.receive(timeout=30)
                        if m.type in (aiohttp.WSMsgType.CLOSE, aiohttp.WSMsgType.CLOSED, aiohttp.WSMsgType.ERROR):
                            answers[name] = {"type": "closed", "message": f"the server closed the socket ({m.data})"}
                            return answers
                        if m.type == aiohttp.WSMsgType.TEXT and json.loads(m.data)["type"] in ("error", "ack"):
                            answers[name] = json.loads(m.data)
                            break
                await ws.send_bytes(b"\x00\x01")
                while True:
                    m = await ws.receive(timeout=30)
                    if m.type == aiohttp.WSMsgType.TEXT and json.loads(m.data)["type"] == "error":
                        answers["binary"] = json.loads(m.data)
                        break
        return answers

    before = c.state()
    answers = asyncio.run(hostile())
    checks.check(answers.get("origin") == 403, f"a page of another origin cannot open the socket: {answers.get('origin')}")
    checks.check(answers.get("host") == 421 and answers.get("host-ws") == 421,
                 f"a request naming another host (DNS rebinding) is refused: {answers.get('host')} {answers.get('host-ws')}")
    checks.check(answers.get("localhost") == 200, f"localhost is this server's name on loopback: {answers.get('localhost')}")
    for name, answer in answers.items():
        if name in ("origin", "host", "host-ws", "localhost"):
            continue
        checks.check(answer.get("type") == "error" and "\n" not in answer.get("message", "\n"),
                     f"hostile message '{name}' refused with one line: {answer}")
    after = c.state()
    checks.check(after["frame"] == before["frame"] and not after["running"] and len(after["agents"]) == 24,
                 f"the refused messages changed nothing: frame {before['frame']} -> {after['frame']}, running {after['running']}")

    # The browser. Block sensors of 2 ft find no block from where agents
    # start: the world runs until told otherwise, so no step below races the
    # run's completion.
    c.set("agents.sensor[block].range", 2)
    o = webdriver.ChromeOptions()
    o.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1100,800"):
        o.add_argument(arg)
    plain = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}  # the browser is not ours to instrument
    browser = webdriver.Chrome(service=Service(shutil.which("chromedriver") or "/usr/bin/chromedriver", env=plain), options=o)
    try:
        wait = WebDriverWait(browser, 60, poll_frequency=0.05)
        text = lambda id_: browser.find_element("id", id_).text
        shown = lambda: browser.execute_script("return [document.getElementById('view').dataset.frame, "
                                                "document.getElementById('view').src]")
        browser.get(url)
        wait.until(lambda d: text("frame") == "0" and shown()[0] == "0")
        checks.check(text("progress") == "0 of 24 blocks placed" and text("run-state") == "paused", f"the page shows frame 0: {text('progress')}")
        first = shown()
        hud = text("hud")
        checks.check("simulated frames/s" in hud and "pictures/s" in hud, f"the header names what each rate counts: {hud}")
        label = browser.find_element("id", "follow").find_element("xpath", "..").text
        checks.check(label.strip().startswith("agent"), f"the follow box has a label: {label!r}")
        checks.check(Select(browser.find_element("id", "rate")).first_selected_option.text == "real time", "the page's pace is real time")
        browser.find_element("id", "start").click()
        wait.until(lambda d: text("frame").isdigit() and int(text("frame")) > 60 and shown()[0] not in (None, "0"))
        checks.check(shown()[1] != first[1] and c.state()["running"], "start: the frame counter and the picture change")
        t0, f0 = time.monotonic(), c.state()["frame"]
        time.sleep(1.5)  # the interval the pace is measured over
        per_second = (c.state()["frame"] - f0) / (time.monotonic() - t0)
        checks.check(30 <= per_second <= 75, f"Start on the page runs the world at real time: {per_second:.1f} frames/s")
        wait.until(lambda d: text("world-rate").replace(".", "").isdigit() and 30 <= float(text("world-rate")) <= 90)
        checks.check(True, "the header shows the simulated frames a second")
        Select(browser.find_element("id", "rate")).select_by_value("0")
        wait.until(lambda d: text("world-rate").isdigit() and int(text("world-rate")) > 600)
        checks.check(True, f"the pace set to unlimited on the page: {text('world-rate')} simulated frames/s")

        # A socket that asks for big pictures and never reads them, and one that
        # vanishes without closing: the world and the page go on.
        stalled = socket.create_connection(("127.0.0.1", port))
        stalled.sendall(b"GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                        b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n")
        view = json.dumps({"op": "view", "camera": "perspective", "width": 1920, "height": 1080}).encode()
        stalled.sendall(bytes([0x81, 0x80 | 126]) + len(view).to_bytes(2, "big") + b"\0\0\0\0" + view)  # masked, key 0
        gone = socket.create_connection(("127.0.0.1", port))
        gone.sendall(b"GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                     b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n")
        gone.close()
        c.reset()
        c.start(rate=0)
        f0 = c.state()["frame"]
        wait.until(lambda d: c.state()["frame"] > f0 + 1500 and int(shown()[0] or 0) > f0 + 1000)
        checks.check(True, "a reader that stalls and one that vanished: the world and the browser's pictures go on")
        stalled.close()

        browser.find_element("id", "pause").click()
        wait.until(lambda d: text("run-state") == "paused" and not c.state()["running"])
        paused = c.state()["frame"]
        wait.until(lambda d: text("frame") == str(paused))
        checks.check(c.state()["frame"] == paused and text("frame") == str(paused), f"pause: the counter stops at {paused}")

        browser.find_element("id", "step-frames").clear()
        browser.find_element("id", "step-frames").send_keys("50")
        browser.find_element("id", "step").click()
        wait.until(lambda d: text("frame") == str(paused + 50) and shown()[0] == str(paused + 50))
        checks.check(c.state()["frame"] == paused + 50, f"step 50: frame {paused} -> {paused + 50}")

        Select(browser.find_element("id", "param-path")).select_by_value("agents.count")
        box = browser.find_element("id", "param-value")
        box.clear()
        box.send_keys("6")
        browser.find_element("id", "param-set").click()
        wait.until(lambda d: text("frame") == "0" and len(c.state()["agents"]) == 6)
        checks.check("agents.count = 6" in browser.find_element("id", "param-path").text,
                     "set agents.count 6 from the form: back to frame 0 with six agents, the form shows the new value")
        browser.find_element("id", "step-frames").clear()
        browser.find_element("id", "step-frames").send_keys("10")
        browser.find_element("id", "step").click()
        wait.until(lambda d: text("frame") == "10")
        box = browser.find_element("id", "param-value")
        box.clear()
        box.send_keys("0")
        # Another client makes a new world: the list comes again while the
        # value is being typed, and the typed value stays in its field.
        c.set("agents.count", 6)
        wait.until(lambda d: text("frame") == "0")
        checks.check(browser.find_element("id", "param-value").get_attribute("value") == "0",
                     "a value being typed stays when the parameter list comes again")
        browser.find_element("id", "param-set").click()
        wait.until(lambda d: "outside" in text("message"))
        checks.check(len(c.state()["agents"]) == 6, f"a value outside the limits is refused on the page: {text('message')}")

        before = shown()
        Select(browser.find_element("id", "camera")).select_by_value("perspective")
        wait.until(lambda d: shown()[1] != before[1])
        checks.check(True, "the perspective camera: a new picture")
        # The free camera: dragging orbits, the wheel zooms; each a new picture.
        before = shown()
        picture = browser.find_element("id", "view")
        ActionChains(browser).click_and_hold(picture).move_by_offset(60, 20).release().perform()
        wait.until(lambda d: shown()[1] != before[1])
        checks.check(Select(browser.find_element("id", "camera")).first_selected_option.get_attribute("value") == "perspective",
                     "a drag on the picture orbits a perspective camera: a new picture")
        before = shown()
        ActionChains(browser).scroll_to_element(picture).scroll_by_amount(0, -300).perform()
        wait.until(lambda d: shown()[1] != before[1])
        checks.check(True, "the wheel zooms: a new picture")
        Select(browser.find_element("id", "camera")).select_by_value("top")
        # The picture for the README: the thesis case at work.
        c.set("agents.count", 12)
        c.set("agents.sensor[block].range", 70)
        wait.until(lambda d: "agents.count = 12" in browser.find_element("id", "param-path").text)
        checks.check(True, "a set by another client: the page's form shows the new value")
        Select(browser.find_element("id", "rate")).select_by_value("16")
        browser.find_element("id", "start").click()
        wait.until(lambda d: int(text("progress").split(" of")[0]) >= 12 and shown()[0] != "0")
        browser.save_screenshot(shot)
        checks.check(os.path.getsize(shot) > 20000, f"a screenshot of the page: {shot}")
        browser.find_element("id", "pause").click()
        # Another shipped scenario, loaded from the page.
        names = [o.get_attribute("value") for o in Select(browser.find_element("id", "scenario-name")).options]
        checks.check("cross-41.xml" in names and "thesis-testcase.xml" in names, f"the page lists the shipped scenarios: {names}")
        Select(browser.find_element("id", "scenario-name")).select_by_value("cross-41.xml")
        browser.find_element("id", "load").click()
        wait.until(lambda d: c.state().get("scenario") == "cross-41" and text("frame") == "0")
        checks.check(True, "Load: the session runs the chosen shipped scenario")
    finally:
        browser.quit()

    # With a token: nothing without it.
    token = "0123456789abcdef0123"
    web2, url2 = start_web(conductor, "--token", token)
    webs.append(web2)
    bare = url2.split("?", 1)[0]
    try:
        urllib.request.urlopen(bare, timeout=10)
        code = 200
    except urllib.error.HTTPError as e:
        code = e.code
    checks.check(code == 403, f"--token: the page without the token is refused: {code}")
    checks.check(urllib.request.urlopen(url2, timeout=10).status == 200, "--token: the page with it is served")
    checks.check(web.poll() is None and web2.poll() is None, "both web servers still serve")
finally:
    for w in webs:
        w.terminate()
        w.wait(timeout=30)
    run(a.ves, "ctl", "--conductor", conductor, "shutdown")
    session.wait(timeout=30)
checks.done()
