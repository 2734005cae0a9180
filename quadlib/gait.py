"""The paper's gait model: 26 numbers that drive 8 joints with sinusoids.

Layout of the flat vector (the paper's order, also the order of its source code)::

    [frequency, force,
     LH-prox (max_angle, offset, phase), LH-dist (...),
     LF-prox (...), LF-dist (...),
     RH-prox (...), RH-dist (...),
     RF-prox (...), RF-dist (...)]

Units (from the paper's code):

- ``frequency``: radians per *simulation step*. At pybullet's 240 steps/s,
  0.12 rad/step is 0.12 * 240 / (2 pi) = 4.58 Hz.
- ``force``: the maximum motor torque of every joint, N*m.
- ``max_angle``, ``offset``, ``phase``: degrees.

A joint's target angle, ``t`` steps after control starts, in radians::

    target = sin(t * frequency + radians(phase)) * radians(max_angle) + radians(offset)
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from importlib import resources
from numbers import Real
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from quadlib.errors import GaitError, ResultError  # GaitError re-exported: quadlib.gait.GaitError
from quadlib.io import read_json

STEPS_PER_SECOND = 240  # pybullet's default time step, 1/240 s (never changed by the paper)

LEGS = ("LH", "LF", "RH", "RF")  # left hind, left front, right hind, right front
JOINT_NAMES = tuple(f"{leg}-{seg}" for leg in LEGS for seg in ("prox", "dist"))
TRIPLET_FIELDS = ("max_angle", "offset", "phase")
GENE_NAMES = ("frequency", "force") + tuple(
    f"{joint}.{field}" for joint in JOINT_NAMES for field in TRIPLET_FIELDS
)
N_JOINTS = len(JOINT_NAMES)
N_GENES = len(GENE_NAMES)  # 26


def gene_index(name: str) -> int:
    """Index of a gene in the flat vector, e.g. ``gene_index("RF-dist.phase") == 25``."""
    try:
        return GENE_NAMES.index(name)
    except ValueError:
        raise GaitError(f"unknown gene {name!r}; genes are named like 'force' or 'LH-prox.phase'") from None


def describe_gene(index: int) -> str:
    """``'gene 4 (LH-prox.phase)'``: how error messages name a gene."""
    return f"gene {index} ({GENE_NAMES[index]})"


def hz(frequency: float, steps_per_second: float = STEPS_PER_SECOND) -> float:
    """Convert the paper's frequency (rad/step) to cycles per second."""
    return frequency * steps_per_second / (2 * math.pi)


def rad_per_step(frequency_hz: float, steps_per_second: float = STEPS_PER_SECOND) -> float:
    """Convert cycles per second to the paper's frequency unit (rad/step)."""
    return frequency_hz * 2 * math.pi / steps_per_second


@dataclass(frozen=True)
class JointParams:
    """One joint's sinusoid: amplitude, offset and phase, all in degrees."""

    max_angle: float
    offset: float
    phase: float


def _as_genes(values) -> np.ndarray:
    if isinstance(values, (str, bytes, Mapping)) or not hasattr(values, "__len__"):
        raise GaitError(f"a gait vector is a list of {N_GENES} numbers, got {type(values).__name__}")
    if not isinstance(values, np.ndarray):
        bad = next((i for i, v in enumerate(values) if not _is_number(v)), None)
        if bad is not None:
            where = describe_gene(bad) if bad < N_GENES else f"entry {bad}"
            raise GaitError(f"{where} is not a number: {_short(values[bad])}")
    try:
        arr = np.asarray(values, dtype=float)
    except (TypeError, ValueError, OverflowError) as exc:
        raise GaitError(f"a gait vector holds {N_GENES} numbers: {exc}") from None
    if arr.ndim != 1:
        raise GaitError(f"a gait vector is flat ({N_GENES} numbers), got an array of shape {arr.shape}")
    if arr.size != N_GENES:
        hint = ""
        if arr.size == N_GENES - 3:
            hint = " (one joint triplet short, like the Boogie list printed in the paper)"
        raise GaitError(f"a gait vector has {N_GENES} genes, got {arr.size}{hint}")
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        i = int(bad[0])
        raise GaitError(f"{describe_gene(i)} is not finite: {arr[i]}")
    _check_signs(arr)
    return arr


def _check_signs(arr: np.ndarray) -> None:
    """Force and frequency are never negative (zero is a gait: limp joints, or a held pose).

    A negative force is no torque limit at all. A negative frequency adds nothing:
    sin(-f t + p) = sin(f t + 180 deg - p), the positive frequency with each phase p
    replaced by 180 - p, so refusing it loses no gait and catches sign slips.
    """
    if arr[1] < 0:
        raise GaitError(f"{describe_gene(1)} is a motor torque limit in N*m, >= 0; got {arr[1]}")
    if arr[0] < 0:
        raise GaitError(f"{describe_gene(0)} is a rate in rad/step, >= 0; got {arr[0]} "
                        "(a negative frequency is the positive one with each phase p replaced by 180 - p)")


