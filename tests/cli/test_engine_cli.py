#!/usr/bin/python3
"""The engine through its CLI: a 3 x 8 x 3 grid into HDF5, determinism across threads, failure
capture, series, export, info, plan of a 10^7-run grid, interruption."""
import glob
import json
import os
import resource
import signal
import subprocess
import time
import unittest

import h5py
import numpy as np

from support import TESTBIN, TempDirTest, run
import sweep_results

GRID = {
    "name": "osc-grid",
    "model": "oscillator",
    "description": "3 x 8 x 3 grid of damped oscillators",
    "base": {"x0_m": 0.02, "modes": 2},
    "axes": [
        {"param": "mass_kg", "values": [0.5, 1.0, 2.0]},
        {"param": "stiffness_n_per_m", "range": {"start": 100, "stop": 800, "step": 100}},
        {"param": "damping_ratio", "linspace": {"start": 0.0, "stop": 0.2, "num": 3}},
    ],
}


def data_columns(path):
    """Every /runs dataset but timings, as raw bytes: what must be bit-identical."""
    with h5py.File(path, "r") as f:
        out = {}
        for name, dataset in f["runs"].items():
            if dataset.attrs["role"] == "timing":
                continue
            out[name] = dataset[()].tobytes() if dataset.dtype.kind != "O" else list(dataset[()])
        for group in ("failures", "tables"):
            if group in f:
                f[group].visititems(lambda n, d: out.__setitem__(f"{group}/{n}", d[()].tobytes() if d.dtype.kind != "O" else list(d[()]))
                                    if isinstance(d, h5py.Dataset) else None)
        return out


