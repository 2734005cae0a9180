#!/usr/bin/env python
"""Clear the outputs and execution counts of notebooks, in place, before committing them.

    python .ci/strip_notebooks.py notebooks/01-sinusoids-and-gaits.ipynb   # the notebooks named
    python .ci/strip_notebooks.py                                          # every notebooks/*.ipynb
    python .ci/strip_notebooks.py --check                                  # exit 1 if any needs stripping

Also drops the per-cell metadata Jupyter adds while running (timings, collapsed or
scrolled state) and saved widget state; tags and other metadata stay. A notebook
already clean is not rewritten.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import nbformat

REPO = Path(__file__).resolve().parent.parent
TRANSIENT_CELL_METADATA = ("execution", "ExecuteTime", "collapsed", "scrolled")
TRANSIENT_NOTEBOOK_METADATA = ("widgets",)


def strip(nb) -> bool:
    """Clear one notebook node in place; True if anything changed."""
    changed = False
    for cell in nb.cells:
        for key in TRANSIENT_CELL_METADATA:
            changed |= cell.metadata.pop(key, None) is not None
        if cell.cell_type == "code":
            changed |= bool(cell.outputs) or cell.execution_count is not None
            cell.outputs = []
            cell.execution_count = None
    for key in TRANSIENT_NOTEBOOK_METADATA:
        changed |= nb.metadata.pop(key, None) is not None
    return changed


def strip_file(path: Path, check: bool = False) -> bool:
    """Strip one file (unless ``check``); True if it had something to strip."""
    nb = nbformat.read(path, as_version=4)
    changed = strip(nb)
    if changed and not check:
        nbformat.write(nb, path)
    return changed


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="*", type=Path, help="default: every notebooks/*.ipynb")
    parser.add_argument("--check", action="store_true", help="change nothing; exit 1 if a notebook needs stripping")
    args = parser.parse_args(argv)
    paths = args.notebooks or sorted((REPO / "notebooks").glob("*.ipynb"))
    missing = [str(p) for p in paths if not p.is_file()]
    if missing:
        parser.error(f"no such notebook: {', '.join(missing)}")
    dirty = [p for p in paths if strip_file(p, check=args.check)]
    for path in dirty:
        print(f"{'needs stripping' if args.check else 'stripped'}: {path}")
    return 1 if args.check and dirty else 0


if __name__ == "__main__":
    sys.exit(main())
