"""run_highway.py: the output contract of run_sumo.py on highway-env, --record, bad input."""

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest
from PIL import Image

from pedrisk_sumo.batch.jobs import COLUMNS
from pedrisk_sumo.cli.run_highway import main

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "run_highway.py"
SHORT = ["--set", "scenario.simulation.time_limit_s=3"]  # 30 steps: enough for the contract


def test_output_contract(tmp_path, capsys):
    out = tmp_path / "r"
    argv = ["--scenario", "sc1", "--episodes", "2", "--controllers", "cruise,proposed",
            "--workers", "1", "--out", str(out), "--quiet"]  # fmt: skip
    assert main(argv) == 0
    header = (out / "episodes.csv").read_text().splitlines()[0].split(",")
    assert header == list(COLUMNS)
    assert len((out / "episodes.csv").read_text().splitlines()) == 1 + 4
    doc = json.loads((out / "summary.json").read_text())
    assert (doc["scenario"], doc["episodes"], doc["seed"]) == ("sc1", 2, 0)
    assert set(doc["controllers"]) == {"cruise", "proposed"}
    assert set(doc["versions"]) == {"pedrisk_sumo", "highway_env"}
    assert json.loads((out / "run.json").read_text())["backend"] == "highway"
    table = (out / "table.md").read_text()
    assert "mt1" in table and table.strip() in capsys.readouterr().out
    for fig in (
        "mt1_yields.png",
        "mt3_finishes.png",
        "mt4_ebrake.png",
        "safety_vs_travel_time.png",
    ):
        assert (out / fig).stat().st_size > 1000
    # an existing output folder is refused without --resume, and kept
    assert main(argv) == 2
    assert len((out / "episodes.csv").read_text().splitlines()) == 1 + 4
    assert main([*argv, "--resume"]) == 0


def test_record_gif_saves_the_first_episode(tmp_path, capsys):
    gif = tmp_path / "clips" / "ep.gif"
    argv = ["--scenario", "sc2", "--episodes", "1", "--controllers", "proposed", "--workers", "1",
            "--out", str(tmp_path / "r"), "--quiet", "--record", str(gif), *SHORT]  # fmt: skip
    assert main(argv) == 0
    with Image.open(gif) as im:
        assert im.n_frames == 31  # the reset and 30 steps
        assert im.size == (1000, 220)
    assert "recorded sc2, proposed" in capsys.readouterr().err


@pytest.mark.skipif(importlib.util.find_spec("imageio_ffmpeg") is None, reason="no [video] extra")
def test_record_mp4(tmp_path):
    mp4 = tmp_path / "ep.mp4"
    argv = ["--scenario", "sc1", "--episodes", "1", "--controllers", "cruise", "--workers", "1",
            "--out", str(tmp_path / "r"), "--quiet", "--record", str(mp4), *SHORT]  # fmt: skip
    assert main(argv) == 0
    assert mp4.stat().st_size > 1000


def test_mp4_without_the_encoder_is_one_line_and_exit_2(tmp_path, capsys, monkeypatch):
    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util,
        "find_spec",
        lambda name, *a: None if name == "imageio_ffmpeg" else real(name, *a),
    )
    out = tmp_path / "r"
    code = main(["--scenario", "sc1", "--episodes", "1", "--out", str(out), "--record", "x.mp4"])
    err = capsys.readouterr().err
    assert code == 2 and "imageio-ffmpeg" in err and len(err.strip().splitlines()) == 1
    assert not out.exists()  # nothing ran


@pytest.mark.parametrize(
    "args",
    [
        ["--scenario", "sc9"],
        ["--scenario", "sc1", "--controllers", "nope"],
        ["--scenario", "sc1", "--episodes", "0"],
        ["--scenario", "sc1", "--seed", "-1"],
        ["--scenario", "sc1", "--set", "scenario.street.lenght_m=3"],
        ["--scenario", "sc1", "--record", "clip.avi"],
        ["--scenario", "sc1", "--sumo-args", "--step-length 1"],  # a SUMO-only flag
    ],
)
def test_bad_input_is_one_line_and_exit_2(args, tmp_path):
    proc = subprocess.run(
        [sys.executable, str(SCRIPT), *args, "--out", str(tmp_path / "r")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and proc.stderr.startswith("run_highway.py")
    assert not (tmp_path / "r").exists()
