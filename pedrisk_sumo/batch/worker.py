"""The SUMO session a process keeps for all the jobs it runs.

libsumo allows one simulation per process, and starting SUMO costs more than
loading an episode: a worker process (or the main process, for ``--workers
1``) starts one session on its first job and reloads it for every later one;
a failed job closes it, and the next one starts a new one.
"""

from __future__ import annotations

from pedrisk_sumo.sumo.session import SumoSession

_session: SumoSession | None = None


def worker_session(transport: str = "libsumo") -> SumoSession:
    """This process's SUMO session over ``transport`` (libsumo or traci), started on first use."""
    global _session
    if _session is None or _session.backend != transport:
        close_worker_session()
        _session = SumoSession(transport)
    return _session


def close_worker_session() -> None:
    """Stop this process's SUMO session (if any)."""
    global _session
    session, _session = _session, None
    if session is not None:
        session.close()


def kill_worker_sumo() -> None:
    """Kill this process's SUMO at once (a traci sumo; libsumo goes with the
    process): for a worker about to exit because its parent died."""
    if _session is not None:
        _session.kill()
