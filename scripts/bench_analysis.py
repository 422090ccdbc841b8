#!/usr/bin/python3
"""Wall time and peak memory of `sweep analyze` and `sweep summarize` on a results file.

    scripts/bench_analysis.py [--build DIR] [--runs N] [--keep]   (writes and measures a study)
    from bench_analysis import measure_analysis                    (another benchmark's own file)

measure_analysis(sweep_binary, results_path) -> [(step, wall_s, peak_rss_mb, note)]: summarize
with every statistic (percentiles take extra passes), by design.matrix when the file has one, and
analyze sobol|morris when its study has a saltelli or morris axis. The peak is ru_maxrss of the
process and its children as os.wait4 reports it, the child started with posix_spawn so that none
of Python's pages are counted; it includes the forked damage check every results-file reader runs
first (h5_vet.cpp), which reads the whole file once. The note gives the command's own peak (its
VmHWM, polled), which is what the streaming keeps flat.

Run as a script it writes an Ishigami Saltelli study of --runs runs (default 10^6), runs it, and
measures it: the figure of the README's "Performance" section.
"""
import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import h5py

ROOT = Path(__file__).resolve().parent.parent


def _own_peak_mb(pid):
    """VmHWM of a running process (its own high-water mark, children excluded), or None."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return None


def _measure(cmd):
    """(wall s, peak RSS MB with children, own peak RSS MB, exit code, stderr tail) of one command.
    The own peak is the process's VmHWM polled until it exits; with children it is ru_maxrss."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        t0 = time.perf_counter()
        pid = os.posix_spawn(cmd[0], cmd, os.environ, file_actions=[(os.POSIX_SPAWN_DUP2, out.fileno(), 1),
                                                                   (os.POSIX_SPAWN_DUP2, err.fileno(), 2)])
        own = 0.0
        while True:
            done, status, ru = os.wait4(pid, os.WNOHANG)
            if done:
                break
            own = max(own, _own_peak_mb(pid) or 0.0)
            time.sleep(0.02)
        wall = time.perf_counter() - t0
        err.seek(0)
        tail = err.read().decode(errors="replace").strip().splitlines()[-1:] or [""]
    return wall, ru.ru_maxrss / 1024.0, own, os.waitstatus_to_exitcode(status), tail[0]


def _columns(results_path):
    with h5py.File(results_path, "r") as f:
        runs = f["runs"]
        roles = {name: (d.attrs.get("role", b"") or b"") for name, d in runs.items()}
        roles = {k: (v.decode() if isinstance(v, bytes) else str(v)) for k, v in roles.items()}
        numeric = {name for name, d in runs.items() if d.dtype.kind in "fiu"}
        study = json.loads(f["study/json"][()].decode() if isinstance(f["study/json"][()], bytes) else f["study/json"][()])
        rows = runs["status"].shape[0]
    outputs = sorted(n for n, r in roles.items() if r == "output" and n in numeric)
    kinds = [k for axis in study.get("axes", []) for k in ("saltelli", "morris") if isinstance(axis, dict) and k in axis]
    return outputs, "design.matrix" in roles, kinds[0] if kinds else None, rows


def measure_analysis(sweep_binary, results_path):
    """[(step, wall_s, peak_rss_mb, note)] for summarize and, when designed for, analyze."""
    sweep_binary, results_path = str(sweep_binary), str(results_path)
    outputs, has_design_columns, design, rows = _columns(results_path)
    if not outputs:
        return [("summarize", float("nan"), float("nan"), f"skipped: {results_path} has no numeric output column")]
    of = outputs[0]
    steps = [("summarize (no grouping, count..p95)", [sweep_binary, "summarize", results_path, "--of", of, "--format", "csv"],
              f"{rows} rows, --of {of}, all default statistics")]
    if has_design_columns:
        steps.append(("summarize --by design.matrix", [sweep_binary, "summarize", results_path, "--by", "design.matrix", "--of", of,
                                                       "--stat", "count,mean,std,p50", "--format", "csv"], "string key column"))
    if design:
        method = "sobol" if design == "saltelli" else "morris"
        steps.append((f"analyze {method} (--bootstrap 200)", [sweep_binary, "analyze", method, results_path, "--output", of,
                                                              "--bootstrap", "200", "--format", "json"],
                      "writes /analysis into a copy renamed over the file"))
    result = []
    for step, cmd, note in steps:
        wall, peak, own, code, tail = _measure(cmd)
        note = f"{note}; own peak {own:.0f} MB (the rest is the damage check's child)" if code == 0 else f"exit {code}: {tail}"
        result.append((step, wall, peak, note))
    if not design:
        result.append(("analyze", float("nan"), float("nan"), "skipped: the study has no saltelli or morris axis"))
    return result


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default=str(ROOT / "build"))
    p.add_argument("--runs", type=int, default=1_000_000, help="about this many runs (a multiple of 5)")
    p.add_argument("--keep", action="store_true", help="keep the results file")
    args = p.parse_args()
    sweep = str(Path(args.build) / "sweep")
    work = Path(tempfile.mkdtemp(prefix="sweep-bench-analysis-"))
    study = {"name": "ishigami-bench", "model": "ishigami", "limits": {"max_runs": 100_000_000},
             "axes": [{"saltelli": {"n": args.runs // 5, "params": {f"x{i}": [-3.141592653589793, 3.141592653589793] for i in (1, 2, 3)}}}]}
    (work / "study.json").write_text(json.dumps(study))
    out = work / "out.h5"
    wall, peak, own, code, tail = _measure([sweep, "run", str(work / "study.json"), "-o", str(out), "-j", "2", "--quiet", "--force"])
    if code != 0:
        sys.exit(f"bench_analysis: sweep run failed ({code}): {tail}")
    print(f"| step | wall s | peak RSS MB | note |\n|---|---|---|---|")
    print(f"| sweep run ({args.runs // 5 * 5} runs, -j2) | {wall:.1f} | {peak:.0f} | file {out.stat().st_size / 1e6:.0f} MB |")
    for step, w, m, note in measure_analysis(sweep, out):
        print(f"| {step} | {w:.2f} | {m:.0f} | {note} |")
    if not args.keep:
        out.unlink()


if __name__ == "__main__":
    main()
