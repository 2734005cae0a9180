"""pymunk's private API lives in one module, checks its version, and gives the public API's bits."""

import numpy as np
import pytest

from quadlib import load_gait
from quadlib.worlds import _pymunk
from quadlib.worlds.world2d import World2D

STEPS = 600


def test_the_private_api_is_used_with_the_pymunk_it_was_written_for():
    import pymunk

    assert _pymunk.PRIVATE_API == (int(pymunk.version.split(".")[0]) == _pymunk.WRITTEN_FOR)


@pytest.mark.parametrize("version", ["6.9.0", "8.0.0", "not a version"])
def test_another_pymunk_falls_back_to_the_public_api(version):
    assert _pymunk._private_lib(version) is None


def _run(world, gait, private):
    walker = world.settled() if private else _settled_public(world)
    walker.track(gait.force, world.physics.position_gain)
    _pymunk.Loop(walker.space, walker.servos, walker.dt, private=private).drive(world._phases(gait, STEPS))
    return _pymunk.StateReader(walker.bodies, private=private)()


def _settled_public(world):
    walker = world.build()
    _pymunk.Loop(walker.space, walker.servos, walker.dt, private=False).idle(world.settle_steps)
    return walker


@pytest.mark.skipif(not _pymunk.PRIVATE_API, reason="this pymunk has no private API to compare")
@pytest.mark.parametrize("name", ["trot", "boogie"])
def test_the_private_loop_gives_the_public_apis_bits(name):
    world, gait = World2D(), load_gait(name)
    private, public = _run(world, gait, True), _run(world, gait, False)
    assert private.tobytes() == public.tobytes()


def test_a_final_position_is_the_same_bits_as_before_the_private_api_moved():
    # the Trot's 2D final position with pymunk 7.3.1, computed before quadlib.worlds._pymunk existed
    x, y, z = World2D().final_position(load_gait("trot"))
    assert np.array([x, y, z]).tobytes().hex() == "ed511efb7c35d4bf0000000000000000dc8d6eb457efc93f"
