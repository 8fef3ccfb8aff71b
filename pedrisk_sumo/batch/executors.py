"""Where jobs run: in this process, a local process pool, or a Dask cluster.

All three give the same results for the same jobs: each episode reloads SUMO
with its own seed and resets its controller, so nothing carries over between
the jobs a worker runs.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any


class InProcess:
    """Runs jobs one after the other here (``--workers 1``)."""

    def run(self, fn: Callable[[Any], Any], jobs: Iterable[Any]) -> Iterator[Any]:
        for job in jobs:
            yield fn(job)

    def close(self) -> None:
        """Stops this process's SUMO (libsumo allows one per process)."""
        from pedrisk_sumo.batch.jobs import close_worker_session

        close_worker_session()


class LocalPool:
    """A pool of worker processes (spawned: each gets its own libsumo)."""

    def __init__(self, workers: int) -> None:
        self._pool = ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"))

    def run(self, fn: Callable[[Any], Any], jobs: Iterable[Any]) -> Iterator[Any]:
        futures = [self._pool.submit(fn, job) for job in jobs]
        try:
            for future in as_completed(futures):
                yield future.result()
        finally:
            for future in futures:
                future.cancel()

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


class DaskCluster:
    """Jobs on an existing Dask cluster (``distributed``); pure=False so every
    job runs even if two are equal."""

    def __init__(self, address: str) -> None:
        from distributed import Client

        self._client = Client(address)

    def run(self, fn: Callable[[Any], Any], jobs: Iterable[Any]) -> Iterator[Any]:
        from distributed import as_completed as dask_completed

        futures = self._client.map(fn, list(jobs), pure=False)
        for future in dask_completed(futures):
            yield future.result()

    def close(self) -> None:
        self._client.close()


def make_executor(workers: int, dask_address: str | None):
    if dask_address:
        return DaskCluster(dask_address)
    return InProcess() if workers == 1 else LocalPool(workers)
