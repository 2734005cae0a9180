"""Import pybullet once, quietly (its import prints a build-time banner from C)."""

from quadlib.worlds._silence import silenced

with silenced():
    import pybullet  # noqa: E402
    import pybullet_data  # noqa: E402,F401

p = pybullet
