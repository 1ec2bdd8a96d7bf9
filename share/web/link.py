"""The web server's one link to a session's conductor. CORBA calls block, so
each runs in a worker thread (the ves module lets go of the GIL meanwhile);
one watcher polls the world's state for every browser at once and keeps the
history of the measure the plot shows (the world's first that has a value
when the world begins: blocks placed in the construction world, mean
displacement in the diffusion world), and one thread reads the session's
events: loaded, reset and set say a new world began. So no browser, fast or
slow, adds load per frame beyond the pictures it asks for."""
import asyncio
import threading
import time

import ves

POLL = 0.1  # seconds between state polls


class SessionLink:
    def __init__(self, address):
        self.address = address
        self.conductor = ves.connect(address)  # raises ves.Error if nobody answers
        self.status = {}
        self.history = []        # (frame, value of the plotted measure), a point each time it changes
        self.metric = None       # the measure plotted in this world
        self.epoch = 0           # counts new worlds: a browser's history starts again when it changes
        self.parameters_epoch = 0  # the world the parameter list was read from
        self.parameters = {}     # path -> the conductor's description
        self.error = None        # the last failure talking to the conductor, or None
        self.changed = asyncio.Event()
        self.loop = None

    def start(self):
        """The watcher and the event reader, on the running loop."""
        self.loop = asyncio.get_running_loop()
        self.conductor.next_event(0)  # subscribes now, on this thread
        threading.Thread(target=self._read_events, daemon=True).start()
        return asyncio.create_task(self.watch())

    async def call(self, name, *args):
        return await asyncio.to_thread(getattr(self.conductor, name), *args)

    async def refresh_parameters(self):
        self.parameters = {p["path"]: p for p in await self.call("parameters")}

    async def watch(self):
        """Runs for the server's life: the state every POLL seconds."""
        while True:
            try:
                s = await self.call("state")
                if self.error:
                    self.error = None
                    await self.refresh_parameters()  # the session may have been restarted
                self._record(s)
                if self.parameters_epoch != self.epoch:  # a new world: its values may differ
                    self.parameters_epoch = self.epoch
                    await self.refresh_parameters()
            except ves.Error as e:
                self.error = e.message
            self.changed.set()
            self.changed = asyncio.Event()
            await asyncio.sleep(POLL)

    def _read_events(self):
        while True:
            try:
                e = self.conductor.next_event(1.0)
            except ves.Error:
                continue
            if e is None:
                continue
            if e["kind"] in ("loaded", "reset", "set"):
                self.loop.call_soon_threadsafe(self._new_world)

    def _new_world(self):
        self.history, self.metric, self.epoch = [], None, self.epoch + 1

    def _record(self, s):
        frame = int(s["frame"])
        if self.status and frame < self.status.get("frame", 0):
            self._new_world()  # a load, reset or set the event reader has not told yet
        metrics = s.get("metrics", {})
        if self.metric not in metrics:
            self.metric = next((name for name, v in metrics.items() if v is not None), None)
        value = metrics.get(self.metric)
        if value is not None and (not self.history or self.history[-1][1] != value):
            self.history.append((frame, value))
        self.status = {"frame": frame, "progress": s.get("progress", ""), "metric": self.metric or "",
                       "metric_max": max([v for _, v in self.history] + [1]),
                       "running": bool(s["running"]), "completed": bool(s["completed"]),
                       "agents": len(s.get("agents", [])), "scenario": s.get("scenario", ""),
                       "time": time.time()}

    def status_message(self):
        return {"type": "status", **self.status, "error": self.error}
