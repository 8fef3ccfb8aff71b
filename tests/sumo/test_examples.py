"""The worked examples, run whole: what the issue's done-criteria count (not times)."""

import re
import subprocess
import sys

import pytest

from pedrisk_sumo.config import UnknownNameError
from pedrisk_sumo.examples import example, run_example
from pedrisk_sumo.sumo.session import SumoSession
from tests.sumo.helpers import ROOT, attach_example


def _run(name, backend, controller="proposed", seed=0):
    with SumoSession(backend) as session:
        return run_example(example(name), session, controller, seed=seed)


def _assert_clean(res):
    assert res.arrived
    assert res.vehicle_collisions == 0 and res.person_collisions == 0
    assert res.red_lights_passed == 0
    assert not res.contacts_moving


@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_the_grid_example_is_driven_clean(backend):
    _assert_clean(_run("grid", backend))


@pytest.mark.parametrize(
    "backend", ["libsumo", pytest.param("traci", marks=pytest.mark.slow)]
)  # the same on both (below); traci takes twice as long
def test_the_city_example_is_driven_clean(backend):
    res = _run("hersfeld", backend)
    _assert_clean(res)
    assert res.states["yielding"] > 0  # it meets pedestrians (and, at seed 0, no red light)


@pytest.mark.slow
def test_the_city_example_is_the_same_on_both_backends():
    a, b = _run("hersfeld", "libsumo"), _run("hersfeld", "traci")
    assert (a.end_time, a.closest, a.states, a.limited_by) == (
        b.end_time,
        b.closest,
        b.states,
        b.limited_by,
    )


def test_the_city_example_is_not_trivially_safe():
    """Driving through at the limit with no eye for anyone (cruise) hits a
    mid-block pedestrian: the example tests the controller."""
    res = _run("hersfeld", "libsumo", "cruise")
    assert res.contacts_moving


@pytest.mark.parametrize("backend", ["libsumo", pytest.param("traci", marks=pytest.mark.slow)])
def test_sumos_own_driver_runs_into_a_jaywalker_it_cannot_see(backend):
    """The reference the city examples' travel times are measured against:
    SUMO's driver sees only the persons SUMO walks, so it drives through the
    mid-block pedestrian a script moves (the observer counts the contact from
    SUMO's positions and the person's displacement; SUMO reports no collision)."""
    res = _run("hersfeld", backend, None)
    assert res.arrived and res.person_collisions == 0
    assert "jaywalker1" in res.contacts_moving
    assert res.closest[1] < 0.0


def test_an_unknown_net_is_named():
    with pytest.raises(
        UnknownNameError,
        match="unknown net 'atlantis'; valid: berlin, grid, hersfeld, hersfeld-rush",
    ):
        example("atlantis")


def test_the_example_script_refuses_an_unknown_net_in_one_line():
    out = attach_example("--net", "atlantis")
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.count("\n") == 1 and "unknown net 'atlantis'" in out.stderr


def test_the_readme_attach_example_prints_what_it_says():
    readme = (ROOT / "README.md").read_text()
    section = readme.split("## The controller on any SUMO net", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    promised = re.search(r"# (arrived [0-9.]+)", code).group(1)
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=True
    )
    assert out.stdout.split() == promised.split()
