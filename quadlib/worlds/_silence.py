"""Silence C-level output (pybullet prints from C straight to file descriptors 1 and 2).

Python's ``contextlib.redirect_stdout`` only swaps ``sys.stdout``; pybullet's C code
writes to the process's file descriptors, which nbval and Jupyter capture differently
from Python output. So we point fds 1 and 2 at /dev/null for the duration.

File descriptors belong to the process, not to a thread, so two threads silencing
at once (a thread executor, a Dask worker with several threads) share one
redirection: a lock and a depth count make the first thread in redirect and the
last one out restore. While any thread is inside, every thread's output to fds 1
and 2 goes to /dev/null.
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading

_LOCK = threading.Lock()
_state = {"depth": 0, "saved": [], "devnull": None}


def _flush():
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except Exception:
            pass


def _redirect():
    _flush()
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
    except OSError:
        return
    saved = []
    for fd in (1, 2):
        try:
            copy = os.dup(fd)
        except OSError:
            continue
        os.dup2(devnull, fd)
        saved.append((fd, copy))
    _state["saved"], _state["devnull"] = saved, devnull


def _restore():
    _flush()
    for fd, copy in _state["saved"]:
        os.dup2(copy, fd)
        os.close(copy)
    if _state["devnull"] is not None:
        os.close(_state["devnull"])
    _state["saved"], _state["devnull"] = [], None


@contextlib.contextmanager
def silenced():
    """Send everything written to fds 1 and 2 (C or Python) to /dev/null inside the block."""
    with _LOCK:
        if _state["depth"] == 0:
            _redirect()
        _state["depth"] += 1
    try:
        yield
    finally:
        with _LOCK:
            _state["depth"] -= 1
            if _state["depth"] == 0:
                _restore()
