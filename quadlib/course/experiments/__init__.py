"""The course's experiments: each has a ``quadlib`` subcommand that remakes its saved result in ``data/``.

- ``sweep2d``: the 2D walker over a force x frequency grid (notebook 02).
- ``ga_baseline``: the paper's GA against random search in 2D (notebook 03).
- ``sensitivity``: the paper's gaits under small changes of body and physics (notebook 05).
- ``evolved_gaits``: replaying and analysing saved evolution runs (notebook 06).
- ``beyond``: co-evolution, optimiser comparison, robust gaits, speed/fidelity (notebook 07).
"""
