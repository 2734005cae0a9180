"""A dead pool names its likely cause: a script that starts a pool without ``if __name__ == "__main__":``."""

import subprocess
import sys
import types

from quadlib.evolution import evaluators

SCRIPT = """from quadlib.evolution import GAConfig, WorldSpec, evolve
{indent}evolve(WorldSpec("sphere"), GAConfig.paper(0.12, population=4), generations=1, workers=2, stream=None)
{indent}print("done")
"""


def run_script(tmp_path, guarded: bool):
    text = SCRIPT.format(indent="    " if guarded else "")
    if guarded:
        text = text.replace("\n    evolve", "\nif __name__ == '__main__':\n    evolve", 1)
    path = tmp_path / "script.py"
    path.write_text(text)
    return subprocess.run([sys.executable, str(path)], capture_output=True, text=True, timeout=300, cwd=tmp_path)


def test_a_script_without_the_main_guard_is_told_to_add_it(tmp_path):
    done = run_script(tmp_path, guarded=False)
    assert done.returncode != 0
    assert 'without `if __name__ == "__main__":`' in done.stderr and "script.py" in done.stderr


def test_the_same_script_with_the_guard_runs(tmp_path):
    done = run_script(tmp_path, guarded=True)
    assert done.returncode == 0 and done.stdout.strip() == "done", done.stderr


def _main_file(monkeypatch, tmp_path, text):
    path = tmp_path / "main.py"
    path.write_text(text)
    monkeypatch.setitem(sys.modules, "__main__", types.SimpleNamespace(__file__=str(path)))


def test_a_guarded_script_gets_the_usual_causes(monkeypatch, tmp_path):
    _main_file(monkeypatch, tmp_path, 'if "__main__" == __name__:\n    pass\n')
    assert evaluators.why_workers_died() == evaluators._DIED


def test_a_session_without_a_script_gets_the_usual_causes(monkeypatch):
    monkeypatch.setitem(sys.modules, "__main__", types.SimpleNamespace())
    assert "out of memory" in evaluators.why_workers_died()
