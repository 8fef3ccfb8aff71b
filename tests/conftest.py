"""Shared fixtures. Nets are built into a per-session temporary cache so tests
never depend on (or pollute) the user's cache."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True, scope="session")
def _net_cache(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    mp.setenv("PEDRISK_SUMO_CACHE", str(tmp_path_factory.mktemp("net-cache")))
    yield
    mp.undo()


@pytest.fixture()
def libsumo_session():
    from pedrisk_sumo.sumo.session import SumoSession

    with SumoSession("libsumo") as session:
        yield session
