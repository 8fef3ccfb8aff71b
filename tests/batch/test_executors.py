"""A worker that dies under a job (a SUMO segfault) costs that job alone."""

import os
import signal

import pytest

from pedrisk_sumo.batch.executors import InlineExecutor, LocalPool, completed, open_executor
from pedrisk_sumo.batch.jobs import run_job
from pedrisk_sumo.batch.overrides import RunConfig
from pedrisk_sumo.batch.runner import Evaluation, evaluate
from pedrisk_sumo.controllers import ControllerConfig
from pedrisk_sumo.scenario.spec import load_scenario

pytestmark = pytest.mark.skipif(os.name != "posix", reason="kills a worker with SIGSEGV")

DEADLY = {3, 7}


def _square_or_die(k: int) -> int:
    if k in DEADLY:
        os.kill(os.getpid(), signal.SIGSEGV)  # as a crashing libsumo does
    return k * k


def test_a_dead_worker_loses_its_job_and_the_others_finish():
    lost = []
    with open_executor(2) as pool:
        assert isinstance(pool, LocalPool)
        results = list(completed(pool, _square_or_die, range(12), lambda k, exc: lost.append(k)))
    assert sorted(lost) == sorted(DEADLY)
    assert sorted(r for r in results if r is not None) == [
        k * k for k in range(12) if k not in DEADLY
    ]


def test_without_a_handler_the_death_is_raised():
    from concurrent.futures.process import BrokenProcessPool

    with open_executor(2) as pool, pytest.raises(BrokenProcessPool):
        list(completed(pool, _square_or_die, range(5)))


def test_the_inline_executor_still_gives_results_in_order():
    assert list(completed(InlineExecutor(), lambda k: k + 1, range(3))) == [1, 2, 3]


def _die_on_episode_1(job):
    if job.episode == 1:
        os.kill(os.getpid(), signal.SIGSEGV)
    return run_job(job)


def test_a_sweep_records_the_dead_workers_episode_and_goes_on(tmp_path):
    ev = Evaluation(RunConfig(load_scenario("sc1"), ControllerConfig()), ("b1",), 4, 0)
    with open_executor(2) as pool:
        result = evaluate(ev, tmp_path, pool, job_fn=_die_on_episode_1)
    assert result.errors == 1
    errors = (tmp_path / "errors.csv").read_text().splitlines()
    assert len(errors) == 2 and errors[1].startswith("sc1,b1,1,") and "WorkerDied" in errors[1]
    episodes = (tmp_path / "episodes.csv").read_text().splitlines()[1:]
    assert sorted(int(line.split(",")[2]) for line in episodes) == [0, 2, 3]
