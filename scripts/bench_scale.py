#!/usr/bin/python3
"""The scale benchmark (scripts/bench --scale): a big oscillator study cut into many shards, then
`sweep merge` and `sweep info`, each measured for wall time and peak RSS, and the merged file's bytes
per run. Also a 10^4-run study in 1000 parts (the merge's memory and time targets) and, with
--many-parts, a 10^7-run study in 10^4 parts.

  scripts/bench_scale.py [--build DIR] [--runs N] [--shards S] [--many-parts P] [--quick] [--output FILE]

The table goes to --output (default: a file in the system's temp folder, outside the repository);
with --output results/benchmarks.md it replaces that file's "## Scale" section. Hooks: if
scripts/bench_scale_read.py exists, its measure_read(sweep_binary, results_path) adds rows, and so
does scripts/bench_analysis.py's measure_analysis(sweep_binary, results_path); each returns a list
of (step, wall_s, peak_rss_mb, note). Not run by ctest: it takes minutes (the 10^7-run study about
an hour of shard runs on two cores).
"""
import argparse
import concurrent.futures
import importlib.util
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCALE_HEADER = "## Scale"


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default=os.environ.get("SWEEP_BUILD_DIR", "build"), help="build directory")
    p.add_argument("--runs", type=int, default=10_000_000, help="runs of the big study")
    p.add_argument("--shards", type=int, default=1000, help="shards of the big study")
    p.add_argument("--many-parts", type=int, default=0, help="also merge a --runs study cut into this many parts (e.g. 10000)")
    p.add_argument("--jobs", type=int, default=2, help="shard runs at a time")
    p.add_argument("--reps", type=int, default=5, help="repetitions of the 10^4-run study's merge and info (median)")
    p.add_argument("--quick", action="store_true", help="10^5 runs in 100 shards (a smoke run, not the figures)")
    p.add_argument("--output", default=os.path.join(tempfile.gettempdir(), "sweep-bench-scale.md"))
    return p.parse_args(argv)


def run_measured(argv, **kwargs):
    """Wall s, peak RSS (MB) and CPU s (user + sys) of one command, from wait4 (which includes the
    children it waited for): on a shared machine the CPU time is what an idle one would take."""
    start = time.monotonic()
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, **kwargs)
    err = p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - start
    if p.returncode not in (0, 1):
        sys.exit(f"bench_scale: {' '.join(map(str, argv))} failed ({p.returncode}): {err.decode(errors='replace')}")
    return wall, usage.ru_maxrss / 1024.0, usage.ru_utime + usage.ru_stime


def write_study(path, runs):
    """An oscillator study of `runs` runs (a grid of two axes), two time steps a run."""
    a = 1
    while a * a < runs:
        a *= 10
    a = min(a, runs)
    b = runs // a
    assert a * b == runs, "runs must be a power of ten"
    study = {"name": f"scale-{runs}", "model": "oscillator", "base": {"t_end_s": 0.002, "dt_s": 0.001, "modes": 1},
             "axes": [{"param": "x0_m", "linspace": {"start": 0.01, "stop": 0.02, "num": a}},
                      {"param": "damping_ratio", "linspace": {"start": 0.01, "stop": 0.2, "num": b}}],
             "limits": {"max_runs": runs}}
    path.write_text(json.dumps(study))
    return path


def run_shards(testbin, study, parts, shards, jobs):
    """Every shard into parts/; (wall s, the largest shard's peak RSS MB, CPU s of all)."""
    parts.mkdir(parents=True, exist_ok=True)

    def one(k):
        return run_measured([str(testbin), "run", str(study), "-o", str(parts / f"part-{k:05d}-of-{shards}.h5"),
                             "--shard", f"{k}/{shards}", "--no-journal", "-q", "-j1"])

    start = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(one, range(shards)))
    return time.monotonic() - start, max(r[1] for r in results), sum(r[2] for r in results)


