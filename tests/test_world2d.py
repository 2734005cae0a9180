"""The 2D world: a side view of the paper's quadruped in pymunk, driven by the same 26-number gaits."""

import json
import math
import pickle
import subprocess
import sys

import numpy as np
import pytest

from quadlib.errors import ConfigError, GaitError, PhysicsError

from quadlib import Gait, load_gait
from quadlib.body.morphology import CONVENTIONAL_BODY, PAPER_BODY
from quadlib.worlds.walker2d import BODY_NAMES, WALKER_GROUP, leg_layout, torso_moment
from quadlib.worlds.world2d import EPISODE_STEPS, SETTLE_STEPS, Physics2D, World2D, pitch_quaternion, simulate2d

SHORT = 500  # steps: settle + 300 steps of control, enough for most behaviours here


def still_gait(force=4.0, **joint_offsets):
    """A gait that holds every joint at a fixed angle (degrees), e.g. still_gait(**{"LH-prox": 20})."""
    gait = Gait.from_parts(0.04, force, max_angle=[0] * 8, offset=[0] * 8, phase=[0] * 8, name="still")
    for joint, offset in joint_offsets.items():
        gait = gait.with_joint(joint, offset=offset)
    return gait


@pytest.fixture(scope="module")
def world():
    return World2D()


@pytest.fixture(scope="module")
def trot_rollout(world):
    return world.rollout(load_gait("trot"), steps=SHORT, sample_every=4)


# -- determinism -----------------------------------------------------------------------------
def test_the_same_gait_twice_gives_identical_bits(world):
    a = world.rollout(load_gait("pacing"), steps=SHORT)
    b = world.rollout(load_gait("pacing"), steps=SHORT)
    assert a.final_position.tobytes() == b.final_position.tobytes()
    assert a.extras["segment_poses"].tobytes() == b.extras["segment_poses"].tobytes()
    assert a.joint_torques.tobytes() == b.joint_torques.tobytes()


def test_a_run_does_not_depend_on_what_ran_before(world):
    first = world.final_position(load_gait("trot"), steps=SHORT)
    world.final_position(load_gait("speed_boat"), steps=SHORT)
    assert world.final_position(load_gait("trot"), steps=SHORT).tobytes() == first.tobytes()


def test_the_fast_path_and_the_rollout_end_at_the_same_bits(world):
    gait = load_gait("speed_boat")
    assert world.final_position(gait, steps=SHORT).tobytes() == \
        world.rollout(gait, steps=SHORT, sample_every=7).final_position.tobytes()


def test_the_fast_loop_matches_pymunks_public_api_bit_for_bit(world):
    gait = load_gait("trot")
    walker = world.settled()
    walker.track(gait.force)
    for target in gait.targets(np.arange(SHORT - SETTLE_STEPS)):
        walker.set_targets(target)
        walker.space.step(walker.dt)
    x, y = walker.torso.position
    assert np.array([x, 0.0, y]).tobytes() == world.final_position(gait, steps=SHORT).tobytes()


def test_another_process_gets_the_same_bits(world):
    code = ("from quadlib.worlds.world2d import World2D; from quadlib import load_gait; "
            f"print(World2D().final_position(load_gait('trot'), steps={SHORT}).tobytes().hex())")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == world.final_position(load_gait("trot"), steps=SHORT).tobytes().hex()


def test_a_world_pickles_and_its_copy_runs_the_same(world):
    copy = pickle.loads(pickle.dumps(world))
    gait = load_gait("boogie")
    assert copy.final_position(gait, steps=SHORT).tobytes() == world.final_position(gait, steps=SHORT).tobytes()


def test_a_world_is_built_from_plain_arguments():
    world = World2D(morphology=CONVENTIONAL_BODY.to_dict(), settle_steps=100, physics={"iterations": 12})
    assert world.morphology == CONVENTIONAL_BODY and world.physics.iterations == 12


# -- the sign convention ------------------------------------------------------------------------
def _foot_x_in_torso_frame(walker, leg_index):
    torso, foot = walker.torso, walker.feet[leg_index]
    centre = foot.body.local_to_world((foot.a + foot.b) / 2)
    return (centre - torso.position).rotated(-torso.angle).x


def test_a_positive_pybullet_hip_target_swings_the_hanging_foot_backwards():
    world = World2D(physics=Physics2D(gravity=0.0))  # hanging in the air: no ground contact
    walker = world.settled()
    before = _foot_x_in_torso_frame(walker, 0)
    walker.track(force=4.0)
    for _ in range(120):
        walker.set_targets(np.radians([20, 0, 0, 0, 0, 0, 0, 0]))
        walker.space.step(walker.dt)
    assert _foot_x_in_torso_frame(walker, 0) < before - 0.02  # LH foot moved towards -x


def test_joint_angles_are_reported_in_pybullets_sign():
    world = World2D(physics=Physics2D(gravity=0.0))
    rollout = world.rollout(still_gait(**{"LH-prox": 20, "RF-dist": -10}), steps=600)
    assert np.degrees(rollout.joint_angles[-1]) == pytest.approx([20, 0, 0, 0, 0, 0, 0, -10], abs=0.5)


