"""A real one-node Slurm on 127.0.0.1 for tests: munged, slurmctld -D and
slurmd -D with a generated configuration in a temporary folder (free ports, no
systemd). Use as a context manager; every daemon it started is stopped and the
folder removed on leaving. env() is what Slurm's clients need (SLURM_CONF)."""
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time


def _die_with_parent():
    """In the child: SIGTERM when the test process dies, however it dies (a ctest time-out)."""
    import ctypes
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


class SlurmCluster:
    def __init__(self, cpus=2):
        self.cpus = cpus
        self.dir = tempfile.mkdtemp(prefix="ves-slurm-")
        self.procs = []

    def path(self, name):
        return os.path.join(self.dir, name)

    def env(self):
        env = dict(os.environ, SLURM_CONF=self.path("slurm.conf"))
        env.pop("DISPLAY", None)
        return env

    def __enter__(self):
        key = self.path("munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        socket_path = self.path("munge.socket")
        self._start(["munged", "--foreground", "--force", "--key-file", key, "--socket", socket_path,
                     "--pid-file", self.path("munged.pid"), "--log-file", self.path("munged.log"),
                     "--seed-file", self.path("munge.seed")], "munged")
        self._wait(lambda: os.path.exists(socket_path), "munged's socket")
        node = socket.gethostname().split(".")[0]
        conf = f"""ClusterName=ves-test
SlurmctldHost={node}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={socket_path}
StateSaveLocation={self.path("state")}
SlurmdSpoolDir={self.path("spool")}
SlurmctldPidFile={self.path("slurmctld.pid")}
SlurmdPidFile={self.path("slurmd.pid")}
SlurmctldLogFile={self.path("slurmctld.log")}
SlurmdLogFile={self.path("slurmd.log")}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
KillWait=10
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
NodeName={node} NodeAddr=127.0.0.1 CPUs={self.cpus} State=UNKNOWN
PartitionName=test Nodes={node} Default=YES MaxTime=INFINITE State=UP
"""
        os.makedirs(self.path("state"))
        os.makedirs(self.path("spool"))
        with open(self.path("slurm.conf"), "w") as f:
            f.write(conf)
        self._start(["slurmctld", "-D", "-i"], "slurmctld")
        self._start(["slurmd", "-D"], "slurmd")
        self._wait(self._node_idle, "the node to be idle in sinfo", timeout=60)
        return self

    def __exit__(self, *exc):
        subprocess.run(["scancel", "--user=root"], env=self.env(), capture_output=True)
        for p in reversed(self.procs):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in reversed(self.procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        shutil.rmtree(self.dir, ignore_errors=True)

    def squeue(self, job):
        """States of the job's tasks (one per array task), e.g. ['R', 'PD']."""
        r = subprocess.run(["squeue", "-h", "-r", "-j", str(job), "-o", "%t"], capture_output=True, text=True, env=self.env())
        return r.stdout.split() if r.returncode == 0 else []

    def log(self, name):
        try:
            return open(self.path(name)).read()
        except OSError:
            return ""

    def _start(self, argv, name):
        out = open(self.path(name + ".out"), "w")
        p = subprocess.Popen(argv, env=self.env(), stdout=out, stderr=subprocess.STDOUT, start_new_session=True,
                             preexec_fn=_die_with_parent)
        self.procs.append(p)

    def _node_idle(self):
        r = subprocess.run(["sinfo", "-h", "-o", "%t"], capture_output=True, text=True, env=self.env())
        return r.returncode == 0 and r.stdout.strip() in ("idle", "mix")

    def _wait(self, ready, what, timeout=30):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if ready():
                return
            for p in self.procs:
                if p.poll() is not None:
                    raise RuntimeError(f"{p.args[0]} exited ({p.returncode}): {self.log(os.path.basename(p.args[0]) + '.out')}"
                                       f"{self.log('slurmctld.log')[-2000:]}{self.log('slurmd.log')[-2000:]}")
            time.sleep(0.1)  # polling the daemon until it serves
        raise RuntimeError(f"timed out waiting for {what}: {self.log('slurmctld.log')[-2000:]} {self.log('slurmd.log')[-2000:]}")
