"""The README's gymnasium example runs as printed (in a fresh process: libsumo)."""

import re
import subprocess
import sys
from pathlib import Path

README = Path(__file__).resolve().parents[2] / "README.md"


def test_readme_side_by_side_example_runs():
    section = README.read_text().split("## Gymnasium environments", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=True
    ).stdout.splitlines()
    assert [line.split()[0] for line in out] == ["random", "proposed"]
    assert "finished" in out[1]
