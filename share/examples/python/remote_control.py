#!/usr/bin/env python3
"""Drive a running session from Python: step it, change a parameter, run it to
the end while reading its events, and save a picture.
    ves session xml/scenarios/thesis-testcase.xml --port-base 17400 &
    PYTHONPATH=build/python python3 remote_control.py [CONDUCTOR] [OUT.png]"""
import sys

import ves

address = sys.argv[1] if len(sys.argv) > 1 else "corbaloc::127.0.0.1:17400/Conductor"
out = sys.argv[2] if len(sys.argv) > 2 else "remote.png"
c = ves.connect(address)
print("frame", c.step(100))
c.set("agents.count", 6)  # back to frame 0 with six agents
events = c.events()       # subscribed from here on
c.start()
attached = 0
for e in events:
    attached += e["kind"] == "attach"
    if e["kind"] == "completed":
        print(f"completed at frame {e['frame']} after {attached} attach events")
        break
state = c.state()
print("blocks placed:", state["blocks_placed"], "of", state["blocks_total"])
with open(out, "wb") as f:
    f.write(c.frame("top", (640, 480)))
print("wrote", out)
