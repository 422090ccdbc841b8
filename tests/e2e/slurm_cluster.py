"""A real single-node Slurm cluster under a temporary folder, for tests.

    with SlurmCluster() as cluster:      # installs slurm-wlm and munge if missing (root)
        env = cluster.env                # SLURM_CONF pointing at the temporary slurm.conf
        ...

Starts munged, slurmctld and slurmd with every state, log, spool and pid path inside the folder,
and stops exactly the daemons it started (by pid), also when the test fails.
"""
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time

PACKAGES = ["slurm-wlm", "munge"]


def ensure_installed():
    if shutil.which("slurmctld") and shutil.which("munged") and shutil.which("sbatch"):
        return
    if os.geteuid() != 0:
        raise RuntimeError("slurm-wlm and munge are not installed and this is not root (apt-get needs root)")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(["apt-get", "update", "-qq"], check=True, env=env)
    subprocess.run(["apt-get", "install", "-y", "-qq", "--no-install-recommends"] + PACKAGES, check=True, env=env)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class SlurmCluster:
    def __init__(self, cpus=2, max_array_size=1001):
        self.cpus = cpus
        self.max_array_size = max_array_size
        self.processes = []
        self.logs_open = []

    def __enter__(self):
        ensure_installed()
        self.dir = tempfile.mkdtemp(prefix="sweep-slurm-")
        os.chmod(self.dir, 0o700)
        try:
            self._start()
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def path(self, *names):
        return os.path.join(self.dir, *names)

    def _start(self):
        for sub in ("munge", "state", "spool", "log"):
            os.makedirs(self.path(sub), mode=0o700)
        key = self.path("munge", "munge.key")
        subprocess.run(["mungekey", "--create", f"--keyfile={key}"], check=True)
        os.chmod(key, 0o600)
        self.munge_socket = self.path("munge", "munge.socket")
        self._daemon(["munged", "--foreground", f"--socket={self.munge_socket}", f"--key-file={key}",
                      f"--pid-file={self.path('munge', 'munged.pid')}", f"--log-file={self.path('log', 'munged.log')}",
                      f"--seed-file={self.path('munge', 'munged.seed')}", "--force"])
        self._wait_for(lambda: os.path.exists(self.munge_socket), "munged socket")

        ctld_port, slurmd_port = free_port(), free_port()
        conf = self.path("slurm.conf")
        with open(conf, "w") as f:
            f.write(f"""ClusterName=sweeptest
SlurmctldHost=localhost
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={self.munge_socket}
CredType=cred/munge
StateSaveLocation={self.path('state')}
SlurmdSpoolDir={self.path('spool')}
SlurmctldPidFile={self.path('slurmctld.pid')}
SlurmdPidFile={self.path('slurmd.pid')}
SlurmctldLogFile={self.path('log', 'slurmctld.log')}
SlurmdLogFile={self.path('log', 'slurmd.log')}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
MaxArraySize={self.max_array_size}
DependencyParameters=kill_invalid_depend
NodeName=localhost NodeAddr=127.0.0.1 CPUs={self.cpus} State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
""")
        self.env = dict(os.environ, SLURM_CONF=conf)
        self._daemon(["slurmctld", "-D", "-i", "-f", conf])
        self._wait_for(lambda: subprocess.run(["scontrol", "ping"], env=self.env, capture_output=True, text=True).stdout.find("UP") >= 0,
                       "slurmctld")
        self._daemon(["slurmd", "-D", "-N", "localhost", "-f", conf])
        self._wait_for(self._node_ready, "slurmd (node idle)")

    def _node_ready(self):
        out = subprocess.run(["sinfo", "-h", "-N", "-o", "%t"], env=self.env, capture_output=True, text=True).stdout.strip()
        return out in ("idle", "mix", "alloc")

    def _daemon(self, argv):
        log = open(self.path("log", os.path.basename(argv[0]) + ".out"), "w")
        self.logs_open.append(log)
        self.processes.append(subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, env=getattr(self, "env", None),
                                               start_new_session=True))

    def _wait_for(self, ready, what, timeout=60):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for p in self.processes:
                if p.poll() is not None:
                    raise RuntimeError(f"{p.args[0]} exited with {p.returncode} while waiting for {what}; logs in {self.path('log')}:\n"
                                       + self.logs())
            if ready():
                return
            time.sleep(0.25)
        raise RuntimeError(f"timed out waiting for {what}; logs:\n" + self.logs())

    def logs(self):
        text = ""
        for name in sorted(os.listdir(self.path("log"))):
            with open(self.path("log", name), errors="replace") as f:
                text += f"--- {name}\n" + f.read()[-3000:]
        return text

    def wait_job(self, job_id, timeout=300):
        """Waits until the job (and all of an array's tasks) left the queue; returns its final states."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            queued = subprocess.run(["squeue", "-h", "-j", str(job_id), "-o", "%T"], env=self.env, capture_output=True, text=True)
            if queued.returncode == 0 and not queued.stdout.strip():
                break
            time.sleep(0.5)
        else:
            raise RuntimeError(f"job {job_id} still queued after {timeout} s; logs:\n" + self.logs())
        shown = subprocess.run(["scontrol", "show", "job", str(job_id)], env=self.env, capture_output=True, text=True,
                               errors="replace").stdout  # paths in it may hold any byte
        return [w.split("=", 1)[1] for w in shown.split() if w.startswith("JobState=")]

    def __exit__(self, *exc):
        for p in reversed(self.processes):  # slurmd, slurmctld, munged: only what we started
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in reversed(self.processes):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        for log in self.logs_open:
            log.close()
        shutil.rmtree(self.dir, ignore_errors=True)
        return False
