"""docs/batch.md's cluster script runs as printed, on its local cluster of
two workers (dask-jobqueue is not needed for that), and gives the rows of a
local run; its Slurm and PBS clusters make the job scripts it promises."""

import re
from pathlib import Path

import pytest

from pedrisk_sumo.cli.run_sumo import main

DOC = Path(__file__).resolve().parents[2] / "docs" / "batch.md"


def _script() -> str:
    section = DOC.read_text().split("## Scaling:", 1)[1].split("\n## ", 1)[0]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def _namespace() -> dict:
    namespace = {"__name__": "docs_batch_cluster"}  # not __main__: run its pieces
    exec(compile(_script(), str(DOC), "exec"), namespace)  # noqa: S102 - our own docs
    return namespace


@pytest.mark.parametrize("kind", ["slurm", "pbs"])
def test_the_cluster_scripts_batch_jobs_run_one_episode_per_worker_process(kind, monkeypatch):
    dask_jobqueue = pytest.importorskip("dask_jobqueue")  # the test extra installs it
    cls = {"slurm": dask_jobqueue.SLURMCluster, "pbs": dask_jobqueue.PBSCluster}[kind]
    asked = []
    # no batch system here: record what the recipe asks for (and what Dask asks itself)
    monkeypatch.setattr(cls, "scale", lambda self, *args, **kw: asked.append((args, kw)))
    with _namespace()["make_cluster"](kind) as cluster:
        script = cluster.job_script()
    assert ((), {"jobs": 8}) in asked
    assert "source ~/pedrisk_sumo/.venv/bin/activate" in script
    assert "--nthreads 1" in script and "--nworkers 8" in script  # one thread per process
    limit = re.search(r"--memory-limit ([0-9.]+)MiB", script)
    assert limit and float(limit.group(1)) > 300  # a worker's peak RSS is about 260 MB
    assert ("--cpus-per-task=8" if kind == "slurm" else "ncpus=8") in script


# About a minute on 2 cores (a Dask LocalCluster's start-up and two SUMO
# workers): out of the default run, run with -m slow.
@pytest.mark.slow
def test_the_cluster_script_runs_on_its_local_cluster(tmp_path):
    namespace = _namespace()
    assert namespace["KIND"] == "local" and "--dask" not in namespace["ARGS"]
    small = ["--scenario", "sc1", "--episodes", "2", "--controllers", "b1,proposed", "--quiet"]
    with namespace["make_cluster"]("local") as cluster:
        assert (
            main([*small, "--dask", cluster.scheduler_address, "--out", str(tmp_path / "d")]) == 0
        )
    assert main([*small, "--workers", "1", "--out", str(tmp_path / "w1")]) == 0
    rows = [sorted((tmp_path / d / "episodes.csv").read_text().splitlines()) for d in ("d", "w1")]
    assert rows[0] == rows[1] and len(rows[0]) == 1 + 4
