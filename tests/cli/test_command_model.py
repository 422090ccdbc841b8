#!/usr/bin/python3
"""The `command` model: a study sweeps an external program (here a Python script written into the
test's folder). Failures of the program (timeout, signal, exit status, missing or garbage output)
are failed runs with the reason and stderr's last lines; argv never passes through a shell; the
child's environment is explicit; -j2 is bit-identical to -j1; SIGKILL then --resume completes."""
import json
import os
import re
import shutil
import signal
import stat
import subprocess
import sys
import time
import unittest

import h5py

from support import read_runs, SOURCE_DIR, SWEEP, TempDirTest, run

SIM = r'''#!/usr/bin/python3 -S
import json, math, os, signal, subprocess, sys, time
with open(sys.argv[1]) as f:
    run = json.load(f)
mode = run.get("mode", "ok")
x = run["x"]
print("sim: starting mode " + mode, file=sys.stderr)
if mode == "sleep":
    # a grandchild in the same process group: the timeout must kill it too
    subprocess.Popen(["/bin/sh", "-c", "sleep 3; touch " + run["marker"]])
    time.sleep(30)
elif mode == "crash":
    os.kill(os.getpid(), signal.SIGSEGV)
elif mode == "exit3":
    print("sim: mesh generation failed for x = %r" % x, file=sys.stderr)
    sys.exit(3)
elif mode == "nooutput":
    sys.exit(0)
elif mode == "garbage":
    open("out.json", "w").write("Segmentation fault (core dumped)\n")
    sys.exit(0)
elif mode == "text":
    open("out.json", "w").write(json.dumps({"y": "abc", "z": 1.0}))
    sys.exit(0)
elif mode == "slow":
    time.sleep(0.1)
print(json.dumps({"argv": sys.argv[1:], "env": dict(os.environ)}))
with open("out.json", "w") as f:
    json.dump({"y": x * x + math.sin(x), "z": math.exp(-x) / 3.0}, f)
'''


class CommandStudy(TempDirTest):
    def setUp(self):
        super().setUp()
        self.sim = self.path("sim.py")
        with open(self.sim, "w") as f:
            f.write(SIM)
        os.chmod(self.sim, stat.S_IRWXU)
        self.work = self.path("work")
        self.env = dict(os.environ, SWEEP_COMMAND_WORKDIRS=self.work)

    def study(self, axes, command=None, **base):
        c = {"argv": ["./sim.py", "{input_file}"], "workdir": "per-run", "input": {"json": "input.json"},
             "outputs": {"json": "out.json"}, "timeout_s": 60,
             "declare": {"outputs": [{"name": "y", "unit": "m", "description": "x^2 + sin x"},
                                     {"name": "z", "unit": "1", "description": "exp(-x)/3"}]}}
        c.update(command or {})
        return {"model": "command", "base": dict({"command": c, "x": 0.0, "mode": "ok"}, **base), "axes": axes}

    def sweep(self, args, check=None, env=None):
        r = subprocess.run([SWEEP] + args, capture_output=True, text=True, timeout=600, env=env or self.env, cwd=self.dir)
        if check is not None and r.returncode != check:
            raise AssertionError(f"{args}: exit {r.returncode} (expected {check})\n{r.stdout}\n{r.stderr}")
        return r

    def run_study(self, study, name, extra=(), check=None, env=None):
        path = self.write_study(name + ".json", study)
        out = self.path(name + ".h5")
        return self.sweep(["run", path, "-o", out, "-q"] + list(extra), check=check, env=env), out

    def kept(self):
        return sorted(os.listdir(self.work)) if os.path.isdir(self.work) else []

    def stdout_of_kept(self):
        (folder,) = self.kept()
        with open(os.path.join(self.work, folder, "stdout.txt")) as f:
            return json.loads(f.readline())


