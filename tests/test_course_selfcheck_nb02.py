"""Notebook 02's new exercises: the servo law, one leg in pymunk in three steps, the feet's slip, and the fallbacks."""


import numpy as np
import pymunk
import pytest

from quadlib.course.selfcheck import nb02


def problems(capsys) -> list[str]:
    """The teaching messages a check printed (its '  - ' lines)."""
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def unfinished(*args, **kwargs):
    ...


# -- the servo law ----------------------------------------------------------------------------------
def servo(angle, velocity, target, force, inertia, dt=1 / 240, gain=0.1):
    wanted = gain * (target - angle) / dt
    impulse = min(max(inertia * (wanted - velocity), -force * dt), force * dt)
    return velocity + impulse / inertia


def test_the_servo_law_passes_both_checks():
    assert nb02.check_servo_velocity(servo) is True
    assert nb02.check_servo_matches_pymunk(servo) is True


def test_a_law_without_the_force_limit_is_named(capsys):
    assert nb02.check_servo_velocity(lambda a, v, t, f, i, dt=1 / 240, gain=0.1: gain * (t - a) / dt) is False
    assert problems(capsys)[0].startswith("the force is a torque limit")


def test_a_law_that_clamps_the_velocity_change_without_the_inertia_is_named(capsys):
    def no_inertia(a, v, t, f, i, dt=1 / 240, gain=0.1):
        return v + np.clip(gain * (t - a) / dt - v, -f * dt, f * dt)

    assert nb02.check_servo_velocity(no_inertia) is False
    assert "through the inertia" in problems(capsys)[0]


def test_a_law_with_the_error_reversed_is_named(capsys):
    assert nb02.check_servo_velocity(lambda a, v, t, f, i, dt=1 / 240, gain=0.1: servo(t, v, a, f, i, dt, gain)) is False
    assert problems(capsys)[0].startswith("the error is target - angle")


def test_a_law_with_a_fixed_time_step_is_told_to_use_its_arguments(capsys):
    assert nb02.check_servo_velocity(lambda a, v, t, f, i, dt=1 / 240, gain=0.1: servo(a, v, t, f, i)) is False
    assert "use the arguments dt and gain" in problems(capsys)[0]


def test_the_servo_run_follows_pymunks_servo_to_rounding():
    from quadlib.worlds.walker2d import servo_response

    engine, _ = servo_response(0.006, 0.05, 0.3, 80)
    assert np.max(np.abs(nb02.servo_run(servo, 0.006, 0.05, 0.3, 80) - engine)) < 1e-12


def test_the_servo_fallback_picks_the_reference_for_an_unfinished_stub():
    assert nb02.use_servo_velocity(unfinished) is nb02._reference_servo_velocity


# -- one leg in pymunk, in three steps ------------------------------------------------------------------
def segment_with(change):
    """The reference segment with one thing broken by ``change(body, shape, mass, top, length, radius, group)``."""
    def segment(mass, top, length, radius, group):
        body, shape = nb02._reference_leg_segment(mass, top, length, radius, group)
        return change(body, shape, mass, top, length, radius, group) or (body, shape)
    return segment


def test_the_reference_steps_pass_their_checks():
    assert nb02.check_leg_segment(nb02._reference_leg_segment) is True
    assert nb02.check_leg_pivots(nb02._reference_leg_pivots) is True
    assert nb02.check_leg_motors(nb02._reference_leg_motors) is True


def test_a_segment_with_a_fixed_collision_group_is_named(capsys):
    def group_one(body, shape, *args):
        shape.filter = pymunk.ShapeFilter(group=1)

    assert nb02.check_leg_segment(segment_with(group_one)) is False
    assert "collision group is 1" in problems(capsys)[0]


def test_a_segment_in_world_coordinates_is_named(capsys):
    def world_ends(body, shape, mass, top, length, radius, group):
        world = pymunk.Segment(body, top, (top[0], top[1] - length), radius)
        world.friction, world.filter = shape.friction, shape.filter
        return body, world

    assert nb02.check_leg_segment(segment_with(world_ends)) is False
    assert "world points" in problems(capsys)[0]


def test_a_moment_without_the_radius_is_named(capsys):
    def thin(body, shape, mass, top, length, radius, group):
        body.moment = pymunk.moment_for_segment(mass, (0, 0), (0, -length), 0.0)

    assert nb02.check_leg_segment(segment_with(thin)) is False
    assert "Pass the radius too" in problems(capsys)[0]


def test_a_segment_left_at_the_origin_is_named(capsys):
    def unplaced(body, shape, *args):
        body.position = (0, 0)

    assert nb02.check_leg_segment(segment_with(unplaced)) is False
    assert "origin is at (0, 0)" in problems(capsys)[0]


