"""quadlib.viz.gait_plots draws what a gait commands: the curves are Gait.targets in degrees, the clock its phases."""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from quadlib import JOINT_NAMES, GaitError, load_gait
from quadlib.viz.gait_plots import (LEG_COLORS, period_steps, phase_differences, phase_report, plot_gait,
                           plot_joint_targets, plot_phase_clock)


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def test_joint_target_curves_are_the_gaits_targets_in_degrees():
    gait = load_gait("trot")
    ax = plot_joint_targets(gait)
    assert [line.get_label() for line in ax.lines] == list(JOINT_NAMES)
    for j, line in enumerate(ax.lines):
        t, angle = line.get_data()
        np.testing.assert_allclose(angle, np.degrees(gait.targets(t)[:, j]))


def test_joint_target_curves_span_the_requested_cycles():
    gait = load_gait("pacing")
    t, _ = plot_joint_targets(gait, cycles=3).lines[0].get_data()
    assert t[0] == 0 and t[-1] == pytest.approx(3 * 2 * math.pi / 0.08)


def test_a_segment_name_selects_the_four_hips():
    ax = plot_joint_targets("boogie", joints="prox")
    assert [line.get_label() for line in ax.lines] == ["LH-prox", "LF-prox", "RH-prox", "RF-prox"]


def test_an_unknown_joint_is_named():
    with pytest.raises(GaitError, match="'LH-hip'"):
        plot_joint_targets("trot", joints=["LH-hip"])


def test_the_clock_draws_one_hand_per_leg_at_its_phase_and_amplitude():
    gait = load_gait("trot")
    ax = plot_phase_clock(gait, segment="dist")
    assert len(ax.lines) == 4
    for leg, line in zip(LEG_COLORS, ax.lines):
        joint = gait.joint(f"{leg}-dist")
        theta, r = line.get_data()
        np.testing.assert_allclose(theta, [math.radians(joint.phase)] * 2)
        np.testing.assert_allclose(r, [0.0, joint.max_angle])
        assert line.get_color() == LEG_COLORS[leg]


def test_the_clock_refuses_a_cartesian_axes():
    _, ax = plt.subplots()
    with pytest.raises(ValueError, match="polar"):
        plot_phase_clock("trot", ax=ax)


def test_the_gait_overview_has_curves_and_clocks_for_hips_and_knees():
    fig = plot_gait("speed_boat")
    assert sorted(ax.name for ax in fig.axes) == ["polar", "polar", "rectilinear", "rectilinear"]


def test_phase_differences_of_a_textbook_trot():
    gait = load_gait("boogie").with_joint("LF-prox", phase=180).with_joint("RH-prox", phase=180)
    assert phase_differences(gait) == {"LH-LF": -180.0, "RH-RF": -180.0, "LH-RF": 0.0, "LF-RH": 0.0,
                                       "LH-RH": -180.0, "LF-RF": -180.0}


def test_phase_differences_wrap_to_half_a_turn():
    gait = load_gait("boogie").with_joint("LF-prox", phase=350)
    assert phase_differences(gait)["LH-LF"] == pytest.approx(-10.0)


def test_a_period_needs_a_positive_frequency():
    with pytest.raises(GaitError, match="frequency must be positive"):
        period_steps(0.0)


def test_the_phase_report_lists_every_pair_for_hips_and_knees():
    report = phase_report("trot").splitlines()
    pair_rows = [line for line in report if line[12:17] in {"LH-LF", "RH-RF", "LH-RF", "LF-RH", "LH-RH", "LF-RF"}]
    assert len(pair_rows) == 6
    lh_rf = next(line for line in pair_rows if "LH-RF" in line).split()
    diffs = phase_differences("trot", "prox")["LH-RF"], phase_differences("trot", "dist")["LH-RF"]
    assert [int(v) for v in lh_rf[-2:]] == [round(d) for d in diffs]
    assert any(line.startswith("amplitude of the hips") for line in report)


def test_the_clock_draws_a_negative_amplitude_half_a_cycle_on():
    gait = load_gait("boogie").with_joint("LH-prox", max_angle=-20, phase=30)
    theta, r = plot_phase_clock(gait).lines[0].get_data()
    np.testing.assert_allclose(theta, [math.radians(210)] * 2)
    np.testing.assert_allclose(r, [0.0, 20.0])
