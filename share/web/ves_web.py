"""ves web: a live view of a session in the browser. One page (static/) and
one WebSocket per browser: the page sends checked requests (messages.py), the
server pushes the world's status and off-screen frames. Started by `ves web`,
which finds the ves module and this folder; run directly, give PYTHONPATH."""
import argparse
import asyncio
import hmac
import ipaddress
import json
import os
import pathlib
import struct
import sys
import time

from aiohttp import WSMsgType, web

import ves
from link import SessionLink
from messages import BadRequest, parse

STATIC = pathlib.Path(__file__).resolve().parent / "static"
# The shipped scenarios a page may load, by name (installed beside web/; in a
# build tree, share/ves/scenarios too). Nothing else is ever loaded from a page.
SCENARIOS = pathlib.Path(__file__).resolve().parent.parent / "scenarios"


def shipped_scenarios():
    return {p.name: str(p) for p in sorted(SCENARIOS.glob("*.xml"))} if SCENARIOS.is_dir() else {}
SEND_TIMEOUT = 10.0    # a browser that takes longer to take one frame is dropped
FRAME_HEADER = struct.Struct("<dd")  # request time (ms since the epoch), world frame


def fail(message):
    print(f"ves web: {message}", file=sys.stderr)
    sys.exit(2)


def options(argv):
    p = argparse.ArgumentParser(prog="ves web", description="A live view of a VES session in the browser.")
    p.add_argument("--conductor", default=os.environ.get("VES_CONDUCTOR", "corbaloc::127.0.0.1:17400/Conductor"))
    p.add_argument("--listen", default="127.0.0.1", help="address to serve on (not loopback: needs --token)")
    p.add_argument("--port", type=int, default=8080, help="0: any free port (the ready line names it)")
    p.add_argument("--token", help="a secret every request must carry (?token=...)")
    p.add_argument("--fps", type=int, default=25,
                   help="most pictures a second to one browser (each costs the running world a drawing)")
    a = p.parse_args(argv)
    try:
        loopback = ipaddress.ip_address(a.listen).is_loopback
    except ValueError:
        fail(f"--listen {a.listen}: not an IP address")
    if not loopback and not a.token:
        fail(f"--listen {a.listen} serves other hosts: give --token too")
    if a.token is not None and len(a.token) < 16:
        fail("--token must be at least 16 characters")
    if not 1 <= a.fps <= 60:
        fail(f"--fps {a.fps}: must be between 1 and 60")
    if not 0 <= a.port <= 65535:
        fail(f"--port {a.port}: must be between 0 and 65535")
    return a


class Viewer:
    """One browser: what it looks at, and the task that sends it pictures."""

    def __init__(self, ws):
        self.ws = ws
        self.view = ("top", 640, 480)
        self.wanted = asyncio.Event()  # a new view, a step, a reset: send a picture even if the frame is the same
        self.wanted.set()


async def pump_frames(link, viewer, fps):
    """Pictures for one browser, one in flight: a slow browser gets fewer, the world never waits for it."""
    shown = None
    while not viewer.ws.closed:
        if not link.status.get("running") and shown == (link.status.get("frame"), viewer.view) \
                and not viewer.wanted.is_set():
            await link.changed.wait()  # paused and already shown: nothing new to draw
            continue
        viewer.wanted.clear()
        started = time.time()
        try:
            frame = int((await link.call("state"))["frame"])
            png = await link.call("frame", viewer.view[0], viewer.view[1:])
        except ves.Error as e:
            await viewer.ws.send_json({"type": "error", "message": f"frame: {e.message}"})
            await link.changed.wait()
            continue
        try:
            await asyncio.wait_for(viewer.ws.send_bytes(FRAME_HEADER.pack(started * 1000, frame) + png), SEND_TIMEOUT)
        except (asyncio.TimeoutError, ConnectionError):
            await viewer.ws.close()
            return
        shown = (frame, viewer.view)
        await asyncio.sleep(max(0.0, 1.0 / fps - (time.time() - started)))


async def push_status(link, ws):
    sent, epoch = 0, None
    while not ws.closed:
        restart = epoch != link.epoch
        if restart:
            sent, epoch = 0, link.epoch
            await ws.send_json({"type": "parameters", "list": list(link.parameters.values())})
        await ws.send_json({**link.status_message(), "history": link.history[sent:], "restart": restart})
        sent = len(link.history)
        await link.changed.wait()


