"""Pool workers never outlive their parent; dead workers, tasks, map and Dask versions are handled clearly."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from quadlib.bounds import GeneBounds
from quadlib.errors import ConfigError, WorkerDiedError
from quadlib.evolution import PoolEvaluator, SerialEvaluator, WorldSpec
from quadlib.evolution.evaluators import check_worker_versions, software_versions
from quadlib.course.experiments.sweep2d import FinalX
from quadlib.worlds.toy import SphereWorld

HANGING_PARENT = textwrap.dedent("""
    import json, sys, time
    import numpy as np
    from quadlib.bounds import GeneBounds
    from quadlib.evolution import PoolEvaluator, WorldSpec

    if __name__ == "__main__":
        with PoolEvaluator(WorldSpec("sphere"), workers=2) as pool:
            pool.evaluate(GeneBounds.paper(0.12).sample(np.random.default_rng(0), 4))
            print(json.dumps(pool.worker_pids()), flush=True)
            time.sleep(600)
""")


def genomes(n, seed=0):
    return GeneBounds.paper(0.12).sample(np.random.default_rng(seed), n)


def _running(pid) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().rsplit(")", 1)[1].split()[0] != "Z"  # a zombie has stopped running
    except FileNotFoundError:
        return False


def _workers_left_after(sig, within=5.0) -> list:
    parent = subprocess.Popen([sys.executable, "-c", HANGING_PARENT], stdout=subprocess.PIPE, text=True)
    try:
        pids = json.loads(parent.stdout.readline())
        assert pids and all(_running(pid) for pid in pids)
        parent.send_signal(sig)
        parent.wait(timeout=30)
        deadline = time.monotonic() + within
        while time.monotonic() < deadline and any(_running(pid) for pid in pids):
            time.sleep(0.1)
        return [pid for pid in pids if _running(pid)]
    finally:
        if parent.poll() is None:
            parent.kill()


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM, signal.SIGINT], ids=["SIGKILL", "SIGTERM", "Ctrl-C"])
def test_no_pool_worker_runs_on_once_its_parent_is_gone(sig):
    left = _workers_left_after(sig)
    for pid in left:  # do not leave them behind even when the test fails
        os.kill(pid, signal.SIGKILL)
    assert left == []


def test_a_worker_that_dies_while_evaluating_raises_worker_died_error():
    with PoolEvaluator(WorldSpec("crash", options={"after": 1}), workers=1) as pool:
        with pytest.raises(WorkerDiedError, match="a worker process died while evaluating"):
            pool.evaluate(genomes(3))


def test_a_task_gives_the_same_results_serially_and_on_a_pool():
    task, batch = FinalX(SphereWorld(), steps=10), genomes(5, seed=1)
    serial = SerialEvaluator(task).evaluate(batch)
    with PoolEvaluator(task, workers=2, chunksize=2) as pool:
        assert pool.evaluate(batch).tolist() == serial.tolist()
        assert pool.evaluations == 5


def test_map_runs_any_function_in_order_serially_and_on_a_pool():
    items = list(range(7))
    assert SerialEvaluator().map(abs, [-i for i in items]) == items
    with PoolEvaluator(workers=2) as pool:
        assert pool.map(abs, [-i for i in items], chunksize=3) == items


def test_an_evaluator_without_a_task_says_it_can_only_map():
    with pytest.raises(ConfigError, match="only map"):
        SerialEvaluator().evaluate(genomes(1))


def test_a_world_spec_counts_the_worlds_it_built():
    evaluator = SerialEvaluator(WorldSpec("sphere", steps=7))  # a spec no other test uses: not yet cached
    evaluator.evaluate(genomes(3))
    assert (evaluator.evaluations, evaluator.worlds_built) == (3, 1)


class FakeClient:
    """Answers ``client.run(software_versions)`` as a cluster with these workers would."""

    def __init__(self, **workers):
        self.workers = workers

    def run(self, fn):
        assert fn is software_versions
        return dict(self.workers)


def test_dask_workers_with_our_versions_pass_the_check():
    check_worker_versions(FakeClient(**{"tcp://a:1": software_versions(), "tcp://b:2": software_versions()}))


def test_a_dask_worker_with_another_pybullet_is_refused_naming_both_versions():
    theirs = software_versions() | {"pybullet": "2.0.0"}
    with pytest.raises(ConfigError, match=r"tcp://b:2 has pybullet 2\.0\.0, this client has pybullet ") as failure:
        check_worker_versions(FakeClient(**{"tcp://a:1": software_versions(), "tcp://b:2": theirs}))
    assert software_versions()["pybullet"] in str(failure.value)


def test_the_dask_evaluator_checks_versions_before_the_first_batch():
    from quadlib.evolution import DaskEvaluator

    client = FakeClient(**{"tcp://a:1": software_versions() | {"quadlib": "0.0.1"}})
    with pytest.raises(ConfigError, match="quadlib 0.0.1"):
        DaskEvaluator(WorldSpec("sphere"), client).evaluate(genomes(2))
