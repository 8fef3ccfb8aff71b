"""The driving-policy FSM (paper sec. III-C, Table I, Algorithm 1).

States: normal drive (v_limit), steady drive (alpha1 v_limit), cautious drive
(alpha2 v_limit), yielding, emergency braking. Transitions (Table I):

- e1 normal -> steady: Pr > l_steady;    e2 steady -> normal: Pr <= l_steady
- e3 steady -> cautious: Pr > l_cautious; e4 cautious -> steady: Pr <= l_cautious
- e5 drive -> yielding: a visible pedestrian is to be yielded
- e6 yielding -> drive: no visible pedestrian to be yielded
- e7 emergency -> yielding: TTC_brake >= TTC_emergency
- e8 yielding -> emergency: TTC_brake < TTC_emergency

Readings recorded here, where the paper is ambiguous:

- Algorithm 1 tests ``max_risk > l_steady`` before ``max_risk > l_cautious``
  in both zone branches, which never reaches cautious drive if l_steady <
  l_cautious (which e1-e4 require). Implemented: the intent of the text and of
  Table I, ``Pr > l_cautious`` -> cautious, else ``Pr > l_steady`` -> steady,
  else normal, with each zone's own thresholds; the most cautious zone wins.
- e4 is printed as ``l_steady <= Pr <= l_cautious``; taken literally, a risk
  that drops below l_steady at once would leave the FSM in cautious drive for
  ever. Read as ``Pr <= l_cautious`` (then e2 takes steady back to normal).
- Drive states change one step along the chain normal <-> steady <-> cautious
  per control step (Table I has no normal <-> cautious edge).
- Algorithm 1 decides yielding vs. emergency in the same step a pedestrian
  appears (e5 then at once e8); so does this FSM. From emergency, once no
  pedestrian is to be yielded, e7 then e6 return to driving in one step.
"""

from __future__ import annotations

NORMAL, STEADY, CAUTIOUS, YIELDING, EMERGENCY = (
    "normal",
    "steady",
    "cautious",
    "yielding",
    "emergency",
)
DRIVE_STATES = (NORMAL, STEADY, CAUTIOUS)  #: ordered by caution
STATES = (*DRIVE_STATES, YIELDING, EMERGENCY)


def risk_level(max_risk: float, l_steady: float, l_cautious: float) -> str:
    """The drive state a zone's maximum risk asks for."""
    if max_risk > l_cautious:
        return CAUTIOUS
    if max_risk > l_steady:
        return STEADY
    return NORMAL


def most_cautious(*levels: str) -> str:
    return max(levels, key=DRIVE_STATES.index)


def drive_transition(current: str, wanted: str) -> str:
    """One step of e1-e4 along normal <-> steady <-> cautious towards ``wanted``."""
    i, j = DRIVE_STATES.index(current), DRIVE_STATES.index(wanted)
    return DRIVE_STATES[i + (j > i) - (j < i)]


def next_state(
    current: str, drive: str, wanted: str, yield_needed: bool, brake_ok: bool
) -> tuple[str, str]:
    """(next state, next remembered drive state).

    ``drive`` is the drive state last used (yielding and emergency return to
    it); ``wanted`` the drive state the risk asks for; ``yield_needed`` is e5/e6;
    ``brake_ok`` is TTC_brake >= TTC_emergency (e7) versus < (e8).
    """
    if current not in STATES or drive not in DRIVE_STATES or wanted not in DRIVE_STATES:
        raise ValueError(f"unknown FSM state in ({current!r}, {drive!r}, {wanted!r})")
    if yield_needed:  # e5 from a drive state; e7/e8 between yielding and emergency
        return (YIELDING if brake_ok else EMERGENCY), drive
    if current in DRIVE_STATES:
        nxt = drive_transition(current, wanted)
        return nxt, nxt
    # e6 (from yielding, or from emergency via e7): back to driving, one chain step
    nxt = drive_transition(drive, wanted)
    return nxt, nxt
