"""Checkpoints: the whole state of a run as one JSON file, written atomically.

A checkpoint holds the run's settings (``run_settings``: GA config, world spec,
seed) and the GA's state after a generation (population, fitness, RNG state,
history). It is written to a temporary file in the same folder, flushed to disk,
then moved over the old one with ``os.replace``: a crash mid-write leaves the
previous checkpoint whole.

Floats are written with Python's ``repr``, so they come back bit for bit; a
non-finite fitness is written as ``null`` (it ranks as the worst either way).

``load_checkpoint`` refuses, with one line naming the file and the fault, a file
that is missing, truncated, not JSON, not a checkpoint, or whose state does not
fit together (population size, genes, fitness, RNG, history) -- before a run
could overwrite it. Version 1 files (history counting evaluations per
generation) are read and their history upgraded.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from quadlib.errors import CheckpointError, ResultError
from quadlib.evolution.history import upgrade_history
from quadlib.io import read_json, write_json_atomic
from quadlib.gait import GENE_NAMES

FORMAT = "quadlib.evolution.checkpoint"
VERSION = 2  # 2: history rows count evaluations cumulatively and record elapsed_s (1 is read and upgraded)
READABLE = (1, 2)
COMPARED = ("ga", "world", "seed")  # the settings a resume must match (not the number of generations)
STATE_KEYS = ("generation", "population", "fitness", "rng", "history")


def save_checkpoint(path, settings: dict, state: dict) -> None:
    write_json_atomic(path, {"format": FORMAT, "version": VERSION, "settings": settings, "state": state})


def load_checkpoint(path) -> dict:
    """The checkpoint's ``{"settings": ..., "state": ...}``; raises a one-line CheckpointError naming the
    file and what is wrong (missing, truncated, not JSON, not a checkpoint, a damaged state). Never writes."""
    path = Path(path)
    if not path.exists():
        raise CheckpointError(f"no checkpoint to resume from at {path}")
    try:
        data = read_json(path, "checkpoint")
    except ResultError as exc:
        raise CheckpointError(f"cannot resume from checkpoint {exc} (truncated or damaged?)") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise CheckpointError(f"{path} is not a quadlib evolution checkpoint")
    if data.get("version") not in READABLE:
        raise CheckpointError(f"checkpoint {path} has format version {data.get('version')!r}, "
                              f"expected one of {', '.join(map(str, READABLE))}")
    problem = state_problem(data.get("settings"), data.get("state"))
    if problem:
        raise CheckpointError(f"checkpoint {path} is damaged: {problem}")
    if data["version"] == 1:
        data["state"]["history"] = upgrade_history(data["state"]["history"])
    return data


def state_problem(settings, state) -> str | None:
    """What is wrong with a checkpoint's settings and GA state, in a few words; None if nothing."""
    if not isinstance(settings, dict) or not isinstance(settings.get("ga"), dict):
        return "its 'settings' are missing"
    if not isinstance(state, dict):
        return "its 'state' is missing"
    missing = [k for k in STATE_KEYS if k not in state]
    if missing:
        return f"the state has no {', '.join(missing)}"
    generation, population, fitness, history = (state[k] for k in ("generation", "population", "fitness",
                                                                    "history"))
    if isinstance(generation, bool) or not isinstance(generation, int) or generation < 0:
        return f"generation is {generation!r}, not a whole number >= 0"
    if not isinstance(history, list) or len(history) != generation:
        rows = len(history) if isinstance(history, list) else "no"
        return f"the history has {rows} rows for {generation} generations"
    if generation == 0:
        return None if population is None else "a population before the first generation"
    size = settings["ga"].get("population")
    if not isinstance(population, list) or len(population) != size:
        return f"the population has {len(population) if isinstance(population, list) else 'no'} genomes, " \
               f"the settings say {size}"
    if any(not isinstance(g, list) or len(g) != len(GENE_NAMES) for g in population):
        return f"a genome of the population does not have {len(GENE_NAMES)} genes"
    if any(not isinstance(v, (int, float)) or isinstance(v, bool) for g in population for v in g):
        return "a gene of the population is not a number"
    if not isinstance(fitness, list) or len(fitness) != size:
        return f"the fitness has {len(fitness) if isinstance(fitness, list) else 'no'} values for {size} genomes"
    if any(v is not None and (not isinstance(v, (int, float)) or isinstance(v, bool)) for v in fitness):
        return "a fitness value is not a number (or null)"
    return _rng_problem(state["rng"])


def _rng_problem(rng) -> str | None:
    if not isinstance(rng, dict) or not hasattr(np.random, str(rng.get("bit_generator"))):
        return "the random generator's state is not one numpy knows"
    try:
        getattr(np.random, rng["bit_generator"])().state = rng
    except (TypeError, ValueError, KeyError) as exc:
        return f"the random generator's state cannot be restored ({exc})"
    return None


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