def test_a_gait_and_its_front_to_back_mirror_image_walk_opposite_ways(world):
    # the mirror image (x -> -x) swaps front and hind legs and flips every angle
    pacing = load_gait("pacing")
    swap = [2, 3, 0, 1, 6, 7, 4, 5]  # LH <-> LF, RH <-> RF
    mirrored = Gait.from_parts(pacing.frequency, pacing.force, -pacing.max_angle[swap], -pacing.offset[swap],
                               pacing.phase[swap])
    forward = world.final_position(pacing)[0]
    backward = world.final_position(mirrored)[0]
    assert abs(forward) > 1.0 and backward == pytest.approx(-forward, rel=0.2)


# -- the body -------------------------------------------------------------------------------------
def test_legs_and_torso_never_collide_with_each_other():
    walker = World2D(physics=Physics2D(gravity=0.0)).build()  # in the air: any contact would be a self-collision
    walker.track(force=5.0)
    for step in range(240):
        swing = np.radians(170) * math.sin(step / 20)  # hips sweep the legs through each other and the torso
        walker.set_targets([swing, -swing, -swing, swing, -swing, swing, swing, -swing])
        walker.space.step(walker.dt)
        contacts = []
        for body in walker.bodies:
            body.each_arbiter(contacts.append)
        assert not contacts, f"step {step}: walker shapes touched each other"
    assert {shape.filter.group for body in walker.bodies for shape in body.shapes} == {WALKER_GROUP}


def test_all_four_feet_and_nothing_else_touch_the_ground_when_standing(world):
    walker = world.settled()
    feet, torso = walker.touching()
    assert feet == [True, True, True, True] and torso is False


def test_the_settle_phase_holds_the_joints_with_the_hold_torque():
    held = World2D().settled()
    weak = World2D(physics=Physics2D(hold_torque=0.01)).settled()
    assert np.abs(held.joint_angles()).max() < np.radians(0.5)
    assert np.abs(weak.joint_angles()).max() > np.radians(10)  # 0.01 N*m cannot carry the body: the legs fold


def test_standing_still_keeps_the_torso_where_it_settled(world):
    rollout = world.rollout(still_gait(), steps=EPISODE_STEPS)
    assert abs(rollout.final_position[0]) < 1e-3
    assert rollout.final_position[2] == pytest.approx(PAPER_BODY.foot_depth, abs=2e-3)
    assert rollout.foot_contacts.all()


@pytest.mark.parametrize("body", [PAPER_BODY, CONVENTIONAL_BODY], ids=["paper", "conventional"])
def test_moments_of_inertia_are_pybullets(body):
    import os
    import tempfile

    from quadlib.worlds._pybullet import p
    from quadlib.worlds._silence import silenced

    fd, path = tempfile.mkstemp(suffix=".urdf")
    with os.fdopen(fd, "w") as handle:
        handle.write(body.to_urdf())
    with silenced():
        client = p.connect(p.DIRECT)
        robot = p.loadURDF(path, physicsClientId=client)
    try:
        iyy = {p.getJointInfo(robot, j, physicsClientId=client)[12].decode():
               p.getDynamicsInfo(robot, j, physicsClientId=client)[2][1] for j in range(8)}
        torso = p.getDynamicsInfo(robot, -1, physicsClientId=client)[2][1]
    finally:
        p.disconnect(client)
        os.unlink(path)
    layout = leg_layout(body, "LH")
    assert torso_moment(body) == pytest.approx(torso, rel=1e-6)
    assert layout["prox"]["moment"] == pytest.approx(iyy["LH-prox"], rel=1e-6)
    assert layout["dist"]["moment"] == pytest.approx(iyy["LH-dist"], rel=1e-6)


def test_paper_hips_turn_about_the_torso_centre_and_knees_sit_mid_thigh():
    layout = leg_layout(PAPER_BODY, "LF")
    assert layout["hip"] == (0.0, 0.0)
    assert layout["knee"] == pytest.approx((0.13, -0.105))
    assert layout["prox"]["center_of_gravity"] == (0.0, 0.0)  # mass at the joint frame
    assert layout["dist"]["center_of_gravity"] == (0.0, 0.0)


# -- the record -----------------------------------------------------------------------------------
def test_a_rollout_has_the_3d_worlds_shape(trot_rollout):
    r = trot_rollout
    n = len(r.step_index)
    assert r.world == "2d" and r.steps == SHORT and r.settle_steps == SETTLE_STEPS
    assert r.step_index[0] == SETTLE_STEPS and r.step_index[-1] == SHORT
    assert n == (SHORT - SETTLE_STEPS) // 4 + 1
    assert r.base_position.shape == (n, 3) and r.base_orientation.shape == (n, 4)
    assert r.joint_angles.shape == r.joint_velocities.shape == r.joint_torques.shape == (n, 8)
    assert r.foot_contacts.shape == (n, 4) and r.foot_contacts.dtype == bool
    assert r.extras["segment_poses"].shape == (n, len(BODY_NAMES), 3)


