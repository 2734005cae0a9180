"""Dependencies point one way: cli -> course -> viz -> (evolution | analysis) -> worlds -> body -> core.

The contracts are in pyproject.toml ([tool.importlinter]); import-linter checks every import in
quadlib, including the ones inside functions.
"""

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_imports_keep_the_layers_and_the_library_never_imports_the_course():
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])))
    run = subprocess.run([sys.executable, "-c", "from importlinter.cli import lint_imports_command; "
                          "lint_imports_command()", "--config", "pyproject.toml", "--no-cache", "--no-logo"],
                         cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout[run.stdout.find("Broken contracts"):] + run.stderr
