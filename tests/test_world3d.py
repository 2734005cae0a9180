"""The 3D world: joint mapping, determinism, rollouts, flags."""

import numpy as np
import pytest

from quadlib.errors import PhysicsError

from quadlib.worlds._pybullet import p
from quadlib.bounds import GeneBounds
from quadlib.gait import load_gait
from quadlib.body.morphology import CONVENTIONAL_BODY, PAPER_INDEX_OF_URDF_JOINT
from quadlib.worlds.world3d import Physics, World3D, simulate

SHORT = 700  # steps: 200 settle + 500 controlled, enough to tell behaviours apart


@pytest.fixture(scope="module")
def world():
    with World3D() as w:
        yield w


def test_same_gait_twice_gives_identical_bits(world):
    first = world.rollout("trot", steps=SHORT)
    again = world.rollout("trot", steps=SHORT)
    assert first.final_position.tobytes() == again.final_position.tobytes()
    assert np.array_equal(first.joint_angles, again.joint_angles)


def test_restored_world_equals_a_fresh_world_whatever_ran_before(world):
    world.final_position("speed_boat", steps=SHORT)
    world.final_position("pacing", steps=SHORT)
    reused = world.final_position("trot", steps=SHORT)
    fresh = simulate("trot", steps=SHORT).final_position
    assert reused.tobytes() == fresh.tobytes()


def test_fast_path_equals_the_recorded_rollout(world):
    assert np.array_equal(world.final_position("pacing", steps=SHORT),
                          world.rollout("pacing", steps=SHORT).final_position)


def test_one_array_command_equals_eight_per_joint_commands():
    """The original sent setJointMotorControl2 per joint; quadlib sends one array call."""
    gait = load_gait("trot")
    with World3D() as w:
        fast = w.final_position(gait, steps=SHORT)
        w._reset()
        rows = gait.targets(np.arange(SHORT - 200))[:, list(PAPER_INDEX_OF_URDF_JOINT)]
        for row in rows:
            for j in range(8):
                p.setJointMotorControl2(w.body, j, p.POSITION_CONTROL, targetPosition=row[j], force=gait.force,
                                        physicsClientId=w.client)
            p.stepSimulation(physicsClientId=w.client)
        slow = np.array(p.getBasePositionAndOrientation(w.body, physicsClientId=w.client)[0])
    assert fast.tobytes() == slow.tobytes()


def test_changing_only_the_lh_prox_triplet_moves_only_the_hind_left_hip(world):
    still = load_gait("boogie").with_gene("force", 5.0)
    for i in range(2, 26):
        still = still.with_gene(i, 0.0)
    moved = still.with_joint("LH-prox", max_angle=20.0)
    a = world.rollout(still, steps=260, sample_every=1)
    b = world.rollout(moved, steps=260, sample_every=1)
    swing = np.ptp(b.joint_angles - a.joint_angles, axis=0)
    hip = 0  # LH-prox in the paper order
    assert swing[hip] > np.radians(10)
    assert np.argmax(swing) == hip


def test_rollout_records_samples_in_paper_order_and_shapes(world):
    r = world.rollout("trot", steps=SHORT, sample_every=10)
    n = len(r.step_index)
    assert r.step_index[0] == 200 and r.step_index[-1] == SHORT
    assert r.base_position.shape == (n, 3) and r.base_orientation.shape == (n, 4)
    assert r.joint_angles.shape == (n, 8) and r.foot_contacts.shape == (n, 4)
    assert r.foot_contacts.dtype == bool
    np.testing.assert_array_equal(r.final_position, r.base_position[-1])


def test_settled_body_stands_on_all_four_feet(world):
    r = world.rollout(load_gait("boogie").with_gene("force", 0.0), steps=220, sample_every=1)
    assert r.foot_contacts[0].all()
    assert not r.extras["torso_contact"][0]


def test_recorded_joint_angles_follow_the_commanded_targets(world):
    gait = load_gait("boogie")
    r = world.rollout(gait, steps=SHORT, sample_every=1)
    target = gait.targets(r.step_index - 200)
    assert np.corrcoef(r.joint_angles[50:, 0], target[50:, 0])[0, 1] > 0.9


class _UpsideDownWorld(World3D):
    """Each run starts with the torso turned over (after the usual empty-world build)."""

    def _reset(self):
        super()._reset()
        p.resetBasePositionAndOrientation(self.body, [0, 0, 0.4], p.getQuaternionFromEuler([np.pi, 0, 0]),
                                          physicsClientId=self.client)


def test_upside_down_torso_is_flagged_fell():
    with _UpsideDownWorld(settle_steps=0) as world:
        r = world.rollout(load_gait("boogie").with_gene("force", 0.0), steps=200)
    assert r.fell and not r.nonfinite


def test_frames_render_headless_at_the_asked_rate(world):
    r = world.rollout("trot", steps=300, frame_every=50)
    assert len(r.frames) == 3  # at steps 200, 250, 300
    assert r.frames[0].shape == (240, 320, 3) and r.frames[0].dtype == np.uint8
    assert r.frames[0].std() > 5  # not a blank image


def test_too_few_steps_is_a_clear_error(world):
    with pytest.raises(PhysicsError, match="steps must be a whole number >= settle_steps"):
        world.final_position("trot", steps=100)


def test_conventional_body_builds_and_stands():
    r = simulate("boogie", steps=300, morphology=CONVENTIONAL_BODY)
    assert not r.fell and 0.15 < r.final_position[2] < 0.3


def test_physics_settings_change_the_outcome_and_bad_values_are_named():
    base = simulate("trot", steps=SHORT).final_position
    icy = simulate("trot", steps=SHORT, physics=Physics(ground_friction=0.2)).final_position
    assert not np.allclose(base, icy)
    with pytest.raises(PhysicsError, match="physics.time_step"):
        Physics(time_step=0)


def test_the_fast_path_skips_visual_shapes_and_keeps_every_bit():
    """final_position loads the body without its visual shapes (only the camera needs them)."""
    genomes = GeneBounds.paper(0.12).sample(np.random.default_rng(3), 3)
    with World3D() as world:
        for genome in genomes:
            fast = world.final_position(genome, steps=SHORT)
            recorded = world.rollout(genome, steps=SHORT, sample_every=SHORT).final_position
            assert fast.tobytes() == recorded.tobytes()
