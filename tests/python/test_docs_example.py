"""docs/python.md's worked example runs as written and prints what its comments say."""
import os
import re
import subprocess
import sys

SOURCE = os.environ["VKPHONG_SOURCE_DIR"]


def example_code():
    with open(os.path.join(SOURCE, "docs", "python.md")) as f:
        text = f.read()
    blocks = re.findall(r"^```python\n(.*?)^```$", text, re.S | re.M)
    assert len(blocks) == 1, "docs/python.md has one python block, the worked example"
    return blocks[0]


def test_the_worked_example_runs_as_written_from_the_source_folder():
    run = subprocess.run([sys.executable, "-c", example_code()], cwd=SOURCE, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    assert lines[0] == "['theta', 'phi', 'psi', 'h1', 'h2', 'h3']"
    assert lines[1] == "(240, 320, 4) uint8"
    assert lines[2] == "True True"
    assert "world/base/upper_arm" in lines[3]
    assert lines[4] == "[(0, -90.0), (1, -45.0), (2, 0.0), (3, 45.0), (4, 90.0)]"
    assert lines[5].startswith("world/base/upper_arm [")
    assert lines[6] == "True"
