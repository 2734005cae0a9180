"""Stopping a run: Ctrl-C leaves a consistent checkpoint, a dead worker a clear error; both resume."""

import os
import signal
import subprocess
import sys
import time

import pytest

from quadlib.evolution import (GAConfig, PoolEvaluator, RunInterrupted, SerialEvaluator, WorkerDiedError, WorldSpec,
                               evolve, without_timing)
from quadlib.evolution.checkpoint import load_checkpoint

SPHERE = WorldSpec("sphere")
SMALL = GAConfig(population=6, elites=2, pairs=2)  # 6 evaluations, then 4 a generation


class CtrlCAt(SerialEvaluator):
    """The sphere, with a Ctrl-C in the middle of the ``at``-th evaluate call (0-based)."""

    def __init__(self, at: int):
        super().__init__(SPHERE)
        self.at, self.calls = at, 0

    def evaluate(self, genomes):
        if self.calls == self.at:
            self.interrupt(genomes)
        self.calls += 1
        return super().evaluate(genomes)

    def interrupt(self, genomes):
        super().evaluate(genomes[: len(genomes) // 2])  # half the generation done
        raise KeyboardInterrupt


def test_ctrl_c_in_a_generation_leaves_the_last_completed_one_on_disk(tmp_path):
    path = tmp_path / "run.ckpt.json"
    with pytest.raises(RunInterrupted) as stop:
        evolve(SPHERE, generations=5, seed=1, evaluator=CtrlCAt(3), checkpoint=path, stream=None)
    assert (stop.value.generation, stop.value.saved) == (3, 3)
    assert load_checkpoint(path)["state"]["generation"] == 3


def test_ctrl_c_is_still_a_keyboard_interrupt_naming_the_checkpoint(tmp_path):
    path = tmp_path / "run.ckpt.json"
    with pytest.raises(KeyboardInterrupt, match=f"generation 2; the checkpoint {path} holds 2 generations"):
        evolve(SPHERE, generations=5, seed=1, evaluator=CtrlCAt(2), checkpoint=path, stream=None)


def test_ctrl_c_after_the_checkpoint_is_written_reports_that_generation(tmp_path):
    path = tmp_path / "run.ckpt.json"

    def ctrl_c(report, ga):  # called after the generation's checkpoint
        if report["generation"] == 1:
            raise KeyboardInterrupt

    with pytest.raises(RunInterrupted) as stop:
        evolve(SPHERE, generations=5, seed=1, checkpoint=path, callback=ctrl_c, stream=None)
    assert stop.value.saved == load_checkpoint(path)["state"]["generation"] == 2


class SigintAt(CtrlCAt):
    """The sphere, sending this process ``times`` real SIGINTs at the start of the ``at``-th evaluate call."""

    def __init__(self, at: int, times: int = 1):
        super().__init__(at)
        self.times = times

    def interrupt(self, genomes):
        for _ in range(self.times):
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)  # the handler runs between two bytecodes of this thread


def test_a_first_ctrl_c_stops_at_the_end_of_the_generation_under_way_and_saves_it(tmp_path):
    path = tmp_path / "run.ckpt.json"
    with pytest.raises(RunInterrupted) as stop:
        evolve(SPHERE, generations=5, seed=1, evaluator=SigintAt(2), checkpoint=path, stream=None)
    assert stop.value.saved == load_checkpoint(path)["state"]["generation"] == 3


def test_a_second_ctrl_c_stops_at_once(tmp_path):
    path = tmp_path / "run.ckpt.json"
    with pytest.raises(RunInterrupted) as stop:
        evolve(SPHERE, generations=5, seed=1, evaluator=SigintAt(2, times=2), checkpoint=path, stream=None)
    assert stop.value.saved == load_checkpoint(path)["state"]["generation"] == 2


def test_a_run_restores_python_s_ctrl_c_handler():
    evolve(SPHERE, generations=2, seed=1, stream=None)
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_an_interrupted_run_resumes_to_the_uninterrupted_result(tmp_path):
    path = tmp_path / "run.ckpt.json"
    straight = evolve(SPHERE, generations=5, seed=2, stream=None)
    with pytest.raises(RunInterrupted):
        evolve(SPHERE, generations=5, seed=2, evaluator=CtrlCAt(2), checkpoint=path, stream=None)
    resumed = evolve(SPHERE, generations=5, seed=2, checkpoint=path, resume=True, stream=None)
    assert without_timing(resumed.history) == without_timing(straight.history)
    assert resumed.best_genome == straight.best_genome


def test_ctrl_c_without_a_checkpoint_says_there_is_none():
    with pytest.raises(RunInterrupted, match="generation 1; no checkpoint"):
        evolve(SPHERE, generations=3, seed=1, evaluator=CtrlCAt(1), stream=None)


def test_a_killed_worker_names_the_generation_and_leaves_a_checkpoint_that_resumes(tmp_path):
    crash = WorldSpec("crash", options={"after": 7})  # each worker process dies at its 8th evaluation
    path = tmp_path / "run.ckpt.json"
    with PoolEvaluator(crash, workers=1) as pool, pytest.raises(WorkerDiedError) as failure:
        evolve(crash, SMALL, generations=3, seed=5, evaluator=pool, checkpoint=path, stream=None)
    assert "generation 1 failed: a worker process died" in str(failure.value)
    assert f"the last checkpoint ({path}, 1 generations) is intact" in str(failure.value)
    assert load_checkpoint(path)["state"]["generation"] == 1
    with PoolEvaluator(crash, workers=1) as fresh:  # a new worker: 4 evaluations finish generation 1
        resumed = evolve(crash, SMALL, generations=2, seed=5, evaluator=fresh, checkpoint=path, resume=True,
                         stream=None)
    straight = evolve(SPHERE, SMALL, generations=2, seed=5, stream=None)  # the crash world scores as the sphere
    assert without_timing(resumed.history) == without_timing(straight.history)


def test_ctrl_c_on_the_command_line_prints_the_resume_command_and_exits_130(tmp_path):
    out, ckpt = tmp_path / "run.json", tmp_path / "run.ckpt.json"
    command = [sys.executable, "-m", "quadlib", "evolve", "--world", "2d", "--steps", "200", "--population", "4",
               "--generations", "100000", "--seed", "3", "--quiet", "--out", str(out), "--checkpoint", str(ckpt)]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               env={**os.environ, "PYTHONWARNINGS": "ignore"})
    deadline = time.monotonic() + 120
    while not ckpt.exists() and time.monotonic() < deadline and process.poll() is None:
        time.sleep(0.1)
    time.sleep(0.3)  # into a later generation: one CI run saw SIGABRT when the signal met the first checkpoint write
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    saved = load_checkpoint(ckpt)["state"]["generation"]
    assert process.returncode == 130 and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    assert f"{ckpt} holds {saved} of 100000 generations; resume with: python -m quadlib evolve" in err
    assert err.strip().endswith(f"--checkpoint {ckpt} --resume") and not out.exists()
