# A control() that never returns.
class Forever:
    def control(self, frame, sensors, actuators, modes):
        while True:
            pass