def _is_number(v) -> bool:
    """A real number (a JSON number): not a bool, not a string that looks like one, not too big for a float."""
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (Real, np.number)):
        return False
    try:
        float(v)
    except (TypeError, ValueError, OverflowError):
        return False
    return True


def _short(value, limit: int = 40) -> str:
    """``repr(value)``, cut to ``limit`` characters (error messages stay one short line)."""
    text = repr(value)
    return text if len(text) <= limit else text[:limit - 3] + "..."


class Gait:
    """A gait: the paper's 26 numbers with names, units and target maths.

    Build it from the flat vector (``Gait(vector)`` or ``Gait.from_vector``),
    from a JSON object (``Gait.from_dict``), or by name (``load_gait("trot")``).
    A ``Gait`` is immutable; ``with_gene`` and ``with_joint`` return changed copies.
    """

    __slots__ = ("_genes", "name")

    def __init__(self, genes: Sequence[float], name: str | None = None):
        if name is not None and not isinstance(name, str):
            raise GaitError(f"a gait's name is text, got {type(name).__name__} {_short(name)}")
        arr = _as_genes(genes)
        arr.setflags(write=False)
        self._genes = arr
        self.name = name

    # -- construction -------------------------------------------------------------
    @classmethod
    def from_vector(cls, genes: Sequence[float], name: str | None = None) -> "Gait":
        return cls(genes, name=name)

    @classmethod
    def from_parts(cls, frequency: float, force: float, max_angle, offset, phase, name=None) -> "Gait":
        """Build from per-joint arrays (8 values each, degrees, the paper's joint order)."""
        parts = {"max_angle": max_angle, "offset": offset, "phase": phase}
        cols = []
        for field, values in parts.items():
            arr = np.asarray(values, dtype=float).reshape(-1)
            if arr.size != N_JOINTS:
                raise GaitError(f"{field} needs {N_JOINTS} values (one per joint), got {arr.size}")
            cols.append(arr)
        triplets = np.stack(cols, axis=1).reshape(-1)
        return cls(np.concatenate([[frequency, force], triplets]), name=name)

    @classmethod
    def from_dict(cls, data: Mapping) -> "Gait":
        """Inverse of ``to_dict``; also accepts ``{"genes": [...26 numbers]}``."""
        if not isinstance(data, Mapping):
            raise GaitError(f"a gait object is a JSON object, got {type(data).__name__}")
        if "genes" in data:
            return cls(data["genes"], name=data.get("name"))
        missing = [k for k in ("frequency", "force", "joints") if k not in data]
        if missing:
            raise GaitError(f"a gait object needs the field(s) {', '.join(missing)} (or 'genes')")
        joints = data["joints"]
        if not isinstance(joints, Mapping):
            raise GaitError("field 'joints' maps joint names (e.g. 'LH-prox') to {max_angle, offset, phase}")
        unknown = sorted(set(joints) - set(JOINT_NAMES))
        if unknown:
            raise GaitError(f"unknown joint(s) {unknown} in 'joints'; joints are {list(JOINT_NAMES)}")
        genes = [data["frequency"], data["force"]]
        for joint in JOINT_NAMES:
            if joint not in joints:
                raise GaitError(f"field 'joints' lacks joint {joint!r}")
            if not isinstance(joints[joint], Mapping):
                raise GaitError(f"joint {joint!r} is an object {{max_angle, offset, phase}}, "
                                f"got {type(joints[joint]).__name__}")
            for field in TRIPLET_FIELDS:
                if field not in joints[joint]:
                    raise GaitError(f"joint {joint!r} lacks field {field!r}")
                genes.append(joints[joint][field])
        return cls(genes, name=data.get("name"))

    @classmethod
    def from_json(cls, text: str) -> "Gait":
        """Parse JSON text holding a 26-number list or a gait object."""
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise GaitError(f"broken JSON: {exc}") from None
        return gait_from_data(data)

    # -- access ---------------------------------------------------------------------
    @property
    def genes(self) -> np.ndarray:
        """The flat 26-vector (read-only array)."""
        return self._genes

    def to_vector(self) -> list[float]:
        return self._genes.tolist()

    def __array__(self, dtype=None, copy=None):
        return np.array(self._genes, dtype=dtype)

    def __len__(self) -> int:
        return N_GENES

    def __getitem__(self, key):
        return self._genes[key]

    @property
    def frequency(self) -> float:
        """rad per simulation step."""
        return float(self._genes[0])

    @property
    def force(self) -> float:
        """Maximum motor torque of every joint, N*m."""
        return float(self._genes[1])

    @property
    def triplets(self) -> np.ndarray:
        """(8, 3) array: per joint (paper order) max_angle, offset, phase in degrees."""
        return self._genes[2:].reshape(N_JOINTS, 3)

    @property
    def max_angle(self) -> np.ndarray:
        return self.triplets[:, 0]

    @property
    def offset(self) -> np.ndarray:
        return self.triplets[:, 1]

    @property
    def phase(self) -> np.ndarray:
        return self.triplets[:, 2]

    def joint(self, name: str) -> JointParams:
        """The sinusoid of one joint, e.g. ``gait.joint("LH-prox")``."""
        if name not in JOINT_NAMES:
            raise GaitError(f"unknown joint {name!r}; joints are {list(JOINT_NAMES)}")
        return JointParams(*map(float, self.triplets[JOINT_NAMES.index(name)]))

    def joints(self) -> dict[str, JointParams]:
        return {name: self.joint(name) for name in JOINT_NAMES}

    # -- changed copies ---------------------------------------------------------------
    def with_gene(self, key: int | str, value: float) -> "Gait":
        index = gene_index(key) if isinstance(key, str) else int(key)
        if not 0 <= index < N_GENES:
            raise GaitError(f"gene index {index} is out of range 0..{N_GENES - 1}")
        genes = self._genes.copy()
        genes[index] = value
        return Gait(genes, name=self.name)

    def with_joint(self, name: str, max_angle=None, offset=None, phase=None) -> "Gait":
        gait = self
        for field, value in zip(TRIPLET_FIELDS, (max_angle, offset, phase)):
            if value is not None:
                gait = gait.with_gene(f"{name}.{field}", value)
        return gait

    # -- target maths -------------------------------------------------------------------
    def targets(self, t) -> np.ndarray:
        """Joint targets in radians, paper joint order.

        ``t`` counts simulation steps since control started (the paper's
        ``i - 200``); scalar -> shape (8,), array of shape S -> shape S + (8,).
        """
        t = np.asarray(t, dtype=float)[..., None]
        # The original's arithmetic, in its order (the gaits are chaotic: a last-bit
        # difference in one target moves the Trot by tenths of a metre):
        # radians = degrees * math.pi / 180.0; target = sin(t * f + phase) * amp + offset.
        amp, off, ph = (self.triplets * math.pi / 180.0).T
        return np.sin(t * self.frequency + ph) * amp + off

    # -- serialisation ------------------------------------------------------------------
    def to_dict(self) -> dict:
        """A JSON-ready object with named joints (degrees) and the flat genes."""
        data = {
            "frequency": self.frequency,
            "force": self.force,
            "joints": {name: vars(p) for name, p in self.joints().items()},
            "genes": self.to_vector(),
        }
        if self.name:
            data = {"name": self.name, **data}
        return data

    def to_json(self, **kwargs) -> str:
        return json.dumps(self.to_dict(), **kwargs)

    # -- comparisons --------------------------------------------------------------------
    def __eq__(self, other) -> bool:
        return isinstance(other, Gait) and np.array_equal(self._genes, other._genes)

    def __hash__(self) -> int:
        return hash(self._genes.tobytes())

    def __repr__(self) -> str:
        label = f"{self.name!r}, " if self.name else ""
        return f"Gait({label}frequency={self.frequency:.4g} rad/step, force={self.force:.4g} N*m)"


