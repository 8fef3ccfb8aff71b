"""scripts/fit_estimator.py: its files, their contract, determinism, bad input."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pedrisk_sumo.cli.fit_estimator import main
from pedrisk_sumo.cli.run_sumo import main as run_sumo
from pedrisk_sumo.controllers import ControllerConfig
from pedrisk_sumo.controllers.config import load_controller_config
from pedrisk_sumo.learning.dataset import episode_samples
from pedrisk_sumo.scenario.generator import generate
from pedrisk_sumo.scenario.spec import load_scenario
from pedrisk_sumo.sumo.world import SumoStreetWorld

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "fit_estimator.py"
KEYS = {"brier_heuristic", "brier_fitted", "logloss_heuristic", "logloss_fitted",
        "ece_heuristic", "ece_fitted", "auc_heuristic", "auc_fitted", "n", "base_rate", "brier_constant", "logloss_constant"}  # fmt: skip


def test_files_contract_and_determinism(tmp_path, capsys):
    args = ["--scenario", "sc2", "--episodes", "2", "--seed", "3", "--workers", "1", "--quiet"]
    assert main([*args, "--out", str(tmp_path / "a")]) == 0
    assert main([*args, "--out", str(tmp_path / "b")]) == 0
    a = json.loads((tmp_path / "a" / "calibration.json").read_text())
    b = json.loads((tmp_path / "b" / "calibration.json").read_text())
    assert a == b  # same seed, same data set, same fit
    for block in ("train", "heldout"):
        assert set(a[block]) >= KEYS and a[block]["n"] > 0
        assert 0 < a[block]["base_rate"] < 1
    p = a["train"]["base_rate"]  # the constant predictor's Brier score on its own data: p (1 - p)
    assert a["train"]["brier_constant"] == pytest.approx(p * (1 - p))
    assert (tmp_path / "a" / "reliability.png").stat().st_size > 5000
    config = load_controller_config(tmp_path / "a" / "weights.toml")
    assert np.allclose(config.estimator.weights.vector, a["fit"]["weights"])
    # the weights drive the controller through run_sumo.py --config
    out = tmp_path / "run"
    rc = run_sumo(["--scenario", "sc1", "--episodes", "1", "--controllers", "proposed",
                   "--workers", "1", "--quiet", "--out", str(out),
                   "--config", str(tmp_path / "a" / "weights.toml")])  # fmt: skip
    assert rc == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["config"]["controller"]["estimator"]["weights"]["bias"] == a["fit"]["weights"][0]
    capsys.readouterr()


def test_labels_are_the_emergences_of_unseen_pedestrians(libsumo_session):
    spec = load_scenario("sc3")  # every slot parked: mid-block pedestrians hidden
    world = SumoStreetWorld(libsumo_session, spec)
    s = episode_samples(world, generate(spec, 11), spec, ControllerConfig())
    assert len(s.y) > 100 and 0 < s.y.sum() < len(s.y)
    assert s.z.shape == (len(s.y), 6) and np.all(s.z[:, 0] == 1.0)
    # a street without pedestrians has no positive label at all
    import dataclasses

    empty = dataclasses.replace(generate(spec, 11), pedestrians=())
    none = episode_samples(world, empty, spec, ControllerConfig())
    assert len(none.y) > 100 and none.y.sum() == 0


def test_bad_input_is_one_line_and_exit_2(tmp_path):
    (tmp_path / "taken").mkdir()
    (tmp_path / "taken" / "weights.toml").write_text("")
    for args, needle in (
        (["--episodes", "0", "--out", str(tmp_path / "x")], "--episodes"),
        (["--scenario", "sc9", "--out", str(tmp_path / "x")], "sc9"),
        (["--out", str(tmp_path / "taken")], "weights.toml"),
    ):
        r = subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True)
        assert r.returncode == 2 and r.stderr.count("\n") == 1 and needle in r.stderr, r.stderr
