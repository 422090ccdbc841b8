#!/usr/bin/python3
"""A model of one's own, out of tree: `cmake --install` puts the model API (headers, library) and
find_package(sweep) under a prefix; the installed example project (the oscillator plug-in) is
built from a temporary folder against that prefix; the installed sweep loads it (SWEEP_MODEL_PATH,
then its own plug-in folder), runs a study with the same numbers as the built-in test oscillator,
records the plug-in's file and hash in /provenance and its build in the model version, and refuses
a plug-in that does not load, exports no entry point, has another model API or a taken name."""
import hashlib
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import h5py

from support import SWEEP, TESTBIN

BUILD_DIR = os.path.dirname(os.path.abspath(SWEEP))


def sh(args, **kwargs):
    r = subprocess.run(args, capture_output=True, text=True, timeout=600, **kwargs)
    if r.returncode != 0:
        raise AssertionError(f"{args}: exit {r.returncode}\n{r.stdout}\n{r.stderr}")
    return r


class ModelPlugin(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls._tmp = tempfile.TemporaryDirectory(prefix="sweep-plugin-")
        tmp = cls._tmp.name
        cls.prefix = os.path.join(tmp, "prefix")
        sh(["cmake", "--install", BUILD_DIR, "--prefix", cls.prefix])
        cls.sweep = os.path.join(cls.prefix, "bin", "sweep")
        cls.project = os.path.join(tmp, "my-model")  # the shipped example, copied out of the prefix
        shutil.copytree(os.path.join(cls.prefix, "share", "sweep", "plugin-example"), cls.project)
        generator = ["-G", "Ninja"] if shutil.which("ninja") else []
        build = os.path.join(cls.project, "build")
        sh(["cmake", "-S", cls.project, "-B", build, "-DCMAKE_PREFIX_PATH=" + cls.prefix] + generator)
        sh(["cmake", "--build", build])
        cls.models = os.path.join(build, "sweep-models")
        cls.plugin = os.path.join(cls.models, "oscillator.so")
        with open(cls.plugin, "rb") as f:
            cls.sha256 = hashlib.sha256(f.read()).hexdigest()

    @classmethod
    def tearDownClass(cls):
        cls._tmp.cleanup()

    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="work-", dir=self._tmp.name)
        shutil.copy(os.path.join(self.project, "study.json"), self.work)

    def sweep_run(self, args, binary=None, check=0, model_path=None):
        env = {k: v for k, v in os.environ.items() if k != "SWEEP_MODEL_PATH"}
        if model_path is not None:
            env["SWEEP_MODEL_PATH"] = model_path
        r = subprocess.run([binary or self.sweep] + args, capture_output=True, text=True, timeout=600, env=env, cwd=self.work)
        if check is not None and r.returncode != check:
            raise AssertionError(f"{args}: exit {r.returncode} (expected {check})\n{r.stdout}\n{r.stderr}")
        return r

    def test_the_installed_sweep_runs_a_study_with_the_plugin(self):
        version = self.sweep_run(["--version"]).stdout
        self.assertIn(f"\nModel plug-ins: {self.prefix}/lib/sweep/models and the folders in SWEEP_MODEL_PATH\n", version)
        listed = self.sweep_run(["models"], model_path=self.models).stdout
        self.assertRegex(listed, r"(?m)^oscillator ")
        self.assertIn(f"plug-in {self.plugin}", self.sweep_run(["models", "oscillator"], model_path=self.models).stdout)
        self.sweep_run(["run", "study.json", "-q"], model_path=self.models)
        with h5py.File(os.path.join(self.work, "oscillator.h5")) as f:
            self.assertEqual(list(f["runs/status"][()]), [0] * 6)
            k, zeta = f["runs/stiffness_n_per_m"][()], f["runs/damping_ratio"][()]
            self.assertEqual(list(k), [50, 50, 100, 100, 200, 200])
            self.assertEqual(list(zeta), [0.02, 0.1] * 3)
            fn = f["runs/natural_frequency_hz"][()]
            for i in range(6):
                self.assertEqual(fn[i], math.sqrt(k[i] / 2.0) / (2.0 * math.pi))
                self.assertEqual(f["runs/mode_2_frequency_hz"][i], 2.0 * fn[i])
                wn = 2.0 * math.pi * fn[i]
                wd = wn * math.sqrt(1.0 - zeta[i] ** 2)
                closed = 0.01 * math.exp(-zeta[i] * wn * 0.5) * (math.cos(wd * 0.5) + zeta[i] * wn / wd * math.sin(wd * 0.5))
                self.assertAlmostEqual(f["runs/analytic_final_displacement_m"][i], closed, delta=1e-15)
                self.assertAlmostEqual(f["runs/final_displacement_m"][i], closed, delta=1e-9)  # RK4 at dt = 1 ms
            self.assertEqual(f["runs/steps"][()].tolist(), [500.0] * 6)
            self.assertEqual(f["runs/natural_frequency_hz"].attrs["units"], "Hz")
            self.assertEqual(f["study"].attrs["model_version"], "1.0.0+plugin." + self.sha256[:16])
            self.assertEqual(f["provenance"].attrs["model_plugin"], self.plugin)
            self.assertEqual(f["provenance"].attrs["model_plugin_sha256"], self.sha256)
            plugin_numbers = {name: f["runs/" + name][()].tobytes() for name in ("final_displacement_m", "max_error_m", "peak_displacement_m")}
        # the same source built into the test binary gives the same bits
        self.sweep_run(["run", "study.json", "-q", "-o", "builtin.h5"], binary=TESTBIN)
        with h5py.File(os.path.join(self.work, "builtin.h5")) as f:
            for name, data in plugin_numbers.items():
                self.assertEqual(f["runs/" + name][()].tobytes(), data, name)
            self.assertNotIn("model_plugin", f["provenance"].attrs)

    def test_the_plugins_errors_reach_sweep_as_its_own(self):
        """An InputError thrown by the plug-in's check() is rebased onto the study like a built-in
        model's; an exception out of its run() is that run's failure, the other run is kept."""
        with open(os.path.join(self.work, "bad.json"), "w") as f:
            json.dump({"model": "oscillator", "base": {"dt_s": 2}, "axes": [{"param": "mass_kg", "values": [1, 2]}]}, f)
        r = self.sweep_run(["run", "bad.json"], model_path=self.models, check=2)
        self.assertEqual(r.stderr, "sweep: bad.json: /base/dt_s: time step must be smaller than t_end_s (1 s)\n")
        with open(os.path.join(self.work, "fails.json"), "w") as f:
            json.dump({"model": "oscillator", "base": {"fail_above_stiffness": 150},
                       "axes": [{"param": "stiffness_n_per_m", "values": [100, 200]}]}, f)
        self.sweep_run(["run", "fails.json", "-q"], model_path=self.models, check=1)
        with h5py.File(os.path.join(self.work, "fails.h5")) as f:
            self.assertEqual(list(f["runs/status"][()]), [0, 1])
            self.assertEqual([m.decode() for m in f["failures/message"][()]], ["stiffness 200 N/m is above fail_above_stiffness"])
            self.assertEqual(f["runs/natural_frequency_hz"][0], math.sqrt(100.0) / (2.0 * math.pi))

    def test_another_build_of_the_plugin_is_another_model_version(self):
        self.sweep_run(["run", "study.json", "-q"], model_path=self.models)
        rebuilt = os.path.join(self.work, "rebuilt")
        os.makedirs(rebuilt)
        shutil.copy(self.plugin, rebuilt)
        with open(os.path.join(rebuilt, "oscillator.so"), "ab") as f:
            f.write(b"another build\n")  # the same code, other bytes: an ELF loader ignores what follows
        r = self.sweep_run(["run", "study.json", "--resume"], model_path=rebuilt, check=2)
        m = re.fullmatch(r"sweep: oscillator\.h5: was written by model oscillator 1\.0\.0\+plugin\.([0-9a-f]{16}), "
                         r"this study runs model oscillator 1\.0\.0\+plugin\.([0-9a-f]{16}); cannot resume: rerun with --force to "
                         r"start over\n", r.stderr)
        self.assertIsNotNone(m, r.stderr)
        self.assertEqual(m.group(1), self.sha256[:16])
        self.assertNotEqual(m.group(2), m.group(1))
        reused = self.sweep_run(["run", "study.json", "-o", "again.h5", "--reuse", "oscillator.h5"], model_path=rebuilt)
        self.assertIn("6 computed", reused.stderr)  # nothing copied from the other build

    def test_cmake_install_of_the_project_puts_it_where_sweep_loads_it(self):
        installed = os.path.join(self.prefix, "lib", "sweep", "models", "oscillator.so")
        sh(["cmake", "--install", os.path.join(self.project, "build"), "--prefix", self.prefix])
        try:
            self.assertTrue(os.path.isfile(installed))
            self.sweep_run(["run", "study.json", "-q"])
            with h5py.File(os.path.join(self.work, "oscillator.h5")) as f:
                self.assertEqual(f["provenance"].attrs["model_plugin"], installed)
            # and with SWEEP_MODEL_PATH naming another copy, two plug-ins claim one name
            r = self.sweep_run(["models"], model_path=self.models, check=2)
            self.assertEqual(r.stderr, f"sweep: {self.plugin}: this plug-in's model \"oscillator\" has the name of the plug-in "
                                       f"{installed}: model names must be unique (rename it in its name())\n")
        finally:
            os.remove(installed)

    def test_a_name_of_a_built_in_model_is_refused(self):
        r = self.sweep_run(["models"], binary=TESTBIN, model_path=self.models, check=2)
        self.assertEqual(r.stderr, f"sweep: {self.plugin}: this plug-in's model \"oscillator\" has the name of a model built into "
                                   "sweep: model names must be unique (rename it in its name())\n")

    def compile_c(self, name, text):
        source = os.path.join(self.work, name + ".c")
        with open(source, "w") as f:
            f.write(text)
        out = os.path.join(self.work, name + ".so")
        sh(["cc", "-shared", "-fPIC", source, "-o", out])
        return out

    def test_broken_plugins_are_refused_naming_the_file(self):
        other_api = self.compile_c("other_api", "struct entry { unsigned api; const char* abi; void* make; };\n"
                                                "static const struct entry e = {999, \"libstdc++ (C++11 ABI)\", 0};\n"
                                                "const struct entry* sweep_model_plugin(void) { return &e; }\n")
        r = self.sweep_run(["models"], model_path=other_api, check=2)
        self.assertEqual(r.stderr, f"sweep: {other_api}: model plug-in built against model API version 999, but this sweep has "
                                   "model API version 1: rebuild it against this sweep (find_package(sweep) from its prefix)\n")
        other_abi = self.compile_c("other_abi", "struct entry { unsigned api; const char* abi; void* make; };\n"
                                                "static const struct entry e = {1, \"libc++\", 0};\n"
                                                "const struct entry* sweep_model_plugin(void) { return &e; }\n")
        r = self.sweep_run(["models"], model_path=other_abi, check=2)
        self.assertEqual(r.stderr, f"sweep: {other_abi}: model plug-in built with the C++ library ABI \"libc++\", but this sweep "
                                   "uses \"libstdc++ (C++11 ABI)\": rebuild it with the same compiler\n")
        no_entry = self.compile_c("no_entry", "int answer(void) { return 42; }\n")
        r = self.sweep_run(["run", "study.json"], model_path=no_entry, check=2)
        self.assertEqual(r.stderr, f"sweep: {no_entry}: not a sweep model plug-in: it exports no sweep_model_plugin() "
                                   "(SWEEP_MODEL_PLUGIN in sweep/plugin.hpp)\n")
        not_elf = os.path.join(self.work, "text.so")
        with open(not_elf, "w") as f:
            f.write("not a library\n")
        r = self.sweep_run(["models"], model_path=not_elf, check=2)
        self.assertTrue(r.stderr.startswith(f"sweep: {not_elf}: cannot load this model plug-in: {not_elf}: "), r.stderr)
        missing = os.path.join(self.work, "nowhere")
        r = self.sweep_run(["models"], model_path=missing, check=2)
        self.assertEqual(r.stderr, f"sweep: SWEEP_MODEL_PATH: \"{missing}\" is neither a plug-in file nor a folder\n")


if __name__ == "__main__":
    unittest.main()
