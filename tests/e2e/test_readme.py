#!/usr/bin/python3
"""Every command in README.md's ```bash blocks runs, in order, from the repository root, and exits 0.
`scripts/test` is the one exception: it is what runs this test."""
import os
import re
import subprocess
import unittest

SOURCE_DIR = os.environ.get("SWEEP_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))


def readme_commands():
    with open(os.path.join(SOURCE_DIR, "README.md")) as f:
        text = f.read()
    commands = []
    for block in re.findall(r"^```bash\n(.*?)^```", text, flags=re.S | re.M):
        for line in block.splitlines():
            line = line.strip()
            if line and not line.startswith("#"):
                commands.append(line)
    return commands


class Readme(unittest.TestCase):
    def test_every_command_runs(self):
        commands = readme_commands()
        self.assertGreaterEqual(len(commands), 15)
        self.assertIn("scripts/example    # set up, then regenerate the NRMM obstacle table of the M151 jeep (72 obstacles)", commands)
        os.makedirs(os.path.join(SOURCE_DIR, "results"), exist_ok=True)
        for command in commands:
            if command.split()[0] == "scripts/test":
                continue
            with self.subTest(command=command):
                r = subprocess.run(["bash", "-c", command], cwd=SOURCE_DIR, capture_output=True, text=True, timeout=900)
                self.assertEqual(r.returncode, 0, f"{command}\nstdout:\n{r.stdout[-2000:]}\nstderr:\n{r.stderr[-2000:]}")


if __name__ == "__main__":
    unittest.main()
