"""quadlib.viz.draw2d: the 2D walker drawn with plain matplotlib (frames, GIFs, filmstrips, footfalls)."""

import io

import matplotlib
import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.patches import Polygon
from PIL import Image

from quadlib.viz import draw2d
from quadlib.worlds.walker2d import BODY_NAMES
from quadlib.worlds.world2d import World2D

STEPS = 440  # settle + 1 s of control


@pytest.fixture(scope="module")
def rollout():
    return World2D().rollout("pacing", steps=STEPS, sample_every=4)


def new_axes():
    return Figure().add_subplot()


def walker_patches(ax):
    return [p for p in ax.patches if isinstance(p, Polygon)]


def test_a_capsule_outline_spans_its_segment_plus_the_radius():
    outline = draw2d.capsule_outline((0.0, 0.0), (0.0, -0.05), 0.02)
    assert outline[:, 0].min() == pytest.approx(-0.02) and outline[:, 0].max() == pytest.approx(0.02)
    assert outline[:, 1].min() == pytest.approx(-0.07) and outline[:, 1].max() == pytest.approx(0.02)


def test_placing_an_outline_rotates_then_moves_it():
    moved = draw2d.place(np.array([[1.0, 0.0]]), (2.0, 3.0, np.pi / 2))
    assert moved[0] == pytest.approx([2.0, 4.0])


def test_a_frame_draws_all_nine_bodies_where_the_rollout_put_them(rollout):
    ax = draw2d.draw_frame(rollout, index=-1, ax=new_axes())
    patches = walker_patches(ax)
    assert len(patches) == len(BODY_NAMES)
    torso_x = rollout.extras["segment_poses"][-1, 0, 0]
    assert ax.get_xlim()[0] < torso_x < ax.get_xlim()[1]


def test_a_foot_on_the_ground_is_outlined(rollout):
    ax = draw2d.draw_frame(rollout, index=0, ax=new_axes())  # settled: all four feet down
    red = [p for p in walker_patches(ax) if matplotlib.colors.same_color(p.get_edgecolor(), draw2d.CONTACT_COLOR)]
    assert len(red) == 4


def test_a_gif_has_one_frame_per_stride_of_samples(rollout):
    data = draw2d.rollout_gif_bytes(rollout, fps=20, size=(160, 80))
    image = Image.open(io.BytesIO(data))
    stride = draw2d.frame_stride(rollout, fps=20)
    assert data[:6] == b"GIF89a" and image.size == (160, 80)
    assert image.n_frames == len(range(0, len(rollout.step_index), stride))


def test_gif_frames_play_in_real_time_by_default(rollout):
    assert draw2d.frame_stride(rollout, fps=20) * rollout.sample_every * rollout.dt == pytest.approx(1 / 20)


def test_save_gif_writes_the_file(rollout, tmp_path):
    path = draw2d.save_rollout_gif(rollout, tmp_path / "run" / "pacing.gif", size=(120, 60), start=400)
    assert path.read_bytes()[:6] == b"GIF89a"


def test_show_gif_gives_an_ipython_image(rollout):
    image = draw2d.show_rollout_gif(rollout, size=(120, 60), start=400)
    assert type(image).__name__ == "Image" and image.format == "gif"


def test_a_filmstrip_draws_count_poses(rollout):
    ax = draw2d.filmstrip(rollout, count=5, ax=new_axes())
    assert len(walker_patches(ax)) == 5 * len(BODY_NAMES)


def test_a_spread_filmstrip_shifts_each_pose(rollout):
    def torso_centres(spread):
        ax = draw2d.filmstrip(rollout, count=3, spread=spread, ax=new_axes())
        torsos = [p for p in walker_patches(ax) if matplotlib.colors.same_color(p.get_facecolor()[:3],
                                                                                draw2d.TORSO_COLOR)]
        return np.array([t.get_xy()[:, 0].mean() for t in torsos])

    assert torso_centres(0.5) - torso_centres(None) == pytest.approx([0.0, 0.5, 1.0])


def test_contact_intervals_are_the_runs_of_true():
    times = np.arange(6) * 0.1
    assert draw2d.contact_intervals(times, [1, 1, 0, 0, 1, 0]) == pytest.approx([(0.0, 0.2), (0.4, 0.1)])


def test_footfalls_draw_one_row_per_leg(rollout):
    ax = draw2d.plot_footfall_steps(rollout, ax=new_axes())
    assert [t.get_text() for t in ax.get_yticklabels()] == ["LH", "LF", "RH", "RF"]
    assert len(ax.collections) == 4


def test_a_rollout_without_poses_is_refused_with_a_reason(rollout):
    from dataclasses import replace
    three_d = replace(rollout, extras={})
    with pytest.raises(ValueError, match="draws 2D rollouts"):
        draw2d.draw_frame(three_d)


def test_a_sample_out_of_range_is_named(rollout):
    with pytest.raises(IndexError, match="out of range"):
        draw2d.draw_frame(rollout, index=10_000, ax=new_axes())
