#!/usr/bin/python3
"""sweep merge at scale: parts named by a folder or an @LIST file, every part's provenance kept in
/provenance/parts and summed by `sweep info`, the checks (each run_id exactly once) whatever the
way the parts are named, and `plan`'s size estimate counting the series."""
import json
import os
import re
import unittest

import h5py

from support import TempDirTest, run
from test_engine_cli import GRID, data_columns

SHARDS = 6


class MergeParts(TempDirTest):
    def setUp(self):
        super().setUp()
        self.study = self.write_study("grid.json", dict(GRID, base={"x0_m": 0.02, "modes": 2, "fail_above_stiffness": 650,
                                                                   "t_end_s": 0.05, "dt_s": 0.01},
                                                        outputs={"series": True}))
        run(["run", self.study, "-o", self.path("whole.h5"), "-q"], check=1)
        os.mkdir(self.path("parts"))
        self.parts = []
        for k in range(SHARDS):
            part = self.path(f"parts/part-{k}-of-{SHARDS}.h5")
            run(["run", self.study, "-o", part, "--shard", f"{k}/{SHARDS}", "-q"], check=1)
            self.parts.append(part)

    def assert_same_as_one_run(self, merged):
        a, b = data_columns(self.path("whole.h5")), data_columns(merged)
        self.assertEqual(sorted(a), sorted(b))
        for name in a:
            self.assertEqual(a[name], b[name], name)
        with h5py.File(merged, "r") as m, h5py.File(self.path("whole.h5"), "r") as w:
            for name in ("time_s", "displacement_m"):
                self.assertEqual(m[f"series/{name}/values"][()].tobytes(), w[f"series/{name}/values"][()].tobytes())
                self.assertEqual(list(m[f"series/{name}/offsets"][()]), list(w[f"series/{name}/offsets"][()]))

    def test_a_folder_of_parts_merges_like_one_run(self):
        # what is not a part is left out: hidden files, other extensions, folders
        with open(self.path("parts/.part-0-of-6.h5.tmp-1-0"), "w") as f:
            f.write("not HDF5")
        with open(self.path("parts/notes.txt"), "w") as f:
            f.write("not a part")
        os.mkdir(self.path("parts/part-9.h5.journal"))
        r = run(["merge", self.path("m.h5"), self.path("parts")], check=0)
        self.assertEqual(r.stderr, f"sweep: merged {SHARDS} parts into {self.path('m.h5')}: 72 runs\n")
        self.assert_same_as_one_run(self.path("m.h5"))

    def test_an_at_list_of_parts_merges_like_one_run(self):
        with open(self.path("parts.list"), "w") as f:
            f.write("\n".join(reversed(self.parts)) + "\n\n")  # any order; blank lines skipped
        run(["merge", self.path("m.h5"), "@" + self.path("parts.list")], check=0)
        self.assert_same_as_one_run(self.path("m.h5"))
        # relative names are of the list's folder, wherever the merge runs
        with open(self.path("parts/relative.list"), "w") as f:
            f.write("".join(os.path.basename(p) + "\n" for p in self.parts))
        run(["merge", self.path("m2.h5"), "@parts/relative.list"], cwd=self.dir, check=0)
        self.assert_same_as_one_run(self.path("m2.h5"))

    def test_the_parts_provenance_is_kept_and_summed_by_info(self):
        run(["merge", self.path("m.h5"), self.path("parts")], check=0)
        with h5py.File(self.path("m.h5"), "r") as m:
            self.assertEqual(int(m["provenance"].attrs["merged_parts"]), SHARDS)
            parts = m["provenance/parts"]
            self.assertEqual(sorted(parts.keys(), key=int), [str(k) for k in range(SHARDS)])
            wall = 0.0
            for k in range(SHARDS):
                attrs = parts[str(k)].attrs
                self.assertEqual(attrs["file"], self.parts[k])  # the folder's files in name order
                self.assertEqual(attrs["shard"], f"{k}/{SHARDS}")
                for key in ("host", "started_utc", "finished_utc", "command_line", "sweep_version"):
                    self.assertTrue(attrs[key], key)
                self.assertIn(f"--shard {k}/{SHARDS}", attrs["command_line"])
                self.assertGreaterEqual(int(attrs["threads"]), 1)
                wall = max(wall, float(attrs["wall_s"]))
            slowest = max(range(SHARDS), key=lambda k: float(parts[str(k)].attrs["wall_s"]))
            host = parts["0"].attrs["host"]
            cpu = sum(float(parts[str(k)].attrs["wall_s"]) * int(parts[str(k)].attrs["threads"]) for k in range(SHARDS))
            first = min(parts[str(k)].attrs["started_utc"] for k in range(SHARDS))
            last = max(parts[str(k)].attrs["finished_utc"] for k in range(SHARDS))
        out = run(["info", self.path("m.h5")], check=0).stdout
        self.assertNotIn("?", out.split("columns (")[0].replace("(sha256", ""))
        line = next(l for l in out.splitlines() if l.startswith("parts "))
        def human(s):  # as sweep info prints a duration
            return f"{s * 1e3:.2g} ms" if s < 0.05 else f"{s:.1f} s" if s < 10 else f"{round(s)} s"
        self.assertEqual(line, f"parts      {SHARDS} parts on 1 host ({host}), {first} .. {last}; total CPU {human(cpu)} (wall x threads); "
                               f"slowest part {slowest} (shard {slowest}/{SHARDS}) {human(wall)} on {host}")
        self.assertRegex(out, r"\nprovenance merged by \S+@\S+ at \d{4}-\d\d-\d\dT")

    def test_a_missing_or_repeated_run_is_refused_however_the_parts_are_named(self):
        os.remove(self.parts[5])
        r = run(["merge", self.path("m.h5"), self.path("parts")], check=2)
        self.assertEqual(r.stderr, "sweep: no part holds shard 5 of 6 (12 of 72 runs): run it with sweep run STUDY --shard 5/6\n")
        with open(self.path("parts.list"), "w") as f:
            f.write("\n".join(self.parts[:5] + [self.parts[1]]) + "\n")
        r = run(["merge", self.path("m.h5"), "@" + self.path("parts.list")], check=2)
        self.assertTrue(r.stderr.startswith("sweep: 12 run_ids appear in more than one part: 1, 7, 13, 19"), r.stderr)
        self.assertFalse(os.path.exists(self.path("m.h5")))

    def test_empty_folders_and_lists_are_refused(self):
        os.mkdir(self.path("empty"))
        r = run(["merge", self.path("m.h5"), self.path("empty")], check=2)
        self.assertEqual(r.stderr, f"sweep: {self.path('empty')}: holds no results files (*.h5) to merge\n")
        open(self.path("empty.list"), "w").close()
        r = run(["merge", self.path("m.h5"), "@" + self.path("empty.list")], check=2)
        self.assertEqual(r.stderr, f"sweep: {self.path('empty.list')}: names no parts to merge\n")
        r = run(["merge", self.path("m.h5"), "@" + self.path("absent.list")], check=2)
        self.assertEqual(r.stderr, f"sweep: {self.path('absent.list')}: cannot read this list of parts\n")


