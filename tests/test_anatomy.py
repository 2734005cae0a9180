"""quadlib.viz.anatomy: the legs' kinematic chain agrees with pybullet's, and the drawing shows it."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

from quadlib.worlds._pybullet import p
from quadlib.body.kinematics import foot_positions, leg_pose
from quadlib.viz.anatomy import draw_body, plot_anatomy, settled_still
from quadlib.gait import LEGS, GaitError
from quadlib.body.morphology import CONVENTIONAL_BODY, PAPER_BODY, PAPER_INDEX_OF_URDF_JOINT, URDF_LINKS
from quadlib.worlds.world3d import World3D


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def _pybullet_points(body, angles):
    """Link frames and centres of mass (torso frame) from pybullet, joints set to ``angles`` (paper order)."""
    with World3D(body, settle_steps=0) as world:  # unsettled: the torso still at its spawn pose
        for j in range(8):
            p.resetJointState(world.body, j, angles[PAPER_INDEX_OF_URDF_JOINT[j]], physicsClientId=world.client)
        base = np.array(p.getBasePositionAndOrientation(world.body, physicsClientId=world.client)[0])
        states = [p.getLinkState(world.body, j, computeForwardKinematics=1, physicsClientId=world.client)
                  for j in range(8)]
    return {name: (np.array(s[4]) - base, np.array(s[0]) - base) for name, s in zip(URDF_LINKS, states)}


@pytest.mark.parametrize("body", [PAPER_BODY, CONVENTIONAL_BODY], ids=["paper", "conventional"])
def test_joint_points_and_mass_points_match_pybullet(body):
    angles = np.random.default_rng(3).uniform(-0.8, 0.8, 8)
    points = _pybullet_points(body, angles)
    for k, leg in enumerate(LEGS):
        pose = leg_pose(body, leg, angles[2 * k], angles[2 * k + 1])
        prox_frame, prox_com = points[f"{leg}-prox"]
        dist_frame, dist_com = points[f"{leg}-dist"]
        np.testing.assert_allclose(prox_frame, pose.hip, atol=1e-6)
        np.testing.assert_allclose(dist_frame, pose.knee, atol=1e-6)
        np.testing.assert_allclose(prox_com, pose.prox_mass, atol=1e-6)
        np.testing.assert_allclose(dist_com, pose.dist_mass, atol=1e-6)


def test_the_paper_body_has_all_four_hips_at_the_torso_centre():
    for leg in LEGS:
        np.testing.assert_array_equal(leg_pose(PAPER_BODY, leg).hip, [0, 0, 0])


def test_the_paper_body_keeps_its_proximal_masses_at_the_torso_centre_whatever_the_hip_does():
    np.testing.assert_allclose(leg_pose(PAPER_BODY, "RF", hip_angle=0.6).prox_mass, [0, 0, 0])


def test_the_conventional_body_has_its_hips_at_the_top_of_each_leg():
    pose = leg_pose(CONVENTIONAL_BODY, "LF")
    top = CONVENTIONAL_BODY.prox_center_z + CONVENTIONAL_BODY.prox_height / 2
    np.testing.assert_allclose(pose.hip, [0.13, 0.08, top])
    np.testing.assert_allclose(pose.prox_ends[0][2] + CONVENTIONAL_BODY.prox_radius, top)


def test_a_positive_hip_angle_swings_a_hanging_foot_backwards():
    for body in (PAPER_BODY, CONVENTIONAL_BODY):
        assert leg_pose(body, "LH", hip_angle=0.3).foot[0] < leg_pose(body, "LH").foot[0]


def test_a_standing_foot_is_at_the_bodys_foot_depth():
    for body in (PAPER_BODY, CONVENTIONAL_BODY):
        assert leg_pose(body, "RH").foot[2] == pytest.approx(-body.foot_depth)


def test_foot_positions_are_the_feet_of_leg_pose_for_every_sample():
    angles = np.random.default_rng(0).uniform(-1, 1, (5, 8))
    feet = foot_positions(PAPER_BODY, angles)
    assert feet.shape == (5, 4, 3)
    for n in range(5):
        for k, leg in enumerate(LEGS):
            pose = leg_pose(PAPER_BODY, leg, angles[n, 2 * k], angles[n, 2 * k + 1])
            np.testing.assert_allclose(feet[n, k], pose.foot)


def test_an_unknown_leg_is_named():
    with pytest.raises(GaitError, match="unknown leg 'XX'"):
        leg_pose(PAPER_BODY, "XX")


def test_foot_positions_need_eight_joint_columns():
    with pytest.raises(GaitError, match=r"shape \(n, 8\)"):
        foot_positions(PAPER_BODY, np.zeros((3, 4)))


def test_the_side_view_marks_the_paper_hips_at_the_torso_centre():
    ax = draw_body(PAPER_BODY, "side", sweep_deg=0)
    (hip_marks,) = [line for line in ax.lines if line.get_label() == "hip axis"]
    assert tuple(hip_marks.get_xydata()[0]) == (0.0, 0.0)


def test_the_anatomy_figure_has_a_side_and_a_front_view_per_body():
    fig = plot_anatomy()
    titles = [ax.get_title() for ax in fig.axes]
    assert titles == ["paper body, side view", "paper body, front view", "conventional body, side view",
                      "conventional body, front view"]


def test_an_unknown_view_is_named():
    with pytest.raises(GaitError, match="'side' or 'front'"):
        draw_body(PAPER_BODY, "top")


def test_the_settled_still_is_a_picture():
    from quadlib.viz.render import Camera
    image = settled_still(camera=Camera(width=64, height=48))
    assert image.shape == (48, 64, 3) and image.dtype == np.uint8
    assert image.std() > 0


def test_the_joint_angle_slider_titles_each_body_with_its_feet_heights():
    import matplotlib.pyplot as plt

    from quadlib.viz.anatomy import draw_joint_angles

    figure = draw_joint_angles(hip_deg=20.0, knee_deg=0.0)
    titles = [ax.get_title() for ax in figure.axes]
    plt.close(figure)
    paper_lf = leg_pose(PAPER_BODY, "LF", np.radians(20.0)).foot[2]
    assert titles[0].startswith("paper:") and f"LF foot z = {paper_lf:+.3f} m" in titles[0]
    assert titles[1].startswith("conventional:")


def test_the_joint_angle_slider_keeps_its_axes_as_the_angles_change():
    import matplotlib.pyplot as plt

    from quadlib.viz.anatomy import draw_joint_angles

    limits = []
    for hip in (-40.0, 40.0):
        figure = draw_joint_angles(hip_deg=hip, knee_deg=60.0)
        limits.append([(ax.get_xlim(), ax.get_ylim()) for ax in figure.axes])
        plt.close(figure)
    assert limits[0] == limits[1]