async def handle(link, viewer, text, scenarios):
    op, args = parse(text, link.parameters, scenarios)
    if op == "view":
        viewer.view = args
        viewer.wanted.set()
        return op
    if op == "load":
        await link.call("load", scenarios[args[0]])
    elif op == "rate":
        await link.call("rate", *args)
    else:
        await link.call(op, *args)
    viewer.wanted.set()
    return op


def authorised(request, token):
    if token is None:
        return True
    given = request.query.get("token", "")
    return hmac.compare_digest(given.encode(), token.encode())


def same_origin(request):
    # A page from elsewhere must not drive a session through the user's browser.
    origin = request.headers.get("Origin")
    return origin is None or origin.split("://", 1)[-1] == request.host


def allowed_hosts(listen, port):
    """The Host headers a request to this server may carry: its own address
    (and localhost on loopback), so a page of a name that someone re-pointed
    at 127.0.0.1 (DNS rebinding) is refused. None when listening on every
    address, where the token is the guard."""
    if listen in ("", "0.0.0.0", "::"):
        return None
    names = {f"[{listen}]" if ":" in listen else listen}
    if listen.startswith("127.") or listen == "::1":
        names.add("localhost")
    hosts = {f"{n}:{port}".lower() for n in names}
    if port == 80:
        hosts |= {n.lower() for n in names}
    return hosts


def make_app(link, token, fps, hosts):
    """hosts: a set filled once the port is known (see allowed_hosts), or None."""
    scenarios = shipped_scenarios()
    @web.middleware
    async def check_host(request, handler):
        if hosts.get("allowed") is not None and request.host.lower() not in hosts["allowed"]:
            raise web.HTTPMisdirectedRequest(text=f"ves web: not a name of this server: {request.host[:80]}\n")
        return await handler(request)

    async def page(request):
        if not authorised(request, token):
            raise web.HTTPForbidden(text="ves web: missing or wrong token\n")
        return web.FileResponse(STATIC / "index.html")

    async def socket(request):
        if not authorised(request, token) or not same_origin(request):
            raise web.HTTPForbidden(text="ves web: missing or wrong token, or another site's page\n")
        ws = web.WebSocketResponse(heartbeat=20, max_msg_size=64 * 1024)
        await ws.prepare(request)
        viewer = Viewer(ws)
        await ws.send_json({"type": "scenarios", "list": list(scenarios)})
        tasks = [asyncio.create_task(pump_frames(link, viewer, fps)), asyncio.create_task(push_status(link, ws))]
        try:
            async for msg in ws:
                if msg.type != WSMsgType.TEXT:
                    await ws.send_json({"type": "error", "message": "expected a text message"})
                    continue
                try:
                    await ws.send_json({"type": "ack", "op": await handle(link, viewer, msg.data, scenarios)})
                except (BadRequest, ves.Error) as e:
                    await ws.send_json({"type": "error", "message": getattr(e, "message", None) or str(e)})
        finally:
            for t in tasks:
                t.cancel()
            await asyncio.gather(*tasks, return_exceptions=True)
        return ws

    app = web.Application(client_max_size=64 * 1024, middlewares=[check_host])
    app.add_routes([web.get("/", page), web.get("/ws", socket), web.static("/static", STATIC)])
    return app


async def serve(a):
    try:
        link = SessionLink(a.conductor)
        await link.refresh_parameters()
    except ves.Error as e:
        fail(e.message)
    watcher = link.start()
    hosts = {"allowed": set()}  # nothing passes until the port is known
    runner = web.AppRunner(make_app(link, a.token, a.fps, hosts), access_log=None)
    await runner.setup()
    site = web.TCPSite(runner, a.listen, a.port)
    try:
        await site.start()
    except OSError as e:
        fail(f"cannot listen on {a.listen}:{a.port}: {e.strerror}")
    port = site._server.sockets[0].getsockname()[1]
    hosts["allowed"] = allowed_hosts(a.listen, port)
    host = f"[{a.listen}]" if ":" in a.listen else a.listen
    print(f"web http://{host}:{port}/{'?token=' + a.token if a.token else ''}", flush=True)
    try:
        await asyncio.Event().wait()
    finally:
        watcher.cancel()
        await runner.cleanup()


def main(argv):
    a = options(argv)
    try:
        asyncio.run(serve(a))
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main(sys.argv[1:])
