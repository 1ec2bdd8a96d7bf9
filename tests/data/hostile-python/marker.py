# Leaves a file beside itself when it runs: a test sees whether VES ran it.
import os

with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "RAN-" + os.path.basename(__file__)), "w") as f:
    f.write("ran\n")


class Marker:
    def control(self, frame, sensors, actuators, modes):
        pass

    def save(self):
        return {}

    def load(self, saved):
        pass
