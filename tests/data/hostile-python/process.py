# Calls what would end or split the process (group.params["call"] says what).
import ctypes
import os
import signal


class Process:
    def __init__(self, group):
        self.call = group.params.get("call", "exit")

    def control(self, frame, sensors, actuators, modes):
        if frame < 3:
            return
        if self.call == "exit":
            os._exit(0)
        elif self.call == "fork":
            os.fork()
        elif self.call == "kill":
            os.kill(os.getpid(), signal.SIGKILL)
        elif self.call == "alarm":
            signal.alarm(1)
        elif self.call == "crash":
            ctypes.string_at(0)  # reads address 0: the process dies of SIGSEGV, no guard can stop it
