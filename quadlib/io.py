"""Result files: one way to find, read and write them.

- ``shipped(folder, name)``: a file shipped in ``quadlib.data`` (the repo's ``data/``), in an
  editable install or a wheel.
- ``saved_file(name_or_path, folder, what)``: where a saved result is (a file, or a name shipped in ``data/<folder>/``): the one rule of every loader.
- ``read_json(path, what)``: a JSON file, or a ``ResultError`` that names the file and what is wrong
  (missing, a folder, empty, not UTF-8 text, not JSON) -- never a traceback.
- ``write_json_atomic(path, data)``: via a temporary file and ``os.replace``: a reader (or a crash)
  never sees half a file. NaN and infinities are refused: turn them into ``null`` first.
- ``json_float`` / ``json_floats`` and ``floats_from_json``: NaN <-> ``null``, the one convention of
  every result file (JSON has no NaN).
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from importlib import resources
from pathlib import Path

import numpy as np

from quadlib.errors import MissingResultError, ResultError


def shipped(folder: str, name: str):
    """A ``Traversable`` for ``data/<folder>/<name>`` as shipped with the package (may not exist)."""
    root = resources.files("quadlib.data")
    return root.joinpath(folder, name) if folder else root.joinpath(name)


def shipped_names(folder: str, suffix: str = ".json") -> list[str]:
    """Stems of the files shipped in ``data/<folder>/`` with ``suffix``, sorted."""
    root = resources.files("quadlib.data").joinpath(folder)
    if not root.is_dir():
        return []
    return sorted(f.name[: -len(suffix)] for f in root.iterdir() if f.name.endswith(suffix))


def saved_file(name_or_path, folder: str, what: str = "saved result", prefix: str = "", hint: str = "") -> Path:
    """Where a saved result is: the one rule of every ``load_...`` in quadlib.

    - an existing file (or folder) is itself;
    - a path that does not exist (a name ending in ``.json``, or with a folder in it) is a
      ``MissingResultError`` naming it;
    - a bare name is ``data/<folder>/<prefix><name>.json`` as shipped with the package; an
      unknown one is a ``MissingResultError`` listing the names shipped there.

    ``what`` names the kind of result in the message, ``hint`` is added to it (e.g. how to make one).
    """

    path = Path(name_or_path)
    if path.exists():
        return path
    if path.suffix == ".json" or len(path.parts) != 1:
        raise MissingResultError(f"no {what} at {path}{hint}")
    ref = shipped(folder, f"{prefix}{path.name}.json")
    if not ref.is_file():
        names = [n[len(prefix):] for n in shipped_names(folder) if n.startswith(prefix)]
        raise MissingResultError(f"no {what} {str(name_or_path)!r}: neither a file nor a name shipped in "
                                 f"data/{folder}/ (shipped: {', '.join(names) or 'none'}){hint}")
    return Path(str(ref))


def read_text(path, what: str = "file") -> str:
    """The UTF-8 text of ``path``; a ``ResultError`` naming the file if it cannot be read as text."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise ResultError(f"{path}: no such {what}") from None
    except IsADirectoryError:
        raise ResultError(f"{path}: is a folder, not a {what}") from None
    except OSError as exc:
        raise ResultError(f"{path}: cannot read the {what}: {exc.strerror or exc}") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ResultError(f"{path}: not a text (UTF-8) {what}: byte {exc.start} is {data[exc.start]:#04x}") from None


def parse_json(text: str, source: str):
    """``json.loads`` with a ``ResultError`` that names ``source``, the line and the column."""
    if not text.strip():
        raise ResultError(f"{source}: the file is empty")
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise ResultError(f"{source}: not valid JSON ({exc.msg} at line {exc.lineno}, column {exc.colno})") from None
    except RecursionError:
        raise ResultError(f"{source}: JSON nested too deeply to read") from None


def read_json(path, what: str = "JSON file"):
    """Parsed JSON of ``path``; every way it can fail is a one-line ``ResultError`` naming the file."""
    return parse_json(read_text(path, what), str(path))


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_json_atomic(path, data, indent: int | None = None) -> None:
    """Write ``data`` as JSON to ``path`` via a temporary file and ``os.replace`` (NaN refused)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes it private (0600); a result is an ordinary file
        with os.fdopen(fd, "w") as handle:
            json.dump(data, handle, allow_nan=False, indent=indent)
            handle.write("\n")
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def check_writable_folder(folder, what: str = "output folder") -> Path:
    """Make ``folder`` (and parents) and check a file can be written there: before hours of work, not after."""
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(prefix=".quadlib-write-check-", dir=folder)
        os.close(fd)
        os.unlink(probe)
    except FileExistsError:
        raise ResultError(f"{folder}: is a file, not a folder (the {what})") from None
    except OSError as exc:
        raise ResultError(f"cannot write to the {what} {folder}: {exc.strerror or exc}") from None
    return folder


def json_float(value) -> float | None:
    """A float for JSON: NaN and infinities become ``None`` (null)."""
    value = float(value)
    return value if math.isfinite(value) else None


def json_floats(values) -> list:
    """``json_float`` of each value."""
    return [json_float(v) for v in np.asarray(values, dtype=float).ravel()]


def floats_from_json(values) -> np.ndarray:
    """Inverse of ``json_floats``: null -> NaN."""
    return np.array([np.nan if v is None else v for v in values], dtype=float)
