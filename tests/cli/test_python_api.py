#!/usr/bin/python3
"""scripts/sweep_results.py: load() and series() on a real results file, and their errors."""
import unittest

from support import TempDirTest, run
import sweep_results


class PythonApi(TempDirTest):
    def test_load_and_series(self):
        study = self.write_study("s.json", {"model": "oscillator", "base": {"t_end_s": 0.05, "dt_s": 0.01, "modes": 3},
                                            "axes": [{"param": "label", "values": ["a", "b"]},
                                                     {"param": "mass_kg", "values": [1, 4]}],
                                            "outputs": {"series": True}})
        out = self.path("s.h5")
        run(["run", study, "-o", out, "-q", "--shard", "1/2"], check=0)
        df = sweep_results.load(out)
        self.assertEqual(list(df["run_id"]), [1, 3])
        self.assertEqual(list(df["label"]), ["a", "b"])
        self.assertEqual(df.attrs["model"], "oscillator")
        self.assertEqual(df.attrs["units"]["mode_3_frequency_hz"], "Hz")
        self.assertEqual(df.attrs["study"]["base"]["modes"], 3)
        self.assertEqual(list(df.columns[:4]), ["run_id", "point_hash", "status", "wall_s"])
        self.assertEqual(len(sweep_results.series(out, "time_s", 3)), 6)
        with self.assertRaisesRegex(KeyError, "no run_id 2 in this file"):
            sweep_results.series(out, "time_s", 2)
        with self.assertRaisesRegex(KeyError, "no series 'speed'"):
            sweep_results.series(out, "speed", 1)


if __name__ == "__main__":
    unittest.main()
