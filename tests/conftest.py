"""The tests' shared fixture for the reference build's own numbers (docs/platforms.md).

A test that pins a number only the reference pybullet wheel produces (the original simulator's
final positions, the README's table, a saved run replaying to its saved fitness) asks for
``reference_build``: it runs on the reference wheel (where a difference is a bug: it fails) and on
any build that reproduces the original's floats, and is skipped, saying why, on a build whose
floats differ (another compiler or CPU: the chaotic gaits part there).
"""

import pytest

from quadlib.worlds.reference import expects_the_original, pybullet_build


@pytest.fixture(scope="session")
def reference_build():
    if not expects_the_original():
        pytest.skip(f"{pybullet_build()} does not reproduce the original simulator's floats (another build: the "
                    "chaotic gaits part); this test pins the reference wheel's own numbers (docs/platforms.md)")
