# Prints at import and every frame: none of it may reach VES's standard output.
print("printed at import")


class Prints:
    def control(self, frame, sensors, actuators, modes):
        print("printed in frame", frame)
