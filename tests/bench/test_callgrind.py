"""The callgrind workloads run natively (nothing is counted there; no count is asserted)."""

import pytest

from pedrisk_sumo.bench import callgrind
from pedrisk_sumo.controllers import make_controller
from pedrisk_sumo.episode import drive
from pedrisk_sumo.scenario.generator import generate
from pedrisk_sumo.scenario.spec import load_scenario
from pedrisk_sumo.sumo.world import SumoStreetWorld

SC1 = load_scenario("sc1")


def test_a_counted_call_is_the_call():
    assert callgrind.counted(divmod, 7, 2) == (3, 1)


class _Asked:
    """A controller that keeps what it is asked and what it answers."""

    def __init__(self, name):
        self.inner, self.asked, self.answers = make_controller(name), [], []

    def reset(self):
        self.inner.reset()

    def act(self, snapshot):
        self.asked.append(snapshot)
        self.answers.append(self.inner.act(snapshot))
        return self.answers[-1]


def test_the_bare_workload_counts_the_steps_cruise_drives(libsumo_session):
    world = SumoStreetWorld(libsumo_session, SC1)
    steps = callgrind.bare(world, SC1, [1, 2])
    asked = _Asked("cruise")
    for seed in (1, 2):
        drive(world, generate(SC1, seed), SC1, asked, "cruise", end_on_collision=False)
    assert steps == len(asked.asked) > 0


def test_the_act_workload_replays_each_snapshot_the_controller_was_asked(libsumo_session):
    world = SumoStreetWorld(libsumo_session, SC1)
    episodes = callgrind.record(world, SC1, "proposed", [1])
    asked = _Asked("proposed")
    drive(world, generate(SC1, 1), SC1, asked, "proposed")
    assert len(episodes[0]) == len(asked.asked) > 0
    assert callgrind.act("proposed", episodes) == len(episodes[0])
    replayed = _Asked("proposed")
    replayed.reset()
    for snapshot in episodes[0]:  # the same snapshots, the same decisions
        replayed.act(snapshot)
    assert replayed.answers == asked.answers


def test_the_total_is_read_from_callgrinds_summary(tmp_path):
    out = tmp_path / "callgrind.out"
    out.write_text("version: 1\nevents: Ir\nsummary: 1234\nfl=x\n")
    assert callgrind.total_instructions(out) == 1234
    out.write_text("events: Ir\n")
    with pytest.raises(ValueError, match="no summary"):
        callgrind.total_instructions(out)


def test_the_front_end_prints_the_count(capsys):
    assert callgrind.main(["bare", "--scenario", "sc1", "--episodes", "1"]) == 0
    assert '"steps": ' in capsys.readouterr().out.splitlines()[-1]
