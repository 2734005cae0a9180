"""Checkpoints: the whole state of a run as one JSON file, written atomically.

A checkpoint holds the run's settings (``run_settings``: GA config, world spec,
seed) and the GA's state after a generation (population, fitness, RNG state,
history). It is written to a temporary file in the same folder, flushed to disk,
then moved over the old one with ``os.replace``: a crash mid-write leaves the
previous checkpoint whole.

Floats are written with Python's ``repr``, so they come back bit for bit; a
non-finite fitness is written as ``null`` (it ranks as the worst either way).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from quadlib.errors import CheckpointError
from quadlib.io import write_json_atomic  # noqa: F401  (re-exported for older imports)
from quadlib.gait import GENE_NAMES

FORMAT = "quadlib.evolution.checkpoint"
VERSION = 1
COMPARED = ("ga", "world", "seed")  # the settings a resume must match (not the number of generations)


def save_checkpoint(path, settings: dict, state: dict) -> None:
    write_json_atomic(path, {"format": FORMAT, "version": VERSION, "settings": settings, "state": state})


def load_checkpoint(path) -> dict:
    """The checkpoint's ``{"settings": ..., "state": ...}``; raises CheckpointError naming the problem."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise CheckpointError(f"no checkpoint to resume from at {path}") from None
    except json.JSONDecodeError as exc:
        raise CheckpointError(f"checkpoint {path} is not valid JSON: {exc}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise CheckpointError(f"{path} is not a quadlib evolution checkpoint")
    if data.get("version") != VERSION:
        raise CheckpointError(f"checkpoint {path} has format version {data.get('version')}, expected {VERSION}")
    return data


def _flatten(value, prefix: str = "") -> dict:
    if isinstance(value, dict):
        out = {}
        for key, item in value.items():
            out.update(_flatten(item, f"{prefix}.{key}" if prefix else str(key)))
        return out
    if isinstance(value, list):
        out = {}
        for i, item in enumerate(value):
            out.update(_flatten(item, f"{prefix}[{i}]"))
        return out or {prefix: []}
    return {prefix: value}


def _label(key: str) -> str:
    """``ga.bounds.low[0]`` -> ``ga.bounds.low[0] (frequency)``: bounds named by gene."""
    match = re.fullmatch(r"ga\.bounds\.(low|high)\[(\d+)\]", key)
    if match and int(match.group(2)) < len(GENE_NAMES):
        return f"{key} ({GENE_NAMES[int(match.group(2))]})"
    return key


def settings_differences(saved: dict, current: dict) -> list[str]:
    """Human-readable differences of the compared settings, e.g. ``'ga.population: 30 in the checkpoint, 20 now'``."""
    old = _flatten({k: saved.get(k) for k in COMPARED})
    new = _flatten({k: current.get(k) for k in COMPARED})
    lines = []
    for key in sorted(set(old) | set(new), key=lambda k: (k.split("[")[0], k)):
        a, b = old.get(key, "<absent>"), new.get(key, "<absent>")
        if a != b:
            lines.append(f"{_label(key)}: {a!r} in the checkpoint, {b!r} now")
    return lines


def check_settings(path, saved: dict, current: dict) -> None:
    """Refuse to resume a checkpoint made with other settings; the message names each difference."""
    diffs = settings_differences(saved, current)
    if diffs:
        shown = "; ".join(diffs[:4]) + (f"; and {len(diffs) - 4} more" if len(diffs) > 4 else "")
        raise CheckpointError(f"cannot resume {path}: it was made with other settings ({shown})")
