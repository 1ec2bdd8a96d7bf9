# measure() returning what it should not (group.params["kind"] says what).
import numpy as np


class Measures:
    metrics = {"x": "a measure"}

    def __init__(self, group):
        self.kind = group.params.get("kind", "good")
        self.n = group.size
        self.group = group

    def control(self, frame, sensors, actuators, modes):
        ring = sensors["proximity"]
        self.sensors_seen = getattr(ring, "readings", ring)
        if self.kind == "setflags":
            self.sensors_seen.setflags(write=True)
        if self.kind == "complex":
            actuators["wheels"][:] = 0
            actuators["wheels"] = actuators["wheels"] + 1j

    def measure(self):
        if self.kind == "string":
            return {"x": "text"}
        if self.kind == "scalar":
            return {"x": 3.0}
        if self.kind == "shape":
            return {"x": np.zeros(self.n + 1)}
        if self.kind == "missing":
            return {}
        if self.kind == "resize":
            self.sensors_seen.resize((1,), refcheck=False)
        return {"x": np.zeros(self.n)}