class GridStudy(TempDirTest):
    def test_grid_lands_in_hdf5_readable_by_pandas(self):
        study = self.write_study("grid.json", GRID)
        out = self.path("grid.h5")
        r = run(["run", study, "-o", out, "-j", "2"], check=0)
        self.assertIn("72 runs: 72 ok, 0 flagged, 0 failed, 0 not run", r.stderr)

        df = sweep_results.load(out)
        self.assertEqual(len(df), 72)
        self.assertEqual(list(df["run_id"]), list(range(72)))
        units = df.attrs["units"]
        self.assertEqual(units["mass_kg"], "kg")
        self.assertEqual(units["stiffness_n_per_m"], "N/m")
        self.assertEqual(units["peak_displacement_m"], "m")
        self.assertEqual(units["mode_2_frequency_hz"], "Hz")
        self.assertEqual(units["wall_s"], "s")
        for run_id in (0, 1, 5, 23, 24, 47, 71):  # first axis slowest
            row = df.iloc[run_id]
            self.assertEqual(row["mass_kg"], [0.5, 1.0, 2.0][run_id // 24])
            self.assertEqual(row["stiffness_n_per_m"], 100.0 + 100.0 * ((run_id // 3) % 8))
            self.assertEqual(row["damping_ratio"], [0.0, 0.1, 0.2][run_id % 3])
        # physics of the test model: the natural frequency is sqrt(k/m)/(2 pi)
        expected = np.sqrt(df["stiffness_n_per_m"] / df["mass_kg"]) / (2 * np.pi)
        np.testing.assert_allclose(df["natural_frequency_hz"], expected, rtol=1e-14)
        self.assertTrue((df["status"] == 0).all())

        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["format"], "sweep-results")
            self.assertEqual(f.attrs["format_version"], 1)
            self.assertEqual(json.loads(f["study/json"][()]), GRID)
            with open(study) as s:
                self.assertEqual(f["study/source"][()].decode(), s.read())
            self.assertEqual(f["study"].attrs["run_count"], 72)
            self.assertEqual(f["study"].attrs["model"], "oscillator")
            self.assertEqual(len(f["study"].attrs["sha256"]), 64)
            prov = f["provenance"].attrs
            for key in ("sweep_version", "git_commit", "git_dirty", "compiler", "build_type", "cxx_flags", "eigen_version",
                        "tbb_version", "hdf5_version", "nlohmann_json_version", "host", "user", "command_line", "threads",
                        "shard", "started_utc", "finished_utc", "wall_s"):
                self.assertIn(key, prov, key)
            self.assertEqual(prov["threads"], 2)
            self.assertRegex(prov["git_commit"], r"^([0-9a-f]{40}|unknown)$")
            for name, dataset in f["runs"].items():
                self.assertEqual(dataset.shape, (72,), name)
                for attr in ("units", "role", "description"):
                    self.assertIn(attr, dataset.attrs, f"{name}.{attr}")
            # a pure numeric grid also lands as N-D tables with dimension scales
            peak = f["tables/oscillator/peak"]
            self.assertEqual(peak.shape, (3, 8, 3))
            np.testing.assert_array_equal(peak[()].ravel(), f["runs/peak_displacement_m"][()])
            self.assertEqual([d.label for d in peak.dims], ["", "", ""])
            self.assertEqual(list(peak.dims[1][0][()]), [100.0 * k for k in range(1, 9)])

    def test_tables_of_a_grid_larger_than_one_write_block(self):
        # 2 x 700 x 100 = 140 000 runs: the tables are written in slabs of <= 65 536 rows, here
        # split inside the second dimension (655 + 45 of its indices per value of the first). Its
        # journal (~11 MB) is over h5::in_memory_limit_bytes: the results file is written on disk,
        # where the small studies of the other tests are built in memory.
        study = self.write_study("big.json", {
            "name": "big-grid", "model": "oscillator", "base": {"t_end_s": 0.002, "dt_s": 0.001},
            "outputs": {"series": False}, "limits": {"max_runs": 200000},
            "axes": [{"param": "mass_kg", "values": [1.0, 2.0]},
                     {"param": "stiffness_n_per_m", "linspace": {"start": 100, "stop": 800, "num": 700}},
                     {"param": "x0_m", "linspace": {"start": 0.001, "stop": 0.1, "num": 100}}]})
        out = self.path("big.h5")
        run(["run", study, "-o", out, "-j", "2", "-q"], check=0)
        with h5py.File(out, "r") as f:
            peak = f["tables/oscillator/peak"]
            self.assertEqual(peak.shape, (2, 700, 100))
            runs = f["runs/peak_displacement_m"][()]
            self.assertEqual(len(np.unique(runs)), len(runs))  # every run's value distinct: a misplaced slab shows
            np.testing.assert_array_equal(peak[()].ravel(), runs)
            np.testing.assert_array_equal(f["tables/oscillator/frequency"][()].ravel(), f["runs/natural_frequency_hz"][()])
            np.testing.assert_array_equal(peak.dims[1][0][()], f["runs/stiffness_n_per_m"][()][:70000:100])
            np.testing.assert_array_equal(peak.dims[2][0][()], f["runs/x0_m"][()][:100])

    def test_two_threads_store_the_chunks_hdf5_would(self):
        # at -j2 the engine shuffles and deflates the columns' chunks itself (chunk_compressor):
        # the stored bytes, edge chunk included (5000 = 4096 + 904 rows), must be HDF5's own
        study = self.write_study("chunks.json", {
            "name": "chunks", "model": "oscillator", "base": {"t_end_s": 0.002, "dt_s": 0.001},
            "outputs": {"series": False},
            "axes": [{"param": "stiffness_n_per_m", "linspace": {"start": 100, "stop": 800, "num": 1000}},
                     {"param": "mass_kg", "values": [1.0, 1.5, 2.0, 2.5, 3.0]}]})
        run(["run", study, "-o", self.path("c1.h5"), "-j", "1", "-q"], check=0)
        run(["run", study, "-o", self.path("c2.h5"), "-j", "2", "-q"], check=0)
        compared = 0
        with h5py.File(self.path("c1.h5"), "r") as a, h5py.File(self.path("c2.h5"), "r") as b:
            for name, da in a["runs"].items():
                if da.attrs["role"] == "timing" or da.dtype.kind == "O":
                    continue
                db = b["runs"][name]
                self.assertEqual(da.chunks, (4096,), name)
                self.assertEqual(da.id.get_num_chunks(), 2, name)
                for k in range(2):
                    offset = da.id.get_chunk_info(k).chunk_offset
                    self.assertEqual(da.id.read_direct_chunk(offset), db.id.read_direct_chunk(offset), f"{name} chunk {k}")
                    compared += 1
        self.assertGreaterEqual(compared, 12)

    def test_one_and_two_threads_are_bit_identical(self):
        study = self.write_study("grid.json", dict(GRID, base={"x0_m": 0.02, "modes": 2, "fail_above_stiffness": 650}))
        run(["run", study, "-o", self.path("j1.h5"), "-j", "1", "-q"], check=1)
        run(["run", study, "-o", self.path("j2.h5"), "-j", "2", "-q"], check=1)
        a, b = data_columns(self.path("j1.h5")), data_columns(self.path("j2.h5"))
        self.assertEqual(sorted(a), sorted(b))
        self.assertIn("failures/message", a)
        for name in a:
            self.assertEqual(a[name], b[name], name)

    def test_a_run_that_throws_is_recorded_and_the_rest_complete(self):
        study = self.write_study("fail.json", dict(GRID, base={"x0_m": 0.02, "fail_above_stiffness": 650}))
        out = self.path("fail.h5")
        r = run(["run", study, "-o", out, "-j", "2"], check=1)
        self.assertIn("72 runs: 54 ok, 0 flagged, 18 failed, 0 not run", r.stderr)
        df = sweep_results.load(out)
        failed = df[df["status"] == 1]
        self.assertEqual(sorted(failed["stiffness_n_per_m"].unique()), [700.0, 800.0])
        self.assertTrue(failed["peak_displacement_m"].isna().all())
        self.assertTrue((df[df["status"] == 0]["peak_displacement_m"] > 0).all())
        with h5py.File(out, "r") as f:
            ids = list(f["failures/run_id"][()])
            self.assertEqual(ids, sorted(failed["run_id"]))
            self.assertEqual(f["failures/message"][0].decode(), "stiffness 700 N/m is above fail_above_stiffness")
            self.assertEqual(f["failures/outcome"][0].decode(), "error")
        info = run(["info", out, "--failures"], check=0).stdout
        self.assertIn("72 in this file of 72 in the study: 54 ok, 0 flagged, 18 failed, 0 not run", info)
        self.assertIn("failures (18 failed, 0 flagged; 2 distinct reasons)\n"
                      "  failed 9 runs (run 18-20, 42-44, 66-68) error: stiffness 700 N/m is above fail_above_stiffness\n"
                      "  failed 9 runs (run 21-23, 45-47, 69-71) error: stiffness 800 N/m is above fail_above_stiffness\n", info)

    def test_series_are_ragged_by_run(self):
        study = self.write_study("series.json", {"model": "oscillator", "base": {"t_end_s": 0.1, "dt_s": 0.01},
                                                 "axes": [{"param": "x0_m", "values": [0.01, 0.02, 0.03]}],
                                                 "outputs": {"series": True}})
        out = self.path("series.h5")
        run(["run", study, "-o", out, "-j", "2", "-q"], check=0)
        for run_id, x0 in enumerate([0.01, 0.02, 0.03]):
            x = sweep_results.series(out, "displacement_m", run_id)
            t = sweep_results.series(out, "time_s", run_id)
            self.assertEqual(len(x), 11)
            self.assertEqual(x[0], x0)
            np.testing.assert_allclose(t, np.linspace(0, 0.1, 11), atol=1e-15)
        with h5py.File(out, "r") as f:
            self.assertEqual(list(f["series/displacement_m/offsets"][()]), [0, 11, 22, 33])
            self.assertEqual(f["series/displacement_m"].attrs["units"], "m")

    def test_export_and_models(self):
        study = self.write_study("grid.json", GRID)
        out = self.path("grid.h5")
        run(["run", study, "-o", out, "-q"], check=0)
        csv = run(["export", out, "--columns", "run_id,mass_kg,natural_frequency_hz"], check=0).stdout.splitlines()
        self.assertEqual(csv[0], "run_id,mass_kg,natural_frequency_hz")
        self.assertEqual(len(csv), 73)
        self.assertEqual(csv[25].split(",")[:2], ["24", "1"])
        bad = run(["export", out, "--columns", "nope"], check=2)
        self.assertIn('no column "nope"', bad.stderr)
        listing = run(["models", "oscillator"], check=0).stdout
        self.assertIn("mass_kg  number  [kg]  default 1.0  > 0: mass", listing)
        self.assertIn("mode_{i}_frequency_hz [Hz]", listing)
        described = json.loads(run(["models", "oscillator", "--format", "json"], check=0).stdout)
        self.assertEqual(described["parameters"][0]["unit"], "kg")

    def test_sampled_axes_are_reproducible_across_threads_and_shards(self):
        for method in ("uniform", "sobol", "lhs"):
            study = self.write_study(f"{method}.json", {"model": "oscillator", "base": {"t_end_s": 0.05},
                                                        "axes": [{"param": "label", "values": ["a", "b"]},
                                                                 {"sample": {"method": method, "n": 30, "seed": 5,
                                                                             "params": {"mass_kg": [0.5, 2], "damping_ratio": [0, 0.3]}}}]})
            run(["run", study, "-o", self.path(f"{method}-j1.h5"), "-j", "1", "-q"], check=0)
            run(["run", study, "-o", self.path(f"{method}-j2.h5"), "-j", "2", "-q"], check=0)
            parts = []
            for k in range(3):
                parts.append(self.path(f"{method}-s{k}.h5"))
                run(["run", study, "-o", parts[-1], "--shard", f"{k}/3", "-q"], check=0)
            run(["merge", self.path(f"{method}-merged.h5")] + parts, check=0)
            reference = data_columns(self.path(f"{method}-j1.h5"))
            for other in ("j2", "merged"):
                self.assertEqual(reference, data_columns(self.path(f"{method}-{other}.h5")), f"{method} {other}")
            df = sweep_results.load(self.path(f"{method}-j1.h5"))
            self.assertEqual(len(df), 60)
            self.assertTrue(((df["mass_kg"] >= 0.5) & (df["mass_kg"] < 2)).all())
            self.assertEqual(df.attrs["units"]["mass_kg"], "kg")
            # the grid axis is slowest: both labels see the same 30 samples
            self.assertEqual(list(df["mass_kg"][:30]), list(df["mass_kg"][30:]))

    def test_progress_is_one_updating_line_on_a_terminal_and_decile_lines_otherwise(self):
        import pty
        study = self.write_study("p.json", {"model": "oscillator", "base": {"sleep_s": 0.1},
                                            "axes": [{"param": "x0_m", "linspace": {"start": 0.01, "stop": 0.1, "num": 40}}]})
        master, slave = pty.openpty()
        process = subprocess.Popen([TESTBIN, "run", study, "-o", self.path("tty.h5"), "-j", "2"], stdin=slave, stdout=slave,
                                   stderr=slave, close_fds=True)
        os.close(slave)
        output = b""
        while True:
            try:
                chunk = os.read(master, 4096)
            except OSError:
                break
            if not chunk:
                break
            output += chunk
        process.wait()
        os.close(master)
        text = output.decode()
        self.assertEqual(process.returncode, 0, text)
        self.assertIn("\r\x1b[K", text)  # redrawn in place
        self.assertIn("40/40 runs (100 %), 0 failed", text)
        self.assertRegex(text, r"runs/s, ETA \d+\.\d s")
        self.assertLessEqual(text.count("\n"), 3)  # the progress line, the summary: not a line per run
        piped = run(["run", study, "-o", self.path("pipe.h5"), "-j", "2"], check=0).stderr.splitlines()
        progress = [l for l in piped if "runs (" in l]
        # about every 10 % once the first second has passed (the study takes ~2 s at -j2)
        self.assertTrue(3 <= len(progress) <= 8, piped)
        self.assertTrue(progress[-1].startswith("sweep: 40/40 runs (100 %), 0 failed"))
        fast = self.write_study("fast.json", {"model": "oscillator", "axes": [{"param": "x0_m", "values": [0.1, 0.2]}]})
        self.assertEqual([l for l in run(["run", fast, "-o", self.path("fast.h5")], check=0).stderr.splitlines() if "runs (" in l], [])
        self.assertEqual(run(["run", study, "-o", self.path("quiet.h5"), "-q"], check=0).stderr, "")

    def test_existing_output_needs_force(self):
        study = self.write_study("grid.json", GRID)
        out = self.path("grid.h5")
        run(["run", study, "-o", out, "-q"], check=0)
        r = run(["run", study, "-o", out, "-q"], check=2)
        self.assertEqual(r.stderr, f"sweep: {out}: the output exists (pass --force to overwrite it)\n")
        run(["run", study, "-o", out, "-q", "--force"], check=0)

    def plan_with_peak_rss(self, study):
        start = time.monotonic()
        process = subprocess.Popen([TESTBIN, "plan", study, "--format", "json", "--limit", "3"], stdout=subprocess.PIPE, text=True)
        stdout = process.stdout.read()
        _, status, usage = os.wait4(process.pid, 0)
        self.assertEqual(os.waitstatus_to_exitcode(status), 0)
        return json.loads(stdout), usage.ru_maxrss, time.monotonic() - start

    def test_plan_of_ten_million_runs_allocates_nothing(self):
        big = self.write_study("big.json", {"model": "oscillator", "axes": [
            {"param": "mass_kg", "linspace": {"start": 1, "stop": 2, "num": 1000}},
            {"param": "stiffness_n_per_m", "linspace": {"start": 100, "stop": 200, "num": 100}},
            {"param": "damping_ratio", "linspace": {"start": 0, "stop": 0.5, "num": 100}}]})
        small = self.write_study("small.json", {"model": "oscillator", "axes": [{"param": "mass_kg", "values": [1, 2]}]})
        plan, big_rss_kib, elapsed = self.plan_with_peak_rss(big)
        _, small_rss_kib, _ = self.plan_with_peak_rss(small)
        self.assertEqual(plan["run_count"], 10_000_000)
        self.assertEqual([r["run_id"] for r in plan["runs"]], [0, 1, 2])
        self.assertEqual(plan["runs"][1]["values"], {"mass_kg": 1.0, "stiffness_n_per_m": 100.0, "damping_ratio": 0.5 / 99})
        self.assertEqual([a["size"] for a in plan["axes"]], [1000, 100, 100])
        # 10^7 runs materialised would cost >= 80 MB (one double each); the lazy plan costs what a
        # 2-run plan costs, give or take the 1200 axis values
        self.assertLess(big_rss_kib - small_rss_kib, 8 * 1024, "peak RSS difference in KiB")
        # (the planning time itself is a benchmark figure: scripts/bench, never a timed test)

    def test_an_axis_past_the_run_limit_is_refused_before_it_is_laid_out(self):
        # 10^8 design runs of 4 parameters would be 4 x 10^8 values (gigabytes) before the run limit
        # spoke: the axis is refused when its count is read, within a plain process's memory
        huge = self.write_study("huge.json", {"model": "oscillator", "axes": [{"saltelli": {
            "n": 16_000_000, "params": {"mass_kg": [1, 2], "x0_m": [0.01, 0.02], "damping_ratio": [0, 0.5], "t_end_s": [0.1, 1]}}}]})
        for command in (["plan", huge], ["run", huge, "-o", self.path("huge.h5"), "-q"]):
            process = subprocess.Popen([TESTBIN] + command, stderr=subprocess.PIPE, text=True)
            stderr = process.stderr.read()
            _, status, usage = os.wait4(process.pid, 0)
            self.assertEqual(os.waitstatus_to_exitcode(status), 2)
            self.assertEqual(stderr, f"sweep: {huge}: /axes/0/saltelli/n: the axis has 96000000 values, more than the study's "
                                     "limit of 10000000 runs (raise \"limits\": {\"max_runs\": N} or pass --force)\n")
            self.assertLess(usage.ru_maxrss, 100 * 1024, "peak RSS in KiB")
        self.assertFalse(os.path.exists(self.path("huge.h5")))
        # --force lifts the study's own limit
        small = self.write_study("small.json", {"model": "oscillator", "limits": {"max_runs": 3},
                                                "axes": [{"param": "mass_kg", "linspace": {"start": 1, "stop": 2, "num": 4}}]})
        run(["run", small, "-o", self.path("small.h5"), "-q"], check=2)
        run(["run", small, "-o", self.path("small.h5"), "-q", "--force"], check=0)
        with h5py.File(self.path("small.h5"), "r") as f:
            masses = f["runs/mass_kg"][()]
            self.assertEqual((len(masses), masses[0], masses[-1]), (4, 1.0, 2.0))

    def test_interrupt_keeps_the_journal_and_resume_completes(self):
        study = self.write_study("slow.json", {"model": "oscillator", "base": {"sleep_s": 0.1},
                                               "axes": [{"param": "x0_m", "linspace": {"start": 0.01, "stop": 0.1, "num": 20}}]})
        out = self.path("slow.h5")
        process = subprocess.Popen([TESTBIN, "run", study, "-o", out, "-j", "1", "-q"], stderr=subprocess.PIPE, text=True)
        # interrupt once a batch of runs is in the journal (a fixed sleep raced a slow start-up
        # under the sanitizers, before the signal handler was installed)
        deadline = time.monotonic() + 60
        while not glob.glob(out + ".partial/batch-*.h5") and time.monotonic() < deadline:
            time.sleep(0.05)
        process.send_signal(signal.SIGINT)
        _, stderr = process.communicate(timeout=60)
        self.assertEqual(process.returncode, 3, stderr)
        self.assertIn("--resume", stderr)
        self.assertFalse(os.path.exists(out), "the final file appears only complete")
        info = run(["info", out], check=0).stdout
        self.assertRegex(info, r"runs       \d+ of 20 done \(0 failed\)")
        done = int(info.split("runs       ")[1].split(" ")[0])
        self.assertGreater(done, 0)
        resumed = run(["run", study, "-o", out, "-j", "2", "-q", "--resume"], check=0)
        self.assertEqual(resumed.stderr, "")
        self.assertFalse(os.path.exists(out + ".partial"))
        run(["run", study, "-o", self.path("direct.h5"), "-j", "2", "-q", "--no-journal"], check=0)
        self.assertEqual(data_columns(out), data_columns(self.path("direct.h5")))
        with h5py.File(out, "r") as f:
            self.assertIn("sessions", f["provenance"].attrs)  # both invocations are on record
        again = run(["run", study, "-o", out, "--resume"], check=0)
        self.assertIn("complete already: nothing to resume", again.stderr)

if __name__ == "__main__":
    unittest.main()
