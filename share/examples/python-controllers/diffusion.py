# ARGoS's foot-bot diffusion for a whole group at once: the C++ `diffusion`
# controller's rule on NumPy arrays, one call a frame for all the robots.
# The sums run ray by ray, as the C++ loop does, and an angle at the cone's
# very edge is decided by the same atan2 as C++'s (NumPy's differs from the C
# library's by a unit in the last place there, and the ring's first ray lies
# exactly on the edge), so both controllers drive the robots identically.
import math

import numpy as np


class Diffusion:
    modes = ("straight", "turn")  # what modes[i] = 0 or 1 means
    metrics = {"turning": "turning away from an obstacle this frame (share of robots)"}

    def __init__(self, group):
        ring = group.sensors["proximity"]
        self.dx, self.dy = ring.directions[:, 0], ring.directions[:, 1]
        self.alpha = float(group.params.get("alpha", 7.5)) * np.pi / 180  # as the C++ controller rounds it
        self.delta = float(group.params.get("delta", 0.1))
        self.speed = float(group.params.get("velocity", 0.05))
        self.turning = np.zeros(group.size, dtype=bool)

    def control(self, frame, sensors, actuators, modes):
        r = sensors["proximity"]  # (N, 24), 0 (nothing) to 1 (touching)
        x = np.zeros(len(r))
        y = np.zeros(len(r))
        for k in range(r.shape[1]):
            x += self.dx[k] * r[:, k]
            y += self.dy[k] * r[:, k]
        x *= 1.0 / r.shape[1]
        y *= 1.0 / r.shape[1]
        angle = np.arctan2(y, x)
        for i in np.flatnonzero(np.abs(np.abs(angle) - self.alpha) < 1e-9):
            angle[i] = math.atan2(y[i], x[i])
        turn = (np.abs(angle) > self.alpha) | (np.sqrt(x * x + y * y) >= self.delta)
        wheels = actuators["wheels"]  # (N, 2) left, right; written in place
        wheels[:] = self.speed
        wheels[turn & (angle > 0), 1] = 0  # obstacle on the left: stop the right wheel
        wheels[turn & (angle <= 0), 0] = 0
        self.turning = turn
        modes[:] = turn

    def measure(self):
        return {"turning": self.turning.astype(float)}

    # Nothing else is kept between frames: a checkpoint needs only this.
    def save(self):
        return {"turning": self.turning}

    def load(self, saved):
        self.turning = saved["turning"]