def gait_from_data(data) -> Gait:
    """A gait from parsed JSON: a 26-number list, a gait object, or ``{"best_genome": [...]}``.

    A saved result of another kind (a checkpoint, a sweep, an experiment's result, ...) is
    refused with a ``GaitError`` that says what it is.
    """
    if isinstance(data, Mapping):
        kind = saved_kind(data)
        if kind is not None:
            raise GaitError(f"this is {kind}, not a gait")
        if "best_genome" in data and "genes" not in data:
            return Gait(data["best_genome"], name=data.get("name"))
        return Gait.from_dict(data)
    if isinstance(data, list):
        return Gait(data)
    raise GaitError(f"a gait is a list of {N_GENES} numbers or a gait object, got "
                    f"{'null' if data is None else type(data).__name__}")


def saved_kind(data: Mapping) -> str | None:
    """What a parsed JSON object is when it is one of quadlib's saved files but not a gait (else None).

    Recognised by the fields each kind always writes; ``gait_from_data`` names the kind when it refuses one.
    """
    keys = set(data)
    if "format" in keys and "state" in keys:
        return "an evolution checkpoint (replay the run's --out result file instead)"
    if "experiment" in keys:
        return f"the result of the experiment {_short(data['experiment'])}"
    if {"forces", "frequencies", "x"} <= keys:
        return "a force x frequency sweep (quadlib sweep2d)"
    if {"reference", "runs", "settings"} <= keys:
        return "a sensitivity sweep (quadlib sensitivity)"
    if {"runs", "settings"} <= keys:
        return "a GA-against-random-search comparison (quadlib ga-baseline)"
    if "gaits" in keys and isinstance(data["gaits"], Mapping):
        return "a library of gaits (give one gait's name instead)"
    if keys and all(isinstance(v, Mapping) and "final_position" in v for v in data.values()):
        return "a table of runs (quadlib reproduce's paper_gaits.json)"
    return None


