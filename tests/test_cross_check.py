"""Cross-backend agreement: the same seeds on SUMO and highway-env.

"Large majority" is taken as at least 80 % of the seeds (chosen here, before
measuring).
"""

import pytest

from pedrisk_sumo.core.record import FINISHED, EpisodeResult, StepRecord
from pedrisk_sumo.cross_check import Agreement, compare, compress, cross_check_seed
from pedrisk_sumo.scenario.spec import load_scenario
from pedrisk_sumo.seeding import episode_seed

LARGE_MAJORITY = 0.8


def _result(states, seed=1):
    steps = tuple(
        StepRecord(0.1 * (k + 1), float(k), 1.0, 0.0, 0.0, s, False, None, 1.0, 1.0)
        for k, s in enumerate(states)
    )
    return EpisodeResult("sc", "c", seed, FINISHED, None, 0.1 * len(states), 0.1, steps, 0, 0, 0)


def test_compress_collapses_runs():
    assert compress(["a", "a", "b", "b", "a", "c", "c"]) == ("a", "b", "a", "c")
    assert compress([]) == ()


def test_compare_counts_steps_past_the_shorter_episode_as_disagreement():
    pair = compare(_result(["n", "n", "s", "s"]), _result(["n", "n", "s", "s", "s"]))
    assert pair.sequence_agrees and pair.outcome_agrees
    assert pair.step_agreement == pytest.approx(4 / 5)
    assert pair.first_state_difference == 4
    other = compare(_result(["n", "y", "n"]), _result(["n", "n", "n"]))
    assert not other.sequence_agrees and other.step_agreement == pytest.approx(2 / 3)
    assert other.first_state_difference == 1
    with pytest.raises(ValueError, match="different seeds"):
        compare(_result(["n"], seed=1), _result(["n"], seed=2))


def _check(spec, episodes, libsumo_session):
    pairs = [
        cross_check_seed(spec, "proposed", episode_seed(0, i), libsumo_session)
        for i in range(episodes)
    ]
    agreement = Agreement.of(pairs)
    assert agreement.outcome >= LARGE_MAJORITY and agreement.collision >= LARGE_MAJORITY
    assert agreement.sequence >= LARGE_MAJORITY and agreement.step >= LARGE_MAJORITY
    assert agreement.highway_misplaced == 0  # highway-env shows every pedestrian where it was put
    return agreement


def test_backends_agree_on_ten_sc1_seeds(libsumo_session):
    _check(load_scenario("sc1"), 10, libsumo_session)


@pytest.mark.slow
def test_backends_agree_on_a_hundred_sc2_seeds(libsumo_session):
    agreement = _check(load_scenario("sc2"), 100, libsumo_session)
    # What is left differs only where SUMO showed a pedestrian off its placed position.
    assert agreement.sequence_differences_misplaced == round((1 - agreement.sequence) * 100)


def test_cross_check_cli_writes_pairs_and_summary(tmp_path, capsys):
    import csv
    import json

    from pedrisk_sumo.cli.cross_check import main

    out = tmp_path / "cc"
    assert main(["--scenario", "sc1", "--episodes", "2", "--workers", "1", "--out", str(out)]) == 0
    rows = list(csv.DictReader((out / "pairs.csv").read_text().splitlines()))
    assert [int(r["seed"]) for r in rows] == [episode_seed(0, 0), episode_seed(0, 1)]
    assert [int(r["episode"]) for r in rows] == [0, 1]
    doc = json.loads((out / "summary.json").read_text())
    assert doc["agreement"]["episodes"] == 2
    assert "| outcome | collision |" in capsys.readouterr().out


@pytest.mark.parametrize(
    "args", [["--scenario", "sc9"], ["--scenario", "sc1", "--controller", "nope"],
             ["--scenario", "sc1", "--episodes", "0"]],
)  # fmt: skip
def test_cross_check_cli_bad_input_is_exit_2(args, capsys):
    from pedrisk_sumo.cli.cross_check import main

    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.startswith("cross_check.py: error:") and len(err.strip().splitlines()) == 1
