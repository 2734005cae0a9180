"""Saved results of the experiments: plain JSON in ``data/results/beyond_<name>.json``.

Each file holds ``{"experiment", "command", "settings", "elapsed_s", "machine",
"quadlib_version", ...results}``; ``command`` is the exact command line that
made it (``quadlib beyond <name> ...``), so a reader can re-run it.
"""

from __future__ import annotations

import os
import platform
from importlib import resources
from pathlib import Path

from quadlib.io import read_json, saved_file

EXPERIMENTS = ("coevolve", "compare", "robust", "fidelity")


def result_path(name: str) -> Path:
    """Where the shipped result of experiment ``name`` lives (inside the installed package data)."""
    if name not in EXPERIMENTS:
        raise ValueError(f"unknown experiment {name!r}; experiments are {', '.join(EXPERIMENTS)}")
    return Path(str(resources.files("quadlib.data").joinpath("results", f"beyond_{name}.json")))


def load_result(name_or_path) -> dict:
    """A saved result: by experiment name (``"compare"``) or by file path (``quadlib.io.saved_file``'s rule)."""
    name = str(name_or_path)
    hint = f": make it with `quadlib beyond {name if name in EXPERIMENTS else '<experiment>'} --out PATH`"
    return read_json(saved_file(name_or_path, "results", "experiment result", prefix="beyond_", hint=hint),
                     "experiment result")


def machine() -> dict:
    """What ran it: for reading the timings."""
    return {"cpu_count": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version(),
            "load_average_at_end": list(os.getloadavg()) if hasattr(os, "getloadavg") else None}


def save_result(path, name: str, command: str, result: dict, elapsed_s: float) -> dict:
    """Write ``result`` with its provenance as plain JSON (no NaN: written as null)."""
    from quadlib import __version__
    from quadlib.io import write_json_atomic

    data = {"experiment": name, "command": command, "elapsed_s": round(elapsed_s, 1), "machine": machine(),
            "quadlib_version": __version__, **result}
    write_json_atomic(path, _no_nan(data))
    return data


def _no_nan(value):
    if isinstance(value, float):
        return value if value == value and abs(value) != float("inf") else None
    if isinstance(value, dict):
        return {k: _no_nan(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_no_nan(v) for v in value]
    return value