class SeriesSizeEstimate(TempDirTest):
    def test_the_estimate_counts_series_within_30_percent(self):
        base = {"x0_m": 0.02, "modes": 2, "t_end_s": 0.4, "dt_s": 0.001}
        grid = dict(GRID, base=base, axes=GRID["axes"] + [{"param": "x0_m", "linspace": {"start": 0.01, "stop": 0.05, "num": 5}}])
        scalars = self.write_study("scalars.json", grid)
        series = self.write_study("series.json", dict(grid, outputs={"series": True}))
        estimate = {}
        for name, study in (("scalars", scalars), ("series", series)):
            plan = json.loads(run(["plan", study, "--format", "json"], check=0).stdout)
            estimate[name] = plan["estimated_output_bytes"]
        run(["run", series, "-o", self.path("series.h5"), "-q"], check=0)
        real = os.path.getsize(self.path("series.h5"))
        self.assertGreater(real, 4 * estimate["scalars"], (estimate, real))  # the histories are most of the file
        self.assertLess(abs(estimate["series"] - real) / real, 0.30, (estimate, real))
        text = run(["plan", series], check=0).stdout
        self.assertRegex(text, r"\n360 runs; estimated output \d+\.\d MB \(uncompressed; series as compressed in trial runs\)\n")
        # the limit sees the series: a study whose histories exceed it is refused before it runs
        limited = self.write_study("limited.json", dict(grid, outputs={"series": True},
                                                        limits={"max_output_bytes": estimate["scalars"] * 2}))
        r = run(["run", limited, "-o", self.path("limited.h5"), "-q"], check=2)
        self.assertIn(f"the results would take about {estimate['series']} bytes, more than the limit of", r.stderr)
        self.assertFalse(os.path.exists(self.path("limited.h5")))


if __name__ == "__main__":
    unittest.main()