class Outputs(CommandStudy):
    def test_200_runs_j2_bit_identical_to_j1_with_declared_units(self):
        study = self.study([{"param": "x", "linspace": {"start": -3.0, "stop": 5.0, "num": 200}}])
        _, one = self.run_study(study, "j1", ["-j", "1"], check=0)
        _, two = self.run_study(study, "j2", ["-j", "2"], check=0)
        with h5py.File(one) as a, h5py.File(two) as b:
            for name in ("x", "y", "z"):
                self.assertEqual(a["runs/" + name][()].tobytes(), b["runs/" + name][()].tobytes(), name)
            self.assertEqual(a["runs/y"].attrs["units"], "m")
            self.assertEqual(a["runs/y"].attrs["description"], "x^2 + sin x")
            x, y = a["runs/x"][()], a["runs/y"][()]
        import math
        for i in (0, 57, 199):
            self.assertEqual(y[i], x[i] * x[i] + math.sin(x[i]))
        self.assertEqual(self.kept(), [], "every successful run's work folder was removed")

    def test_key_value_and_last_line_of_stdout(self):
        kv = self.study([{"param": "x", "values": [6]}], {"shell": True, "argv": ["echo 'y = {x}' > out.txt; echo 'z=0.25' >> out.txt"],
                                                          "input": {"json": "in.json"}, "outputs": {"key_value": "out.txt"}})
        _, out = self.run_study(kv, "kv", check=0)
        self.assertEqual(read_runs(out)[2]["y"].tolist(), [6.0])
        self.assertEqual(read_runs(out)[2]["z"].tolist(), [0.25])
        line = self.study([{"param": "x", "values": [1.5, 2]}], {"argv": ["/bin/echo", "progress...\n{x}, 7"], "input": {"json": "in.json"},
                                                                  "outputs": {"stdout": "last_line"}})
        _, out = self.run_study(line, "line", check=0)
        self.assertEqual(read_runs(out)[2]["y"].tolist(), [1.5, 2.0])
        self.assertEqual(read_runs(out)[2]["z"].tolist(), [7.0, 7.0])

    def test_template_input_and_placeholders_by_path(self):
        with open(self.path("sim.tmpl"), "w") as f:
            f.write("{{\"x\": {vehicle.mass_kg}, \"mode\": \"{mode}\"}}\n")
        study = self.study([{"param": "vehicle.mass_kg", "values": [2.5, 1e-7]}], {"input": {"template": "sim.tmpl", "file": "sim.in"}},
                           vehicle={"mass_kg": 1.0})
        _, out = self.run_study(study, "tmpl", check=0)
        import math
        self.assertEqual(read_runs(out)[2]["y"].tolist(), [2.5 * 2.5 + math.sin(2.5), 1e-7 * 1e-7 + math.sin(1e-7)])

    def test_a_changed_template_or_program_is_another_identity(self):
        with open(self.path("sim.tmpl"), "w") as f:
            f.write("{{\"x\": {x}}}\n")
        study = self.study([{"param": "x", "values": [1, 2]}], {"input": {"template": "sim.tmpl", "file": "sim.in"}})
        _, out = self.run_study(study, "id", check=0)
        self.sweep(["run", self.path("id.json"), "-o", out, "-q", "--resume"], check=0)  # complete: nothing to do
        version = r"model command 1\.0\.0\+template\.(?P<t{0}>[0-9a-f]{{16}})\+program\.(?P<p{0}>[0-9a-f]{{16}})"
        for name, edit in (("sim.tmpl", "{{\"x\": {x}, \"mode\": \"ok\"}}\n"), ("sim.py", SIM + "# rebuilt\n")):
            with open(self.path(name), "w") as f:
                f.write(edit)
            r = self.sweep(["run", self.path("id.json"), "-o", out, "-q", "--resume"], check=2)
            m = re.fullmatch(f"sweep: {re.escape(out)}: was written by {version.format(0)}, this study runs {version.format(1)}; "
                             "cannot resume: rerun with --force to start over\n", r.stderr)
            self.assertIsNotNone(m, r.stderr)
            changed = {"sim.tmpl": ("t0", "t1"), "sim.py": ("p0", "p1")}[name]
            kept = {"sim.tmpl": ("p0", "p1"), "sim.py": ("t0", "t1")}[name]
            self.assertNotEqual(m[changed[0]], m[changed[1]], name)
            self.assertEqual(m[kept[0]], m[kept[1]], name)
            self.sweep(["run", self.path("id.json"), "-o", out, "-q", "--force"], check=0)

    def test_a_template_outside_the_study_folder_is_refused(self):
        os.mkdir(self.path("sub"))
        study = self.study([{"param": "x", "values": [1]}], {"input": {"template": "../secret.tmpl"}})
        path = os.path.join(self.dir, "sub", "s.json")
        with open(path, "w") as f:
            json.dump(study, f)
        r = self.sweep(["run", path, "-o", self.path("o.h5")], check=2)
        self.assertIn(f"sweep: {path}: /base/command/input/template: template {self.dir}/secret.tmpl is outside the study's folder "
                      f"{self.dir}/sub", r.stderr)

    def test_an_unknown_placeholder_and_a_missing_program_are_study_errors(self):
        r, _ = self.run_study(self.study([{"param": "x", "values": [1]}], {"argv": ["./sim.py", "{vehicle.mass}"]}), "ph", check=2)
        self.assertIn("/base/command/argv: unknown placeholder {vehicle.mass}", r.stderr)
        r, _ = self.run_study(self.study([{"param": "x", "values": [1]}], {"argv": ["no-such-simulator"]}), "np", check=2)
        self.assertIn("/base/command/argv: program \"no-such-simulator\" is not on the child's PATH (/usr/local/bin:/usr/bin:/bin)", r.stderr)


