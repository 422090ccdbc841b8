"""Every JSON the README shows is real: each ```json block is a study that validates, and each axis
kind's example validates as the only axis of one of the shipped example studies."""
import copy
import json
import os
import re
import shutil
import unittest

from support import SOURCE_DIR, SWEEP, TempDirTest, has_model, run

README = os.path.join(SOURCE_DIR, "README.md")
EXAMPLES = ["dymol-crossing-geometry-speed.json", "train-impact-speed-consist.json", "nrmm-table-m151.json",
            "ishigami-saltelli.json"]


def readme():
    with open(README) as f:
        return f.read()


class ReadmeSnippets(TempDirTest):
    def setUp(self):
        super().setUp()
        if not all(has_model(m) for m in ("obstacle", "dymol", "train", "ishigami")):
            self.skipTest("this build has not every model")
        self.configs = os.path.join(self.dir, "configs")
        shutil.copytree(os.path.join(SOURCE_DIR, "configs"), self.configs)

    def validates(self, study):
        path = os.path.join(self.configs, "snippet.json")
        with open(path, "w") as f:
            json.dump(study, f)
        return run(["validate", path], binary=SWEEP)

    def test_json_blocks_are_valid_studies(self):
        blocks = re.findall(r"^```json\n(.*?)^```", readme(), flags=re.S | re.M)
        self.assertGreaterEqual(len(blocks), 1)
        for block in blocks:
            with self.subTest(block=block[:60]):
                r = self.validates(json.loads(block))
                self.assertEqual(r.returncode, 0, r.stderr)

    def test_axis_kind_examples_validate(self):
        rows = re.findall(r"^\| (\w+) \| `(\{.*?\})` \|", readme(), flags=re.M)
        kinds = [kind for kind, _ in rows]
        self.assertEqual(kinds, ["values", "range", "linspace", "zip", "cases", "sample", "saltelli", "morris"])
        bases = []
        for name in EXAMPLES:
            with open(os.path.join(self.configs, name)) as f:
                bases.append(json.load(f))
        for kind, snippet in rows:
            with self.subTest(kind=kind):
                axis = json.loads(snippet)
                errors = []
                for base in bases:
                    study = copy.deepcopy(base)
                    study["axes"] = [axis]
                    r = self.validates(study)
                    if r.returncode == 0:
                        break
                    errors.append(r.stderr)
                else:
                    self.fail(f"{snippet} validates in none of the examples:\n" + "".join(errors))

    def test_limits_example_validates(self):
        limits = re.search(r"`limits`: `(\{.*?\})`", readme())
        self.assertIsNotNone(limits)
        with open(os.path.join(self.configs, EXAMPLES[0])) as f:
            study = json.load(f)
        study["limits"] = json.loads(limits.group(1))
        r = self.validates(study)
        self.assertEqual(r.returncode, 0, r.stderr)


if __name__ == "__main__":
    unittest.main()
