"""The README's gymnasium example runs as printed, and prints what the README says it prints."""

import re
import subprocess
import sys
from pathlib import Path

README = Path(__file__).resolve().parents[2] / "README.md"


def test_readme_side_by_side_example_prints_what_the_readme_shows():
    section = README.read_text().split("## Gymnasium environments", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    printed = re.search(r"prints\n\n```\n(.*?)```", section, re.S).group(1)
    out = subprocess.run(  # a fresh process: libsumo
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=True
    ).stdout
    assert out.splitlines() == printed.splitlines()
