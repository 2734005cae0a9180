"""Silence C-level output (pybullet prints from C straight to file descriptors 1 and 2).

Python's ``contextlib.redirect_stdout`` only swaps ``sys.stdout``; pybullet's C code
writes to the process's file descriptors, which nbval and Jupyter capture differently
from Python output. So we point fds 1 and 2 at /dev/null for the duration.
"""

from __future__ import annotations

import contextlib
import os
import sys


@contextlib.contextmanager
def silenced():
    """Send everything written to fds 1 and 2 (C or Python) to /dev/null inside the block."""
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except Exception:
            pass
    saved = []
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
    except OSError:
        yield
        return
    try:
        for fd in (1, 2):
            try:
                saved.append((fd, os.dup(fd)))
                os.dup2(devnull, fd)
            except OSError:
                pass
        yield
    finally:
        for fd, copy in saved:
            os.dup2(copy, fd)
            os.close(copy)
        os.close(devnull)
