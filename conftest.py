"""Course-wide pytest hooks: the ``slow`` marker, and how long each notebook took (the budget is 120 s each).

The quick loop is ``python -m pytest -m "not slow" tests/``. A test is marked slow here, centrally,
so that no test file has to remember to: every notebook (nbval), and every test that starts
processes -- its own code, a fixture it uses or a helper of its module (followed through helpers
that call helpers) mentions one of ``PROCESS_WORDS`` or asks for two or more workers -- and the
few long single-process computations named in ``LONG_FIXTURES`` and ``LONG_TESTS``.
"""

import inspect
import os
import signal
import re
from collections import defaultdict

import pytest

NOTEBOOK_BUDGET_S = 120.0
# nbval keeps no widget state: the notebooks' sliders show their static figure (quadlib.course.widgets)
os.environ.setdefault("QUADLIB_STATIC_WIDGETS", "1")
_notebook_seconds: dict[str, float] = defaultdict(float)

# What, in a test's source, means "this starts processes": subprocess CLIs, pools, Dask clusters.
PROCESS_WORDS = ("subprocess", "sys.executable", "PoolEvaluator", "LocalCluster", "ProcessPoolExecutor",
                 "multiprocessing")
# workers=2, "--workers", "2", n_workers=3 ...: a pool of two or more processes
MANY_WORKERS = re.compile(r"""workers["']?\s*[=,:]\s*["']?(?:[2-9]|[1-9][0-9]+)\b""")
# Long computations in one process (each took over 5 s on the 2-core machine, under load), named
# (test module, fixture or test function); a renamed one only drops back into the quick loop.
LONG_FIXTURES = {("test_sensitivity", "tiny_sweep"), ("test_analysis", "real"), ("test_paper_claims", "runs"),
                 ("test_evolution_evaluators", "serial_history")}
LONG_TESTS = {("test_beyond_cli", "test_the_result_records_the_exact_command"),
              ("test_evolution_operators", "test_first_parents_are_drawn_proportionally_to_the_weights"),
              ("test_world3d", "test_restored_world_equals_a_fresh_world_whatever_ran_before"),
              ("test_sensitivity", "test_a_run_reports_distance_fitness_and_name"),
              ("test_evolution_evaluators", "test_an_elites_carried_fitness_equals_its_re_simulation"),
              ("test_beyond_compare", "test_cmaes_candidates_stay_inside_the_bounds_while_it_climbs_to_the_edge"),
              ("test_beyond_fidelity", "test_agreement_is_one_for_the_reference_and_measured_for_the_rest")}


def _source(obj) -> str:
    try:
        return inspect.getsource(obj)
    except (OSError, TypeError):
        return ""


def _starts_processes(source: str) -> bool:
    return any(word in source for word in PROCESS_WORDS) or bool(MANY_WORKERS.search(source))


def _process_helpers(module) -> set[str]:
    """Names of the module's own functions and classes that start processes, directly or through another."""
    own = {name: _source(obj) for name, obj in vars(module).items()
           if (inspect.isfunction(obj) or inspect.isclass(obj)) and getattr(obj, "__module__", None) == module.__name__}
    slow = {name for name, source in own.items() if _starts_processes(source)}
    grew = True
    while grew:
        more = {name for name, source in own.items() if name not in slow
                and any(re.search(rf"\b{re.escape(helper)}\b", source) for helper in slow)}
        slow |= more
        grew = bool(more)
    return slow


def _is_long(item) -> bool:
    module = item.module.__name__.rsplit(".", 1)[-1]
    return ((module, item.function.__name__) in LONG_TESTS
            or any((module, name) in LONG_FIXTURES for name in item.fixturenames))


def _is_slow(item, helpers: set[str]) -> bool:
    if _is_long(item):
        return True
    sources = [_source(item.function)]
    for defs in item._fixtureinfo.name2fixturedefs.values():
        sources += [_source(d.func) for d in defs if getattr(d.func, "__module__", None) == item.module.__name__]
    return any(_starts_processes(source) or any(re.search(rf"\b{re.escape(h)}\b", source) for h in helpers)
               for source in sources)


def pytest_collection_modifyitems(config, items):
    helpers: dict[str, set[str]] = {}
    for item in items:
        if item.nodeid.split("::", 1)[0].endswith(".ipynb"):
            item.add_marker(pytest.mark.slow)
            continue
        module = getattr(item, "module", None)
        if module is None or not hasattr(item, "function"):
            continue
        if module.__name__ not in helpers:
            helpers[module.__name__] = _process_helpers(module)
        if _is_slow(item, helpers[module.__name__]):
            item.add_marker(pytest.mark.slow)


def pytest_runtest_logreport(report):
    path = report.nodeid.split("::", 1)[0]
    if path.endswith(".ipynb"):
        _notebook_seconds[path] += report.duration


def pytest_terminal_summary(terminalreporter):
    if not _notebook_seconds:
        return
    terminalreporter.section("notebook run times (budget %.0f s each)" % NOTEBOOK_BUDGET_S)
    for path, seconds in sorted(_notebook_seconds.items()):
        flag = "  OVER BUDGET" if seconds > NOTEBOOK_BUDGET_S else ""
        terminalreporter.write_line(f"{seconds:7.1f} s  {path}{flag}")


def pytest_runtest_setup(item):
    """Every test starts with Python's own Ctrl-C handler in place.

    Something run in the test process before (otter-grader's in-process grading of the course's
    editions, say) can leave SIGINT ignored; processes started later inherit an ignored SIGINT, and
    the tests that press Ctrl-C on a child (tests/test_evolution_interrupts.py,
    tests/test_evaluator_workers.py) would see it do nothing.
    """
    if signal.getsignal(signal.SIGINT) is not signal.default_int_handler:
        signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture(scope="session")
def reference_build():
    """For a test that pins a number only the reference pybullet wheel produces (the original simulator's
    final positions, the README's table, a saved run replaying to its saved fitness): it runs on the
    reference wheel (a difference there is a bug: it fails) and on any build that reproduces the original's
    floats, and is skipped, saying why, on a build whose floats differ (docs/platforms.md)."""
    from quadlib.worlds.reference import expects_the_original, pybullet_build
    if not expects_the_original():
        pytest.skip(f"{pybullet_build()} does not reproduce the original simulator's floats (another build: the "
                    "chaotic gaits part); this test pins the reference wheel's own numbers (docs/platforms.md)")