def test_a_segment_without_the_urdf_friction_is_named(capsys):
    def slippery(body, shape, *args):
        shape.friction = 0.5

    assert nb02.check_leg_segment(segment_with(slippery)) is False
    assert "friction is 0.5" in problems(capsys)[0]


def test_a_knee_pivot_at_the_hip_is_named(capsys):
    def knee_at_the_hip(torso, thigh, shin, hip, knee):
        return pymunk.PivotJoint(torso, thigh, hip), pymunk.PivotJoint(thigh, shin, hip)

    assert nb02.check_leg_pivots(knee_at_the_hip) is False
    assert "pin both at the knee" in problems(capsys)[0]


def test_a_pivot_given_the_hip_in_body_coordinates_is_named(capsys):
    def local_zero(torso, thigh, shin, hip, knee):
        return pymunk.PivotJoint(torso, thigh, (0, 0)), pymunk.PivotJoint(thigh, shin, knee)

    assert nb02.check_leg_pivots(local_zero) is False
    assert "takes a world point" in problems(capsys)[0]


def test_a_knee_pivot_on_the_torso_is_named(capsys):
    def knee_on_torso(torso, thigh, shin, hip, knee):
        return pymunk.PivotJoint(torso, thigh, hip), pymunk.PivotJoint(torso, shin, knee)

    assert nb02.check_leg_pivots(knee_on_torso) is False
    assert "the knee pivot joins the torso and shin" in problems(capsys)[0]


def test_pivots_with_explicit_anchors_in_body_coordinates_pass():
    def anchors(torso, thigh, shin, hip, knee):
        return (pymunk.PivotJoint(torso, thigh, torso.world_to_local(hip), (0, 0)),
                pymunk.PivotJoint(thigh, shin, thigh.world_to_local(knee), (0, 0)))

    assert nb02.check_leg_pivots(anchors) is True


def test_a_motor_with_child_and_parent_swapped_is_named(capsys):
    def swapped(torso, thigh, shin):
        return pymunk.GearJoint(thigh, torso, 0.0, 1.0), pymunk.GearJoint(thigh, shin, 0.0, 1.0)

    assert nb02.check_leg_motors(swapped) is False
    assert "swapped: the parent comes first" in problems(capsys)[0]


def test_a_knee_motor_on_the_torso_is_named(capsys):
    def knee_on_torso(torso, thigh, shin):
        return pymunk.GearJoint(torso, thigh, 0.0, 1.0), pymunk.GearJoint(torso, shin, 0.0, 1.0)

    assert nb02.check_leg_motors(knee_on_torso) is False
    assert "GearJoint(thigh, shin, 0, 1)" in problems(capsys)[0]


def test_a_motor_with_ratio_zero_is_named(capsys):
    def no_ratio(torso, thigh, shin):
        return pymunk.GearJoint(torso, thigh, 0.0, 0.0), pymunk.GearJoint(thigh, shin, 0.0, 1.0)

    assert nb02.check_leg_motors(no_ratio) is False
    assert "ratio 0" in problems(capsys)[0]


def test_an_unfinished_step_falls_back_to_the_reference_and_the_leg_still_builds(capsys):
    build = nb02.use_leg(unfinished, nb02._reference_leg_pivots, unfinished)
    space, torso, hip = nb02.leg_bench()
    leg = build(space, torso, hip)
    assert len(leg["bodies"]) == 2 and all(m in space.constraints for m in leg["motors"])
    assert capsys.readouterr().out.count("reference implementation") == 2


def test_a_dropped_reference_leg_carries_the_torso():
    space, torso, hip = nb02.leg_bench()
    leg = nb02.assemble_leg(space, torso, hip)
    nb02.drive_leg(space, leg, 200)
    assert 0.2 < torso.position.y < 0.3


# -- the feet's slip ---------------------------------------------------------------------------------
def test_the_reference_slip_passes_both_checks():
    assert nb02.check_foot_slip(nb02._reference_foot_slip) is True
    assert nb02.check_foot_slip_on_a_run(nb02._reference_foot_slip) is True


def test_a_rolling_foot_does_not_slip():
    n = 20
    angle = np.linspace(0, 1, n)[:, None] * np.ones((1, 4))
    slid = nb02._reference_foot_slip(-0.02 * angle, angle, np.ones((n, 4), bool), 0.02)
    assert np.allclose(slid, 0.0)


@pytest.mark.parametrize("index", range(len(nb02._slip_mistakes())))
def test_each_modelled_slip_mistake_gets_its_message(capsys, index):
    message, mistaken = nb02._slip_mistakes()[index]
    assert nb02.check_foot_slip(mistaken) is False
    assert problems(capsys)[0].endswith(message)


def test_a_slip_summed_over_the_feet_is_told_the_shape(capsys):
    assert nb02.check_foot_slip(lambda x, a, d, r: nb02._reference_foot_slip(x, a, d, r).sum()) is False
    assert "shape (4,)" in problems(capsys)[0]


