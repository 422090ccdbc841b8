#!/usr/bin/python3
"""The engine's overhead per `command` run, beyond the program itself.

Times `sweep run -j1` of a study of N runs of /bin/echo (its stdout's last line is the one declared
output) and of a 1-run study (sweep's fixed cost: start, validation, HDF5), so that
    per run = (T(N) - T(1)) / (N - 1),
and, as the program's own cost, N posix_spawn + waitpid of the same /bin/echo from this script with
stdout to a file. The difference is what the model adds per run: the work folder (create, remove),
the input file, the placeholders, the spawn in a process group, the pidfd wait, the output parsing
and the engine's share (queue, journal, results row).

    models/command/bench/overhead.py [--sweep build/sweep] [--runs 2000] [--repeat 3]
"""
import argparse
import json
import os
import subprocess
import tempfile
import time


def study(runs):
    return {"model": "command",
            "base": {"command": {"argv": ["/bin/echo", "{x}"], "input": {"json": "input.json"}, "outputs": {"stdout": "last_line"},
                                 "declare": {"outputs": [{"name": "echoed", "unit": "1"}]}}, "x": 0.0},
            "axes": [{"param": "x", "linspace": {"start": 0.0, "stop": 1.0, "num": runs}}]}


def time_sweep(sweep, folder, runs, repeat):
    path = os.path.join(folder, f"s{runs}.json")
    with open(path, "w") as f:
        json.dump(study(runs), f)
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run([sweep, "run", path, "-o", os.path.join(folder, f"s{runs}.h5"), "-j", "1", "-q", "--force"], check=True,
                       env=dict(os.environ, SWEEP_COMMAND_WORKDIRS=os.path.join(folder, "work")))
        best = min(best, time.perf_counter() - start)
    return best


def time_spawns(folder, runs, repeat):
    best = float("inf")
    out = os.path.join(folder, "stdout.txt")
    for _ in range(repeat):
        start = time.perf_counter()
        for i in range(runs):
            fd = os.open(out, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
            pid = os.posix_spawn("/bin/echo", ["/bin/echo", str(i / runs)], {"PATH": "/usr/bin:/bin"}, file_actions=[(os.POSIX_SPAWN_DUP2, fd, 1)])
            os.waitpid(pid, 0)
            os.close(fd)
        best = min(best, time.perf_counter() - start)
    return best / runs


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sweep", default=os.path.join(os.path.dirname(__file__), "..", "..", "..", "build", "sweep"))
    parser.add_argument("--runs", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="sweep-command-bench-") as folder:
        fixed = time_sweep(args.sweep, folder, 1, args.repeat)
        many = time_sweep(args.sweep, folder, args.runs, args.repeat)
        spawn = time_spawns(folder, args.runs, args.repeat)
    per_run = (many - fixed) / (args.runs - 1)
    print(f"sweep, {args.runs} runs at -j1: {many:.3f} s; 1 run: {fixed:.3f} s")
    print(f"per command run: {per_run * 1e6:.0f} us; bare spawn+wait of /bin/echo: {spawn * 1e6:.0f} us")
    print(f"engine overhead per run beyond the process: {(per_run - spawn) * 1e6:.0f} us")


if __name__ == "__main__":
    main()
