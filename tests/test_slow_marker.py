"""What conftest.py marks slow (left out of the quick loop, ``python -m pytest -m "not slow"``)."""

import pytest

from conftest import _starts_processes


@pytest.mark.parametrize("source", [
    'subprocess.run([sys.executable, "-m", "quadlib"])',
    "with PoolEvaluator(SPEC, workers=1) as pool:",
    "LocalCluster(n_workers=1, processes=True)",
    "sweep(['boogie'], workers=2)",
    'main(["evolve", "--workers", "2"])',
])
def test_code_that_starts_processes_is_slow(source):
    assert _starts_processes(source)


@pytest.mark.parametrize("source", [
    "sweep(['boogie'], workers=1)",
    'main(["evolve", "--workers", "1"])',
    "ThreadPoolExecutor(2)",
    "world.rollout('trot')",
])
def test_code_in_one_process_is_not_slow(source):
    assert not _starts_processes(source)

