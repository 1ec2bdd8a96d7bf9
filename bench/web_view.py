#!/usr/bin/env python3
"""What the web view delivers: a session on 127.0.0.1, `ves web`, and one
headless chromium showing the top view at 640x480 while the world runs.
Prints the pictures per second that reached the screen, the frame-to-screen
latency (from the server asking the explorer for the picture to the browser
having decoded it; median and 95th percentile), and the world's own
frames/s with and without the browser watching.
    /usr/bin/python3 bench/web_view.py build/bin/ves [SCENARIO] [SECONDS]"""
import os
import statistics
import subprocess
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

ves_cli = os.path.abspath(sys.argv[1])
scenario = sys.argv[2] if len(sys.argv) > 2 else "xml/scenarios/diffusion-100.xml"
seconds = float(sys.argv[3]) if len(sys.argv) > 3 else 10
build = os.path.dirname(os.path.dirname(ves_cli))
sys.path.insert(0, os.path.join(build, "python"))
import ves  # noqa: E402

env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))
base = 27400
session = subprocess.Popen([ves_cli, "session", scenario, "--port-base", str(base)], stdout=subprocess.PIPE, text=True, env=env)
while not session.stdout.readline().startswith("session ready"):
    pass
conductor = f"corbaloc::127.0.0.1:{base}/Conductor"
web = subprocess.Popen([ves_cli, "web", "--conductor", conductor, "--port", "0"], stdout=subprocess.PIPE, text=True, env=env)
url = web.stdout.readline().split(" ", 1)[1].strip()
c = ves.connect(conductor)


def world_rate(span):
    f0, t0 = c.state()["frame"], time.perf_counter()
    time.sleep(span)  # measuring a rate over a span of time, not waiting for an event
    return (c.state()["frame"] - f0) / (time.perf_counter() - t0)


try:
    c.start()
    alone = world_rate(5)
    o = webdriver.ChromeOptions()
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1100,680"):
        o.add_argument(arg)
    browser = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)
    browser.get(url)
    time.sleep(2)  # the page connects and the first pictures arrive
    browser.execute_script("window.vesLatencies.length = 0")
    n0, t0 = browser.execute_script("return window.vesShown || 0"), time.perf_counter()
    watched = world_rate(seconds)
    n1 = browser.execute_script("return window.vesShown")
    shown = (n1 - n0) / (time.perf_counter() - t0)
    lat = sorted(browser.execute_script("return window.vesLatencies"))
    browser.quit()
    print(f"scenario {os.path.basename(scenario)}, top view 640x480, one browser, {seconds:g} s")
    print(f"pictures on screen: {shown:.1f}/s")
    if not lat:
        sys.exit("no pictures reached the screen (did the run complete before the browser came?)")
    print(f"frame-to-screen latency: median {statistics.median(lat):.0f} ms, 95th percentile "
          f"{lat[int(0.95 * (len(lat) - 1))]:.0f} ms ({len(lat)} pictures)")
    print(f"world frames/s: {alone:.0f} unwatched, {watched:.0f} with the browser watching")
finally:
    c.shutdown()
    web.terminate()
    session.wait(timeout=30)
