"""The sliders' callbacks of notebooks 01 and 02: each returns a figure of what its values ask for."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pymunk  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from quadlib.viz import interactive  # noqa: E402


def texts(fig) -> str:
    return " ".join(ax.get_title() for ax in fig.axes)


def test_the_sinusoid_draws_the_asked_curve_with_its_period_and_peak():
    fig = interactive.draw_sinusoid(max_angle=10, offset=5, phase=90, frequency=0.1)
    assert isinstance(fig, Figure)
    curve = fig.axes[0].lines[1].get_ydata()
    assert np.isclose(curve.max(), 15, atol=0.01) and np.isclose(curve.min(), -5, atol=0.01)
    assert "period 63 steps" in texts(fig) and "first peak at step 0" in texts(fig)


def test_a_phase_of_zero_peaks_a_quarter_cycle_in():
    fig = interactive.draw_sinusoid(phase=0, frequency=0.1)
    assert "first peak at step 16" in texts(fig)  # (pi / 2) / 0.1


def test_the_walking_template_gives_both_joints_of_a_leg_its_phase():
    gait = interactive.walking_template([0, 180, 180, 0], name="trot")
    assert gait.phase.tolist() == [0, 0, 180, 180, 180, 180, 0, 0]
    assert set(gait.max_angle) == {interactive.TEMPLATE_AMPLITUDE}
    assert gait.offset.tolist() == [0.0, interactive.TEMPLATE_KNEE_OFFSET] * 4


def test_the_walking_template_wraps_phases_into_one_turn():
    assert interactive.walking_template([-90, 450, 0, 360]).phase.tolist()[::2] == [270, 90, 0, 0]


def test_the_phase_walk_draws_a_clock_and_a_titled_filmstrip_of_the_short_run():
    fig = interactive.draw_phase_walk(LH=0, LF=180, RH=180, RF=0, steps=120)
    assert len(fig.axes) == 2 and fig.axes[0].name == "polar"
    assert "phases LH 0, LF 180, RH 180, RF 0" in texts(fig) and " m in 0.5 s" in texts(fig)


def test_the_walk_picture_title_gives_the_distance_it_returns():
    run = interactive.walk_rollout(interactive.walking_template([0, 180, 180, 0]), steps=240)
    fig = Figure()
    x = interactive.walk_picture(run, fig.add_subplot())
    assert f"{x:+.2f} m in 1 s" in fig.axes[0].get_title()


def test_force_and_frequency_change_the_gait_that_is_run():
    fig = interactive.draw_force_frequency(force=2.5, frequency=0.2, steps=120)
    assert "trot at 2.5 N*m, 0.2 rad/step" in texts(fig)
    assert len(fig.axes) == 2


def test_force_and_frequency_accept_a_gait_object():
    from quadlib import load_gait

    fig = interactive.draw_force_frequency(force=1.0, frequency=0.1, gait=load_gait("pacing"), steps=60)
    assert "pacing at 1 N*m" in texts(fig)


def test_an_unknown_gait_name_is_refused_clearly():
    from quadlib.errors import QuadlibError

    with pytest.raises(QuadlibError, match="not a gait"):
        interactive.draw_force_frequency(gait="not a gait", steps=30)


def extent(patch) -> list:
    """x_min, x_max, y_min, y_max of a patch's outline (m)."""
    xy = patch.get_xy()
    return [xy[:, 0].min(), xy[:, 0].max(), xy[:, 1].min(), xy[:, 1].max()]


def test_draw_space_draws_every_moving_shape_and_the_ground():
    space = pymunk.Space()
    space.add(pymunk.Segment(space.static_body, (-1, -0.05), (1, -0.05), 0.05))
    box = pymunk.Body(1.0, 1.0)
    stick = pymunk.Body(1.0, 1.0)
    box.position, stick.position = (1.0, 2.0), (-1.0, 0.5)
    space.add(box, pymunk.Poly.create_box(box, (0.3, 0.1)), stick, pymunk.Segment(stick, (0, 0), (0, -0.1), 0.02))
    fig = Figure()
    ax = interactive.draw_space(space, fig.add_subplot())
    box_patch, stick_patch = ax.patches  # the two moving shapes, where their bodies are
    np.testing.assert_allclose(extent(box_patch), [0.85, 1.15, 1.95, 2.05], atol=1e-9)  # 0.3 x 0.1 about (1, 2)
    np.testing.assert_allclose(extent(stick_patch), [-1.02, -0.98, 0.38, 0.52], atol=1e-9)  # 0.1 long, radius 0.02
    (ground,) = ax.lines  # the static segment is drawn as the ground line at height 0
    assert list(ground.get_ydata()) == [0, 0]