def median_of(reps, argv):
    """Median wall and CPU s, and the largest peak RSS, of `reps` runs of one command."""
    results = [run_measured(argv) for _ in range(reps)]
    middle = lambda values: sorted(values)[len(values) // 2]
    return middle([r[0] for r in results]), max(r[1] for r in results), middle([r[2] for r in results])


def scale_case(testbin, work, runs, shards, jobs, rows, reps=1):
    """Shards, merge, info of one study; the merged file's path."""
    label = f"10^{len(str(runs)) - 1} runs" if str(runs).strip("0") == "1" else f"{runs} runs"
    study = write_study(work / f"scale-{runs}.json", runs)
    parts = work / f"parts-{runs}-{shards}"
    wall, rss, cpu = run_shards(testbin, study, parts, shards, jobs)
    rows.append((f"`sweep run --shard K/{shards}` x {shards} ({jobs} at a time)", label, wall, cpu, rss, "largest shard's peak RSS"))
    merged = work / f"merged-{runs}-{shards}.h5"
    wall, rss, cpu = median_of(reps, [str(testbin), "merge", str(merged), str(parts), "--force", "-q"])
    size = merged.stat().st_size
    rows.append((f"`sweep merge` of {shards} parts (a folder)", label, wall, cpu, rss,
                 f"{size / runs:.1f} bytes per run; median of {reps}"))
    wall, rss, cpu = median_of(reps, [str(testbin), "info", str(merged)])
    rows.append(("`sweep info` of the merged file", label, wall, cpu, rss, f"median of {reps}"))
    shutil.rmtree(parts)
    return merged


def hook_rows(name, function, testbin, merged):
    path = ROOT / "scripts" / f"{name}.py"
    if not path.exists():
        return []
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return [(step, "", wall, None, rss, note) for step, wall, rss, note in getattr(module, function)(str(testbin), str(merged))]


def table(rows):
    lines = ["| step | study | wall s | CPU s | peak RSS MB | note |", "|---|---|---|---|---|---|"]
    for step, study, wall, cpu, rss, note in rows:
        lines.append(f"| {step} | {study} | {wall:.2f} | {'' if cpu is None else f'{cpu:.2f}'} | {rss:.0f} | {note} |")
    return "\n".join(lines)


def machine_line():
    cpu = next((l.split(":", 1)[1].strip() for l in Path("/proc/cpuinfo").read_text().splitlines() if l.startswith("model name")),
               "unknown")
    load = " ".join(Path("/proc/loadavg").read_text().split()[:3])
    return f"{os.cpu_count()} cores ({cpu}), kernel {platform.release()}, load average at the start {load}"


def write_output(path, text):
    path = Path(path)
    if path.exists() and SCALE_HEADER in path.read_text():
        old = path.read_text()
        start = old.index(SCALE_HEADER)
        end = old.find("\n## ", start + len(SCALE_HEADER))
        path.write_text(old[:start] + text + ("\n" + old[end + 1:] if end >= 0 else ""))
    elif path.exists() and path.resolve() == (ROOT / "results" / "benchmarks.md").resolve():
        path.write_text(path.read_text().rstrip("\n") + "\n\n" + text)
    else:
        path.write_text(text)


def main(argv=None):
    args = parse_args(argv)
    build = Path(args.build) if Path(args.build).is_absolute() else ROOT / args.build
    testbin = build / "sweep-testbin"
    if not testbin.exists():
        sys.exit(f"bench_scale: {testbin} not found (build it: cmake --build {build} --target sweep-testbin)")
    runs, shards = (100_000, 100) if args.quick else (args.runs, args.shards)
    work = Path(tempfile.mkdtemp(prefix="sweep-bench-scale-"))
    head = machine_line()
    rows = []
    try:
        scale_case(testbin, work, 10_000, 100 if args.quick else 1000, args.jobs, rows, reps=args.reps)
        merged = scale_case(testbin, work, runs, shards, args.jobs, rows)
        if args.many_parts:
            scale_case(testbin, work, runs, args.many_parts, args.jobs, rows)
        rows += hook_rows("bench_scale_read", "measure_read", testbin, merged)
        rows += hook_rows("bench_analysis", "measure_analysis", testbin, merged)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    text = (f"{SCALE_HEADER}\n\nscripts/bench --scale: oscillator studies (two time steps a run) cut into shards, then merged "
            f"and summarised. Peak RSS from wait4 of each command. {head}.\n\n{table(rows)}\n")
    write_output(args.output, text)
    print(text)
    print(f"written to {args.output}")


if __name__ == "__main__":
    main()