class Failures(CommandStudy):
    def failed(self, mode, command=None, extra=()):
        """Runs x = 1 (ok), 2 (mode), 3 (ok): returns the failure of run 1 and checks the others."""
        study = self.study([{"zip": {"x": [1, 2, 3], "mode": ["ok", mode, "ok"]}}], command, marker=self.path("marker"))
        r, out = self.run_study(study, mode, ["-j", "2"] + list(extra))
        self.assertEqual(r.returncode, 1, r.stderr)
        status, failures, outputs = read_runs(out)
        self.assertEqual(status, [0, 1, 0])
        self.assertEqual(sorted(failures), [1])
        self.assertEqual(outputs["y"][2], 9.0 + __import__("math").sin(3.0))
        (folder,) = self.kept()
        self.assertTrue(os.path.isfile(os.path.join(self.work, folder, "input.json")), "the failed run's folder is kept")
        outcome, message = failures[1]
        return outcome, message.replace(os.path.join(self.work, folder), "WORK")

    def test_timeout_kills_the_process_group(self):
        start = time.monotonic()
        outcome, message = self.failed("sleep", {"timeout_s": 0.5})
        self.assertLess(time.monotonic() - start, 10.0)
        self.assertEqual((outcome, message), ("timeout", "the program ran past its time limit of 0.5 s (process group killed); "
                                                         "stderr: sim: starting mode sleep; work folder kept: WORK"))
        time.sleep(3.5)
        self.assertFalse(os.path.exists(self.path("marker")), "the grandchild was killed with its group")

    def test_crash_by_signal(self):
        self.assertEqual(self.failed("crash"), ("error", "the program was killed by signal 11 (Segmentation fault); "
                                                         "stderr: sim: starting mode crash; work folder kept: WORK"))

    def test_non_zero_exit_with_the_last_lines_of_stderr(self):
        self.assertEqual(self.failed("exit3"), ("error", "the program exited with status 3; stderr: sim: starting mode exit3 | "
                                                         "sim: mesh generation failed for x = 2; work folder kept: WORK"))

    def test_missing_output(self):
        self.assertEqual(self.failed("nooutput"), ("error", "the program wrote no out.json; stderr: sim: starting mode nooutput; "
                                                            "work folder kept: WORK"))

    def test_garbage_output(self):
        self.assertEqual(self.failed("garbage"), ("error", "out.json is not a JSON object; stderr: sim: starting mode garbage; "
                                                           "work folder kept: WORK"))

    def test_an_output_that_is_not_a_number(self):
        self.assertEqual(self.failed("text"), ("error", "out.json: output \"y\" is \"abc\", expected a number; "
                                                        "stderr: sim: starting mode text; work folder kept: WORK"))


class Security(CommandStudy):
    def test_arguments_stay_literal_without_a_shell(self):
        args = ["two words", "it's \"quoted\"", "$(touch pwned)", "`touch pwned2`", "; touch pwned3", "*", "$HOME", "{{x}}"]
        study = self.study([{"param": "x", "values": [1]}], {"argv": ["./sim.py", "{input_file}"] + args})
        self.run_study(study, "q", check=0, env=dict(self.env, SWEEP_KEEP_WORKDIRS="1"))
        echoed = self.stdout_of_kept()["argv"]
        (folder,) = self.kept()
        self.assertEqual(echoed, [os.path.join(self.work, folder, "input.json")] + args[:-1] + ["{x}"])
        for root, _, files in os.walk(self.dir):
            self.assertFalse({"pwned", "pwned2", "pwned3"} & set(files), root)

    def test_the_environment_is_explicit(self):
        study = self.study([{"param": "x", "values": [1]}], {"env": {"OMP_NUM_THREADS": "1", "SIM_X": "{x}"}})
        parent = dict(self.env, SWEEP_KEEP_WORKDIRS="1", SWEEP_TEST_SECRET="hunter2", PATH="/nowhere:" + os.environ["PATH"])
        self.run_study(study, "env", check=0, env=parent)
        env = self.stdout_of_kept()["env"]
        self.assertEqual(env, {"HOME": os.environ.get("HOME", "/"), "LANG": "C.UTF-8", "OMP_NUM_THREADS": "1",
                               "PATH": "/usr/local/bin:/usr/bin:/bin", "SIM_X": "1"})

    def test_inherit_env_passes_the_whole_environment(self):
        study = self.study([{"param": "x", "values": [1]}], {"inherit_env": True, "env": {"OMP_NUM_THREADS": "1"}})
        self.run_study(study, "inherit", check=0, env=dict(self.env, SWEEP_KEEP_WORKDIRS="1", SWEEP_TEST_SECRET="hunter2"))
        env = self.stdout_of_kept()["env"]
        self.assertEqual((env["SWEEP_TEST_SECRET"], env["OMP_NUM_THREADS"]), ("hunter2", "1"))


