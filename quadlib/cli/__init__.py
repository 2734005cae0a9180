"""The ``quadlib`` command (also ``python -m quadlib``): reproduce, simulate, evolve and the experiments."""

from quadlib.cli.main import main

__all__ = ["main"]
