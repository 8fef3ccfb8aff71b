"""Every transition of Table I, exhaustively."""

import itertools

import pytest

from pedrisk_sumo.core.fsm import (
    CAUTIOUS,
    DRIVE_STATES,
    EMERGENCY,
    NORMAL,
    STATES,
    STEADY,
    YIELDING,
    most_cautious,
    next_state,
    risk_level,
)

L_STEADY, L_CAUTIOUS = 0.3, 0.6


def test_risk_levels_follow_the_thresholds():
    assert risk_level(0.3, L_STEADY, L_CAUTIOUS) == NORMAL  # e2: Pr <= l_steady
    assert risk_level(0.31, L_STEADY, L_CAUTIOUS) == STEADY  # e1: Pr > l_steady
    assert risk_level(0.6, L_STEADY, L_CAUTIOUS) == STEADY  # e4: Pr <= l_cautious
    assert risk_level(0.61, L_STEADY, L_CAUTIOUS) == CAUTIOUS  # e3: Pr > l_cautious
    assert most_cautious(NORMAL, CAUTIOUS, STEADY) == CAUTIOUS


def expected(current, drive, wanted, yield_needed, brake_ok):
    """Table I, written out independently of the implementation."""
    if yield_needed:
        return YIELDING if brake_ok else EMERGENCY  # e5 (+e8), e8, e7
    base = current if current in DRIVE_STATES else drive  # e6 returns to the last drive state
    step = {
        (NORMAL, STEADY): STEADY,
        (NORMAL, CAUTIOUS): STEADY,  # e1
        (STEADY, NORMAL): NORMAL,  # e2
        (STEADY, CAUTIOUS): CAUTIOUS,  # e3
        (CAUTIOUS, STEADY): STEADY,
        (CAUTIOUS, NORMAL): STEADY,  # e4
    }
    return step.get((base, wanted), base)


@pytest.mark.parametrize(
    "current, drive, wanted, yield_needed, brake_ok",
    list(itertools.product(STATES, DRIVE_STATES, DRIVE_STATES, (False, True), (False, True))),
)
def test_every_transition(current, drive, wanted, yield_needed, brake_ok):
    state, new_drive = next_state(current, drive, wanted, yield_needed, brake_ok)
    assert state == expected(current, drive, wanted, yield_needed, brake_ok)
    assert new_drive in DRIVE_STATES
    if state in DRIVE_STATES:
        assert new_drive == state


def test_named_edges():
    assert next_state(NORMAL, NORMAL, STEADY, False, True)[0] == STEADY  # e1
    assert next_state(STEADY, STEADY, NORMAL, False, True)[0] == NORMAL  # e2
    assert next_state(STEADY, STEADY, CAUTIOUS, False, True)[0] == CAUTIOUS  # e3
    assert next_state(CAUTIOUS, CAUTIOUS, STEADY, False, True)[0] == STEADY  # e4
    assert next_state(STEADY, STEADY, STEADY, True, True)[0] == YIELDING  # e5
    assert next_state(YIELDING, STEADY, STEADY, False, True)[0] == STEADY  # e6
    assert next_state(EMERGENCY, NORMAL, NORMAL, True, True)[0] == YIELDING  # e7
    assert next_state(YIELDING, NORMAL, NORMAL, True, False)[0] == EMERGENCY  # e8


def test_unknown_state_is_an_error():
    with pytest.raises(ValueError):
        next_state("cruising", NORMAL, NORMAL, False, True)
