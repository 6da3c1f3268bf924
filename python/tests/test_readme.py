# SPDX-License-Identifier: MIT
"""The README's Python example runs and prints what its comment says."""

import os
import pathlib
import re
import subprocess
import sys

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def readme_example() -> str:
    text = README.read_text(encoding="utf-8")
    section = text[text.index("## Use collmap from Python"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_example_prints_its_comment(data_dir, tmp_path):
    code = readme_example()
    # The example's relative path: data/ next to where it runs.
    (tmp_path / "data").symlink_to(data_dir, target_is_directory=True)
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    expected = re.search(r"print\(.*\)\s+# (.*)\n", code).group(1)
    assert done.stdout == expected + "\n"
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return
    assert (tmp_path / "map.png").stat().st_size > 0
