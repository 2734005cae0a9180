"""The worlds a gait walks in, and everything about running an episode.

- ``episode``: the episode's constants, once (2500 steps, 200 settle steps, 1/240 s, gravity).
- ``world3d``: the paper's quadruped in PyBullet (exact: the original's final positions, bit for bit).
- ``world2d`` (with ``walker2d``; pymunk's private API only in ``_pymunk``): the same body seen from the side.
- ``spec``: ``WorldSpec``, a picklable name of a world, and its fitness of a genome.
- ``cache``: this thread's worlds, kept for reuse (the one world cache).
- ``perturbation``: ``Perturbation``, a world with body fields scaled and another ground friction.
- ``toy``: instant pure-Python worlds for tests.
- ``reference``: does this installation replay the original's final positions bit for bit (and if not, by how much)?
- ``camera``: TinyRenderer frames of the 3D world.

Every world has ``final_position(gait, steps) -> (x, y, z)`` and ``rollout(gait, ...) -> Rollout``.
"""