def as_gait(value) -> Gait:
    """Accept a Gait, a 26-vector or a gait name."""
    if isinstance(value, Gait):
        return value
    if isinstance(value, str):
        return load_gait(value)
    return Gait(value)


# -- the paper's gaits -------------------------------------------------------------------
def _gait_library() -> dict:
    text = resources.files("quadlib.data").joinpath("gaits.json").read_text()
    return json.loads(text)["gaits"]


PAPER_GAITS = ("boogie", "pacing", "trot", "speed_boat")


def _key(name) -> str:
    """A gait name as the library spells it: ``"Speed Boat"`` and ``"speed-boat"`` are ``"speed_boat"``."""
    if not isinstance(name, str):
        raise GaitError(f"a gait's name is text, got {type(name).__name__}")
    return name.strip().lower().replace(" ", "_").replace("-", "_")


def is_gait_name(text) -> bool:
    """True if ``text`` names a shipped gait (forgiving about case, spaces and dashes)."""
    return isinstance(text, str) and _key(text) in _gait_library()


def gait_names() -> list[str]:
    return list(_gait_library())


def gait_info(name: str) -> dict:
    """Provenance of a shipped gait: frequency, likely fitness, notes."""
    library = _gait_library()
    key = _key(name)
    if key not in library:
        raise GaitError(f"unknown gait {_short(name)}; known gaits: {', '.join(library)}")
    return library[key]


def load_gait(name: str) -> Gait:
    """One of the paper's gaits by name: boogie, pacing, trot, speed_boat."""
    info = gait_info(name)
    return Gait(info["genes"], name=info["name"])


def load_gait_file(path: str | Path) -> Gait:
    """A gait from a JSON file (26-number list, gait object or an evolution result).

    Raises ``ResultError`` when the file cannot be read as JSON (missing, a folder, not UTF-8
    text, empty, broken) and ``GaitError`` when the JSON is not a gait; both name the file.
    """
    if "\0" in str(path):
        raise ResultError(f"{_short(str(path))}: no such gait file (a file name has no NUL character)")
    data = read_json(path, "gait file")
    try:
        return gait_from_data(data)
    except GaitError as exc:
        raise GaitError(f"{path}: {exc}") from None


def resolve_gait(name_or_file: str) -> Gait:
    """A CLI argument: a shipped gait name, else a JSON file path."""
    if not isinstance(name_or_file, str):
        raise GaitError(f"a gait is named by text (a gait's name or a JSON file), got {type(name_or_file).__name__}")
    if is_gait_name(name_or_file):
        return load_gait(name_or_file)
    path = Path(name_or_file)
    if path.suffix.lower() == ".json" or _exists(path):
        return load_gait_file(path)
    raise GaitError(
        f"unknown gait {_short(name_or_file)}: not a known gait ({', '.join(_gait_library())}) nor a JSON file"
    )


def _exists(path: Path) -> bool:
    try:
        return path.exists()
    except (OSError, ValueError):  # a name too long for a path, or one with a NUL byte: no such file
        return False


def check_simulatable(gait: Gait) -> Gait:
    """``gait`` if running it can show a gait; a ``GaitError`` with the reason if not.

    A ``Gait`` may carry force 0 (the GA's bounds include it; limp joints are a test case)
    and frequency 0 (a held pose), but neither moves the robot: with force 0 the motors
    exert no torque and the body just slumps; with frequency 0 every target is a constant.
    Use this before simulating a gait somebody typed or saved by hand.
    """
    if gait.force <= 0:
        raise GaitError(f"{describe_gene(1)} is {gait.force} N*m: the motors exert no torque and the robot "
                        "only slumps; a gait to simulate needs force > 0")
    if gait.frequency <= 0:
        raise GaitError(f"{describe_gene(0)} is {gait.frequency} rad/step: every joint holds one angle and "
                        "nothing walks; a gait to simulate needs frequency > 0")
    return gait
