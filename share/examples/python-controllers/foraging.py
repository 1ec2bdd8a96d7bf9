# A simple forager for the foraging world, for the whole swarm at once:
# explore by diffusion (away from what the proximity ring sees), head for the
# light (the nest side) while carrying food, rest a while in the nest after a
# delivery. No probabilities and no messages: compare it with the C++
# `foraging` controller (ARGoS's footbot_foraging) on the same scenario.
import numpy as np


class Forager:
    modes = ("exploring", "returning", "resting")

    def __init__(self, group):
        self.rng = group.rng
        self.speed = float(group.params.get("speed", 0.1))  # m/s, the foot-bot's 10 cm/s
        self.rest_frames = int(group.params.get("rest", 50))
        prox = group.sensors["proximity"]
        self.px, self.py = np.cos(prox.angles), np.sin(prox.angles)
        light = group.sensors["light"]
        self.lx, self.ly = np.cos(light.angles), np.sin(light.angles)
        self.resting = np.zeros(group.size, dtype=np.int64)  # frames left to rest
        self.was_carrying = np.zeros(group.size, dtype=bool)

    def control(self, frame, sensors, actuators, modes):
        carrying = sensors["item"] > 0
        ground = sensors["ground"]
        in_nest = ((ground[:, 2:] > 0.25) & (ground[:, 2:] < 0.75)).all(axis=1)
        delivered = self.was_carrying & ~carrying
        self.resting[delivered] = self.rest_frames
        self.was_carrying = carrying

        # Away from obstacles; with food, toward the light as well.
        r = sensors["proximity"]
        away = -np.stack([r @ self.px, r @ self.py], axis=1)
        l = sensors["light"]
        toward_light = np.stack([l @ self.lx, l @ self.ly], axis=1)
        heading = np.where(np.linalg.norm(away, axis=1, keepdims=True) > 0.05, away, [[1.0, 0.0]])
        heading = heading + np.where(carrying[:, None], 2.0 * toward_light, 0.0)
        angle = np.arctan2(heading[:, 1], heading[:, 0])

        # Steer: both wheels ahead, the inner one slowed with the angle to turn.
        turn = np.clip(angle / (np.pi / 2), -1, 1)
        wheels = actuators["wheels"]
        wheels[:, 0] = self.speed * np.clip(1 - 2 * np.maximum(turn, 0), -1, 1)
        wheels[:, 1] = self.speed * np.clip(1 + 2 * np.minimum(turn, 0), -1, 1)
        resting = (self.resting > 0) & in_nest
        wheels[resting] = 0.0
        self.resting[resting] -= 1

        leds = actuators["leds"]
        leds[:] = [0, 1, 0]
        leds[carrying] = [0, 0, 1]
        leds[resting] = [1, 0, 0]
        modes[:] = np.where(resting, 2, np.where(carrying, 1, 0))

    def save(self):
        return {"resting": self.resting, "was_carrying": self.was_carrying}

    def load(self, saved):
        self.resting = saved["resting"]
        self.was_carrying = saved["was_carrying"]
