"""Where jobs run: ``concurrent.futures`` executors, and the jobs' results as they finish.

:func:`open_executor` gives an :class:`~concurrent.futures.Executor`: this
process (:class:`InlineExecutor`, ``--workers 1``), a local
:class:`~concurrent.futures.ProcessPoolExecutor` of spawned workers (each its
own libsumo), or an existing Dask cluster
(``distributed.Client.get_executor``). All of them give the same results for
the same jobs: each episode reloads SUMO with its own seed and resets its
controller, so nothing carries over between the jobs a worker runs.
:func:`completed` runs jobs on any of them and yields their results as they
finish.

A local pool's workers end with the process that started them, however it
ends (even by SIGKILL, which runs no clean-up): each worker asks Linux for a
SIGTERM when its parent dies (``prctl(PR_SET_PDEATHSIG)``) and, everywhere,
watches its parent from a thread; either way it kills its SUMO (a ``sumo``
started for traci; libsumo runs inside the worker) and exits at once.
"""

from __future__ import annotations

import contextlib
import ctypes
import multiprocessing
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Executor, Future, ProcessPoolExecutor, as_completed
from typing import Any

from pedrisk_sumo.batch.worker import close_worker_session, kill_worker_sumo

#: How often a worker checks that its parent is alive [s]; chosen here: an
#: orphan is gone within a second, at no measurable cost.
PARENT_POLL_S = 0.5
_PR_SET_PDEATHSIG = 1  #: prctl option, from <linux/prctl.h>


def watch_parent(parent_pid: int) -> None:
    """Make this process end, with its SUMO, when ``parent_pid`` (its parent)
    dies: a pool worker's initializer (it runs on the worker's main thread)."""
    signal.signal(signal.SIGTERM, _exit_now)
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):  # no prctl: the thread alone
            ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, int(signal.SIGTERM))
    if os.getppid() != parent_pid:  # the parent died before the request took effect
        _exit_now()
    threading.Thread(
        target=_exit_when_orphaned, args=(parent_pid,), name="pedrisk-watch-parent", daemon=True
    ).start()


def _exit_when_orphaned(parent_pid: int) -> None:
    while os.getppid() == parent_pid:
        time.sleep(PARENT_POLL_S)
    _exit_now()


def _exit_now(*_: object) -> None:
    """Kill this worker's SUMO and exit, with no clean-up: nobody is left to
    collect its results (also the SIGTERM handler)."""
    kill_worker_sumo()
    os._exit(1)


class InlineExecutor(Executor):
    """An executor that runs each job here, when it is submitted (``--workers 1``)."""

    #: A job's result is there when submit returns (:func:`completed` submits one at a time).
    runs_on_submit = True

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> Future:
        future: Future = Future()
        future.set_running_or_notify_cancel()
        try:
            future.set_result(fn(*args, **kwargs))
        except Exception as exc:  # noqa: BLE001 - the future holds it, as a pool's would
            future.set_exception(exc)
        return future


@contextlib.contextmanager
def open_executor(workers: int, dask_address: str | None = None) -> Iterator[Executor]:
    """An executor for a ``with`` block: a Dask cluster's (``dask_address``), this
    process (``workers == 1``) or a pool of ``workers`` spawned processes. At the
    end of the block a pool is shut down (its queued jobs cancelled), the Dask
    client closed, and this process's SUMO stopped."""
    if dask_address:
        from distributed import Client

        client = Client(dask_address)
        try:
            yield client.get_executor(pure=False)  # pure=False: equal jobs all run
        finally:
            client.close()
    elif workers == 1:
        try:
            yield InlineExecutor()
        finally:
            close_worker_session()
    else:
        pool = ProcessPoolExecutor(
            workers,
            mp_context=multiprocessing.get_context("spawn"),
            initializer=watch_parent,
            initargs=(os.getpid(),),
        )
        try:
            yield pool
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


def completed(executor: Executor, fn: Callable[[Any], Any], jobs: Iterable[Any]) -> Iterator[Any]:
    """``fn(job)`` of every job, in the order they finish (a job's exception is
    raised when its turn comes). Jobs not yet finished are cancelled when the
    caller stops early. An executor that runs each job as it is submitted
    (:class:`InlineExecutor`) gets one at a time, so results still come as
    they finish."""
    if getattr(executor, "runs_on_submit", False):
        for job in jobs:
            yield executor.submit(fn, job).result()
        return
    futures = [executor.submit(fn, job) for job in jobs]
    try:
        for future in as_completed(futures):
            yield future.result()
    finally:
        for future in futures:
            future.cancel()
