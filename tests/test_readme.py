"""The README's numbers are the ones a run prints: its reproduce table is pinned here.

The table is the reference build's (the README says so): on a build whose floats differ the test is
skipped, saying why (the ``reference_build`` fixture, conftest.py; docs/platforms.md).
"""

import re
from pathlib import Path

from quadlib.gait import PAPER_GAITS
from quadlib.rollout import format_table
from quadlib.worlds.world3d import World3D

README = Path(__file__).resolve().parents[1] / "README.md"


def _readme_table() -> str:
    blocks = re.findall(r"```\n(gait .*?)\n```", README.read_text(), flags=re.S)
    assert blocks, "the README shows the reproduce table in a ``` block starting with 'gait'"
    return blocks[0]


def test_the_readme_reproduce_table_is_what_reproduce_prints(reference_build):
    with World3D() as world:
        rollouts = {name: world.rollout(name, sample_every=500) for name in PAPER_GAITS}
    assert _readme_table() == format_table(rollouts)
