#!/usr/bin/python3
"""The read half of the scale benchmark: `sweep export` of a results file to CSV and
`sweep_results.load(path, columns=[two columns])`, each in its own process, with wall time and
peak RSS (/usr/bin/time's maximum resident set, which counts the damage check's forked child).

    measure_read(sweep_binary, results_path) -> [(step, wall_s, peak_rss_mb, note), ...]
    scripts/bench_scale_read.py SWEEP RESULTS.h5      prints the table

The figures depend on the machine's load; scripts/bench calls this on the 10^7-run study it builds.
"""
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py

ROOT = Path(__file__).resolve().parent.parent


def _timed(command):
    """(wall_s, peak_rss_mb) of one process run under /usr/bin/time -v."""
    result = subprocess.run(["/usr/bin/time", "-v"] + command, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)}: exit {result.returncode}\n{result.stderr[-2000:]}")
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", result.stderr).group(1))
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", result.stderr)
    hours, minutes, seconds = int(wall.group(1) or 0), int(wall.group(2)), float(wall.group(3))
    return hours * 3600 + minutes * 60 + seconds, rss_kb / 1024.0


def _two_columns(results_path):
    """Two float64 output columns (the first two in the file's order) and their bytes in memory."""
    with h5py.File(results_path, "r") as f:
        runs = f["runs"]
        names = [n for n in runs if runs[n].attrs.get("role", "") in ("output", b"output") and runs[n].dtype.kind == "f"][:2]
        size = sum(runs[n].shape[0] * runs[n].dtype.itemsize for n in names)
    return names, size


def measure_read(sweep_binary, results_path):
    rows = []
    with h5py.File(results_path, "r") as f:
        runs = f["runs/run_id"].shape[0]
        file_mb = os.path.getsize(results_path) / 2**20
    with tempfile.TemporaryDirectory(prefix="sweep-bench-read-") as tmp:
        csv = os.path.join(tmp, "all.csv")
        wall, rss = _timed([str(sweep_binary), "export", str(results_path), "-o", csv])
        rows.append(("export to CSV", wall, rss, f"{runs} runs, file {file_mb:.0f} MB, CSV {os.path.getsize(csv) / 2**20:.0f} MB"))
    names, size = _two_columns(results_path)
    python = "/usr/bin/python3"
    baseline = ("import sys; sys.path.insert(0, %r); import sweep_results, h5py, pandas, numpy" % str(ROOT / "scripts"))
    wall0, rss0 = _timed([python, "-c", baseline])
    load = baseline + "; df = sweep_results.load(%r, columns=%r); assert len(df) == %d" % (str(results_path), names, runs)
    wall, rss = _timed([python, "-c", load])
    rows.append(("python imports (baseline)", wall0, rss0, "h5py, pandas, numpy, sweep_results"))
    rows.append((f"load(columns=[2])", wall, rss,
                 f"{', '.join(names)}: {size / 2**20:.0f} MB of data; above the baseline {rss - rss0:.0f} MB = "
                 f"{(rss - rss0) * 2**20 / size:.2f}x the columns"))
    return rows


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    for step, wall, rss, note in measure_read(sys.argv[1], sys.argv[2]):
        print(f"| {step} | {wall:.2f} s | {rss:.0f} MB | {note} |")


if __name__ == "__main__":
    main()
