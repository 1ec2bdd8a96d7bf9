"""The web server's one link to a session's conductor. CORBA calls block, so
each runs in a worker thread (the ves module lets go of the GIL meanwhile);
one watcher polls the world's state for every browser at once, and one
thread reads the session's events: attach events make the blocks-vs-frames
history (exact frames, where polling would see a fast world in steps), and
loaded, reset and set say a new world began, so no browser,
fast or slow, adds load per frame beyond the pictures it asks for."""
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
        self.history = []        # (frame, blocks placed), a point each time the count changes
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
            if e["kind"] == "attach":
                self.loop.call_soon_threadsafe(self._attached, int(e["frame"]))
            elif e["kind"] in ("loaded", "reset", "set"):
                self.loop.call_soon_threadsafe(self._new_world)

    def _new_world(self):
        self.history, self.epoch = [(0, 0)], self.epoch + 1

    def _attached(self, frame):
        if self.history and frame < self.history[-1][0]:
            self.history, self.epoch = [(0, 0)], self.epoch + 1  # an attach from a new world before the poll saw it
        placed = (self.history[-1][1] if self.history else 0) + 1
        self.history.append((frame, placed))

    def _record(self, s):
        frame, placed = int(s["frame"]), int(s["blocks_placed"])
        if not self.history or frame < self.status.get("frame", 0) or (placed == 0 and self.history[-1][1] > 0):
            self.history, self.epoch = [(0, placed)], self.epoch + 1  # a new world (load, reset, set)
        self.status = {"frame": frame, "blocks_placed": placed, "blocks_total": int(s["blocks_total"]),
                       "running": bool(s["running"]), "completed": bool(s["completed"]),
                       "agents": len(s.get("agents", [])), "scenario": s.get("scenario", ""),
                       "time": time.time()}

    def status_message(self):
        return {"type": "status", **self.status, "error": self.error}
