# A random-search builder for the construction world, one call a frame for
# all the agents: wander until a free block is seen, go and pick it up;
# wander carrying it until the structure is seen, go to it, and ask to attach
# the block wherever it touches. The world judges every request as it judges
# the C++ builder's (reach, the shape, Communicating Blocks' side states), so
# blocks go only where the rules allow; no perimeter following, so it is slow.
import numpy as np


class RandomBuilder:
    modes = ("searching", "fetching", "carrying", "approaching")

    def __init__(self, group):
        self.rng = group.rng  # seeded from the run: the same walk for the same seed
        self.speed = float(group.params.get("speed", 4))      # ft/s
        self.wobble = float(group.params.get("wobble", 2.0))  # rad/s of the walk's random turning
        self.dt = group.timestep
        self.walk = self.rng.uniform(-np.pi, np.pi, group.size)  # each agent's direction of travel

    def control(self, frame, sensors, actuators, modes):
        me, block, site, rays = sensors["position"], sensors["block"], sensors["site"], sensors["perimeter"]
        grip, drive = actuators["gripper"], actuators["drive"]
        n = len(self.walk)
        carrying = grip.carried >= 0
        fetching = ~carrying & (block.detected > 0)
        approaching = carrying & (site.detected > 0)

        # The nearest thing the perimeter rays touch, and which of its faces.
        nearest = np.argmin(rays.distance, axis=1)
        rows = np.arange(n)
        touching = np.isfinite(rays.distance[rows, nearest])
        toward = rays.direction[rows, nearest]  # the ray's direction: it hits the face opposite
        face = np.where(np.abs(toward[:, 0]) >= np.abs(toward[:, 1]),
                        np.where(toward[:, 0] > 0, 2, 0),   # heading east hits a west face
                        np.where(toward[:, 1] > 0, 3, 1))   # heading north hits a south face

        # Wander: turn a little at random, and turn back from whatever blocks the way.
        self.walk += self.rng.normal(0.0, self.wobble * np.sqrt(self.dt), n)
        bounce = touching & ~fetching & ~approaching
        self.walk[bounce] += np.pi + self.rng.uniform(-1, 1, int(bounce.sum()))
        goal = np.stack([np.cos(self.walk), np.sin(self.walk)], axis=1)
        target = np.where(fetching[:, None], block.position, site.position)
        seeking = fetching | approaching
        to = target - me.position
        length = np.maximum(np.linalg.norm(to, axis=1, keepdims=True), 1e-9)
        direction = np.where(seeking[:, None], to / length, goal)

        # World-frame direction into the body frame (x ahead, y to the left).
        c, s = np.cos(me.heading), np.sin(me.heading)
        drive[:, 0] = self.speed * (direction[:, 0] * c + direction[:, 1] * s)
        drive[:, 1] = self.speed * (-direction[:, 0] * s + direction[:, 1] * c)
        drive[:, 2] = 0.0

        grip.pick[fetching] = block.entity[fetching]
        attach = carrying & touching
        grip.attach[attach, 0] = rays.entity[rows, nearest][attach]
        grip.attach[attach, 1] = face[attach]

        modes[:] = np.where(carrying, np.where(approaching, 3, 2), np.where(fetching, 1, 0))

    def save(self):
        return {"walk": self.walk}

    def load(self, saved):
        self.walk = saved["walk"]
