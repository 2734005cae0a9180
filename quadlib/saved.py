"""Saved results: a JSON file given by path, or by name from those shipped in ``quadlib.data``."""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def saved_json_text(name_or_path, folder: str) -> str | None:
    """The text of ``name_or_path`` if it is an existing ``.json`` file, else of the shipped
    ``data/<folder>/<stem>.json``; None if neither exists (the caller names what is missing)."""
    path = Path(name_or_path)
    if path.suffix == ".json" and path.exists():
        return path.read_text()
    ref = resources.files("quadlib.data").joinpath(folder, f"{path.stem}.json")
    return ref.read_text() if ref.is_file() else None