def test_positions_map_to_3d_axes(trot_rollout):
    r = trot_rollout
    poses = r.extras["segment_poses"]
    assert np.all(r.base_position[:, 1] == 0.0)
    assert np.array_equal(r.base_position[:, [0, 2]], poses[:, 0, :2])  # pymunk (x, y up) -> (x, z)
    assert np.array_equal(r.final_position, r.base_position[-1])
    assert r.summary()["fitness"]["abs_x_minus_abs_y"] == abs(r.final_position[0])


def test_a_nose_up_pitch_becomes_a_negative_rotation_about_y():
    q = pitch_quaternion([0.3])[0]
    assert q == pytest.approx([0.0, math.sin(-0.15), 0.0, math.cos(-0.15)])


def test_torques_are_magnitudes_within_the_gaits_force():
    world = World2D(physics=Physics2D(gravity=0.0))
    rollout = world.rollout(still_gait(force=0.5, **{"LH-prox": 20}), steps=240, sample_every=1)
    assert not rollout.extras["torques_signed"]
    assert rollout.joint_torques.min() >= 0.0
    assert rollout.joint_torques.max() <= 0.5 * (1 + 1e-9)
    assert rollout.joint_torques[1, 0] == pytest.approx(0.5)  # saturated, pushing towards +20 deg


def test_torques_are_the_impulse_pymunk_reports_over_the_time_step(world):
    from quadlib.worlds.walker2d import TorqueReader

    walker = world.settled()
    walker.track(2.0)
    walker.set_targets(np.radians([20, -10, 5, 0, -20, 10, 0, 5]))
    walker.space.step(walker.dt)
    expected = [servo.impulse / walker.dt for servo in walker.servos]
    assert TorqueReader(walker)().tolist() == expected


def test_a_body_that_ends_upside_down_is_flagged_as_fallen(world):
    flip = still_gait(force=5.0, **{f"{leg}-prox": 180 for leg in ("LH", "LF", "RH", "RF")})
    flip = flip.with_gene("frequency", 0.02)
    assert world.rollout(flip).fell is True
    assert world.rollout(still_gait(), steps=SHORT).fell is False


def test_a_run_that_blows_up_is_flagged_non_finite():
    weightless = PAPER_BODY.replace(torso_mass=1e-300, prox_mass=1e-300, dist_mass=1e-300)
    rollout = World2D(weightless).rollout(load_gait("trot"), steps=SHORT)
    assert rollout.nonfinite and math.isnan(rollout.fitness["euclidean"])


def test_boogie_nets_near_zero_as_in_3d(world):
    assert abs(world.final_position(load_gait("boogie"))[0]) < 0.05


# -- bad input --------------------------------------------------------------------------------------
@pytest.mark.parametrize("call, message", [
    (lambda w: w.rollout("trot", steps=100), "steps must be a whole number >= settle_steps"),
    (lambda w: w.final_position("trot", steps=250.5), "steps must be a whole number"),
    (lambda w: w.rollout("trot", sample_every=0), "sample_every must be a whole number >= 1"),
    (lambda w: w.final_position([0.1] * 25), "a gait vector has 26 genes, got 25"),
    (lambda w: w.final_position("gallop"), "unknown gait 'gallop'"),
])
def test_bad_run_arguments_are_named(world, call, message):
    with pytest.raises((GaitError, PhysicsError), match=message):
        call(world)


@pytest.mark.parametrize("kwargs, message", [
    (dict(settle_steps=-1), "settle_steps must be a whole number >= 0"),
    (dict(morphology="paper"), "morphology must be a Morphology"),
    (dict(morphology={"legs": 6}), "bad morphology fields"),
    (dict(physics={"gravity_z": -10}), r"unknown physics2d field\(s\) \['gravity_z'\]"),
    (dict(physics=Physics2D), "physics must be a Physics2D"),
])
def test_bad_world_arguments_are_named(kwargs, message):
    with pytest.raises(ConfigError, match=message):
        World2D(**kwargs)


@pytest.mark.parametrize("field, value, message", [
    ("iterations", 0, "iterations must be a whole number >= 1"),
    ("time_step", 0.0, "time_step must be > 0"),
    ("damping", 1.5, "damping is a fraction"),
    ("ground_friction", float("nan"), "ground_friction must be a number"),
    ("position_gain", 0.0, "position_gain must be in"),
])
def test_bad_physics_is_named(field, value, message):
    with pytest.raises(PhysicsError, match=message):
        Physics2D(**{field: value})


# -- entry points -------------------------------------------------------------------------------------
def test_simulate2d_is_a_fresh_world_rollout(world):
    assert simulate2d("boogie", steps=SHORT).final_position.tobytes() == \
        world.final_position("boogie", steps=SHORT).tobytes()


def test_the_cli_prints_the_same_json_as_3d(capsys, world):
    from quadlib.cli.main import main

    assert main(["simulate", "trot", "--world", "2d", "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == json.loads(json.dumps(world.rollout("trot").summary()))
    assert set(printed) == {"final_position", "fitness", "fell"}