class KeepWorkdirs(CommandStudy):
    def test_keep_workdirs_keeps_every_runs_folder(self):
        study = self.study([{"param": "x", "values": [1, 2, 3]}])
        self.run_study(study, "keep", ["--keep-workdirs"], check=0)
        kept = self.kept()
        self.assertEqual(len(kept), 3, kept)
        xs = []
        for folder in kept:
            with open(os.path.join(self.work, folder, "input.json")) as f:
                xs.append(json.load(f)["x"])
            with open(os.path.join(self.work, folder, "out.json")) as f:
                self.assertEqual(set(json.load(f)), {"y", "z"})
            with open(os.path.join(self.work, folder, "stdout.txt")) as f:
                self.assertNotIn("SWEEP_KEEP_WORKDIRS", json.loads(f.readline())["env"], "the program's environment stays explicit")
        self.assertEqual(sorted(xs), [1, 2, 3])
        shutil.rmtree(self.work)
        self.run_study(study, "nokeep", check=0)
        self.assertEqual(self.kept(), [], "without the flag the folders of successful runs go")


class ShardsAndExample(CommandStudy):
    def test_shards_merged_equal_one_run(self):
        study = self.study([{"param": "x", "linspace": {"start": 0.0, "stop": 2.0, "num": 9}}])
        path = self.write_study("s.json", study)
        parts = [self.path(f"part{k}.h5") for k in (0, 1, 2)]
        for k, part in enumerate(parts):
            self.sweep(["run", path, "-o", part, "-q", "--shard", f"{k}/3"], check=0)
        self.sweep(["merge", self.path("merged.h5"), *parts], check=0)
        _, whole = self.run_study(study, "whole", check=0)
        with h5py.File(self.path("merged.h5")) as a, h5py.File(whole) as b:
            for name in ("x", "y", "z", "status"):
                self.assertEqual(a["runs/" + name][()].tobytes(), b["runs/" + name][()].tobytes(), name)

    def test_the_example_study_runs_its_stand_in_simulator(self):
        configs = os.path.join(SOURCE_DIR, "configs")
        shutil.copytree(os.path.join(configs, "command"), self.path("command"))
        shutil.copy(os.path.join(configs, "command-crossing-sim.json"), self.path("example.json"))
        self.sweep(["run", self.path("example.json"), "-o", self.path("example.h5"), "-q", "-j", "2"], check=0)
        sys.path.insert(0, self.path("command"))
        import crossing_sim
        with open(self.path("example.json")) as f:
            vehicle = json.load(f)["base"]["vehicle"]
        with h5py.File(self.path("example.h5")) as f:
            self.assertEqual(len(f["runs/run_id"]), 72)
            self.assertTrue((f["runs/status"][()] == 0).all())
            self.assertEqual(f["runs/clrmin_in"].attrs["units"], "in")
            for r in (0, 35, 71):
                obstacle = {"height_in": f["runs/obstacle.height_in"][r], "approach_angle_deg": f["runs/obstacle.approach_angle_deg"][r],
                            "width_in": f["runs/obstacle.width_in"][r]}
                expected = crossing_sim.crossing(vehicle, obstacle)
                for name in ("clrmin_in", "foomax_lb", "foo_lb"):
                    self.assertEqual(f["runs/" + name][r], expected[name], (r, name))


class KillAndResume(CommandStudy):
    def test_sigkill_during_a_command_study_then_resume(self):
        study = self.study([{"param": "x", "linspace": {"start": 0.0, "stop": 1.0, "num": 120}}], mode="slow")
        path = self.write_study("slow.json", study)
        out = self.path("slow.h5")
        process = subprocess.Popen([SWEEP, "run", path, "-o", out, "-j", "2", "-q"], env=self.env,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(2.0)
        self.assertIsNone(process.poll(), "the study was still running when killed")
        process.send_signal(signal.SIGKILL)
        process.wait()
        self.assertFalse(os.path.exists(out))
        self.assertTrue(os.path.isdir(out + ".partial"))
        self.sweep(["run", path, "-o", out, "-j", "2", "-q", "--resume"], check=0)
        _, direct = self.run_study(study, "direct", ["-j", "1", "--no-journal"], check=0)
        with h5py.File(out) as a, h5py.File(direct) as b:
            self.assertEqual(sorted(a["runs/run_id"][()]), list(range(120)))
            self.assertTrue((a["runs/status"][()] == 0).all())
            for name in ("x", "y", "z"):
                self.assertEqual(a["runs/" + name][()].tobytes(), b["runs/" + name][()].tobytes(), name)


if __name__ == "__main__":
    unittest.main()