def test_the_slip_fallback_picks_the_reference_for_an_unfinished_stub():
    assert nb02.use_foot_slip(unfinished) is nb02._reference_foot_slip


# -- one change, farther ---------------------------------------------------------------------------
def test_the_farther_fallback_picks_the_reference_for_an_unfinished_stub():
    assert nb02.use_make_farther(unfinished) is nb02._reference_make_farther


# -- the library pieces behind 02's experiments ----------------------------------------------------------
def test_servo_response_with_torque_to_spare_closes_a_tenth_of_the_error_per_step_a_step_late():
    from quadlib.worlds.walker2d import servo_response

    angles, _ = servo_response(0.006, 100.0, 1.0, 30)
    expected = np.concatenate([[0.0], 1 - 0.9 ** np.arange(30)])  # pymunk moves the body before the motor acts
    assert np.allclose(angles, expected, atol=1e-12)


def test_servo_response_refuses_a_body_without_inertia():
    from quadlib.errors import PhysicsError
    from quadlib.worlds.walker2d import servo_response

    with pytest.raises(PhysicsError, match="inertia > 0"):
        servo_response(0.0, 1.0, 0.3, 10)


def test_foot_track_puts_the_settled_feet_on_the_ground():
    from quadlib.worlds.world2d import World2D, foot_track

    run = World2D().rollout("boogie", steps=210, sample_every=10)
    x, y, angle, radius = foot_track(run)
    assert x.shape == y.shape == angle.shape == (len(run.step_index), 4)
    assert np.all(np.abs(y[0] - radius) < 0.01)  # each lowest point within a centimetre of the ground's top


def test_foot_track_refuses_a_rollout_without_segment_poses():
    from quadlib.errors import PhysicsError
    from quadlib.worlds.world2d import World2D, foot_track

    run = World2D().rollout("boogie", steps=210, sample_every=10)
    run.extras.pop("segment_poses")
    with pytest.raises(PhysicsError, match="2D rollout"):
        foot_track(run)


# -- distance and speed from the torso's path ----------------------------------------------------------
def right_distance_and_speed(x, dt, window=1.0):
    x = np.asarray(x, dtype=float)
    distance = abs(x[-1] - x[0])
    w = round(window / dt)
    return distance, distance / ((len(x) - 1) * dt), np.max(np.abs(x[w:] - x[:-w])) / (w * dt)


def test_a_right_distance_and_speed_passes_both_checks():
    assert nb02.check_distance_and_speed(right_distance_and_speed) is True
    assert nb02.check_distance_and_speed_on_a_run(right_distance_and_speed) is True


def test_a_steady_backwards_walk_has_a_positive_distance_and_its_speed_as_top_speed():
    distance, speed, top = nb02._reference_distance_and_speed(-0.5 * np.arange(0, 121) / 60, 1 / 60)
    assert distance == pytest.approx(1.0) and speed == pytest.approx(0.5) and top == pytest.approx(0.5)


def _with_top(top_of):
    def fn(x, dt, window=1.0):
        distance, speed, _ = right_distance_and_speed(x, dt, window)
        return distance, speed, top_of(np.asarray(x, dtype=float), dt, window)
    return fn


@pytest.mark.parametrize("wrong, start", [
    (lambda x, dt, window=1.0: (x[-1] - x[0], (x[-1] - x[0]) / ((len(x) - 1) * dt),
                                right_distance_and_speed(x, dt, window)[2]), "the distance is how far"),
    (lambda x, dt, window=1.0: (abs(x[-1] - x[0]), abs(x[-1] - x[0]) / (len(x) * dt),
                                right_distance_and_speed(x, dt, window)[2]), "n samples span n - 1 intervals"),
    (_with_top(lambda x, dt, window: np.max(np.abs(np.diff(x))) / dt), "the top speed is over a window"),
    (_with_top(lambda x, dt, window: np.max(np.abs(x[1:] - x[:-1])) / window), "`window` is in seconds"),
    (_with_top(lambda x, dt, window: np.max(x[round(window / dt):] - x[:-round(window / dt)]) / window),
     "take the size of each window's displacement"),
])
def test_the_usual_distance_and_speed_mistakes_are_named(capsys, wrong, start):
    assert nb02.check_distance_and_speed(wrong) is False
    assert start in problems(capsys)[0]


def test_two_numbers_instead_of_three_are_asked_for_three(capsys):
    assert nb02.check_distance_and_speed(lambda x, dt, window=1.0: (1.0, 2.0)) is False
    assert "three numbers" in problems(capsys)[0]


def test_the_distance_and_speed_fallback_picks_the_reference_for_an_unfinished_stub():
    assert nb02.use_distance_and_speed(lambda x, dt, window=1.0: None) is nb02._reference_distance_and_speed
    assert nb02.use_distance_and_speed(right_distance_and_speed) is right_distance_and_speed
