"""The callbacks behind the sliders of notebooks 01 and 02, and the pictures of a hand-built pymunk space.

Each ``draw_...`` function takes the sliders' values as keyword arguments and returns a matplotlib
``Figure``; ``quadlib.course.widgets.explore`` redraws it when a slider moves (or shows it once, with
the defaults, where widgets cannot run). Each keeps a draw well under two seconds: the rollouts are
short (``WALK_STEPS`` of control) and recorded every few steps.

- ``draw_sinusoid``: one joint's target, offset + max_angle * sin(frequency * t + phase) (01).
- ``draw_phase_walk``: four leg phases -> a textbook gait (``walking_template``) in the 2D world:
  its phase clock and a filmstrip (01).
- ``draw_force_frequency``: a gait with another force and frequency in the 2D world: its distance,
  the torso's path and a filmstrip (02).
- ``draw_space``: every shape of a pymunk space, for the leg students build in 02.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

from quadlib.gait import LEGS, Gait, as_gait, load_gait
from quadlib.viz.draw2d import capsule_outline, draw_ground, filmstrip, place
from quadlib.viz.gait_plots import plot_phase_clock
from quadlib.worlds.episode import EPISODE_STEPS, SETTLE_STEPS
from quadlib.worlds.world2d import World2D

WALK_STEPS = 720  # control steps of a slider's rollout: 3 s at 240 steps/s
TEMPLATE_FREQUENCY = 0.06  # rad/step (2.3 Hz): the textbook gaits' common frequency
TEMPLATE_FORCE = 4.0  # N*m, the Boogie's force: torque to spare for 25 deg swings
TEMPLATE_AMPLITUDE = 25.0  # deg, every joint: the paper's largest max_angle
TEMPLATE_KNEE_OFFSET = -20.0  # deg: knees bent so that the feet push back (forward walking in 2D)


def walking_template(phases, name: str | None = None, frequency: float = TEMPLATE_FREQUENCY,
                     force: float = TEMPLATE_FORCE) -> Gait:
    """A textbook gait from 8 joint phases (deg, gene order) or 4 leg phases (LH, LF, RH, RF; knee = hip).

    Every joint swings 25 deg about 0 (hips) or -20 deg (knees), at ``frequency`` rad/step with
    ``force`` N*m: the same body and sinusoids for every pattern, so only the phases differ.
    """
    phases = np.asarray(phases, dtype=float).reshape(-1)
    if phases.size == len(LEGS):
        phases = np.repeat(phases, 2)
    offsets = [0.0, TEMPLATE_KNEE_OFFSET] * len(LEGS)
    return Gait.from_parts(frequency, force, max_angle=[TEMPLATE_AMPLITUDE] * 8, offset=offsets,
                           phase=phases % 360.0, name=name)


def walk_rollout(gait, steps: int = WALK_STEPS, world: World2D | None = None, sample_every: int = 4):
    """A short 2D rollout of ``gait``: the settle phase, then ``steps`` steps of control."""
    world = World2D() if world is None else world
    return world.rollout(gait, steps=world.settle_steps + int(steps), sample_every=sample_every)


def walk_picture(rollout, ax, count: int = 7):
    """A filmstrip of a rollout's control phase, titled with its distance; returns the distance (m)."""
    filmstrip(rollout, count=count, start=rollout.settle_steps, stop=int(rollout.step_index[-1]), ax=ax)
    x = float(rollout.final_position[0] - rollout.base_position[0, 0])
    seconds = (rollout.step_index[-1] - rollout.settle_steps) * rollout.dt
    fell = ", ended upside down" if rollout.fell else ""
    ax.set_title(f"{rollout.gait.name or 'gait'}: {x:+.2f} m in {seconds:.3g} s{fell}")
    return x


def draw_sinusoid(max_angle: float = 20.0, offset: float = 0.0, phase: float = 0.0,
                  frequency: float = 0.12) -> Figure:
    """One joint's target (deg) over two cycles, against the plain sine (max_angle 20, offset 0, phase 0).

    ``max_angle``, ``offset``, ``phase`` in degrees, ``frequency`` in rad/step; the x axis counts
    simulation steps. The dotted line is the offset, the marker the first peak.
    """
    period = 2 * math.pi / frequency
    t = np.linspace(0.0, 2 * period, 400)
    target = offset + max_angle * np.sin(frequency * t + math.radians(phase))
    fig = Figure(figsize=(7.5, 3.2), layout="constrained")
    ax = fig.add_subplot()
    ax.plot(t, 20.0 * np.sin(frequency * t), color="grey", linestyle="--", label="max_angle 20, offset 0, phase 0")
    ax.plot(t, target, color="C1", linewidth=2, label="your joint")
    ax.axhline(offset, color="C1", linestyle=":", linewidth=1)
    peak = ((math.pi / 2 - math.radians(phase)) % (2 * math.pi)) / frequency
    ax.plot([peak], [offset + max_angle], "o", color="C1")
    ax.set(xlabel="simulation steps since control started", ylabel="target (deg)", ylim=(-60, 60),
           title=f"offset {offset:g} + {max_angle:g} sin({frequency:g} t + {phase:g} deg): "
                 f"period {period:.0f} steps, first peak at step {peak:.0f}")
    ax.legend(loc="lower right", fontsize="small")
    return fig


def draw_phase_walk(LH: float = 0.0, LF: float = 180.0, RH: float = 180.0, RF: float = 0.0,
                    steps: int = WALK_STEPS) -> Figure:
    """Four leg phases (deg) -> the textbook gait in 2D: its phase clock and a filmstrip of ``steps`` steps."""
    gait = walking_template([LH, LF, RH, RF], name=f"phases LH {LH:g}, LF {LF:g}, RH {RH:g}, RF {RF:g}")
    fig = Figure(figsize=(11, 3.2))
    grid = fig.add_gridspec(1, 4)
    clock = fig.add_subplot(grid[0, 0], projection="polar")
    plot_phase_clock(gait, ax=clock)
    clock.set_title("the legs' phases (deg)", fontsize="medium")
    walk_picture(walk_rollout(gait, steps), fig.add_subplot(grid[0, 1:]))
    return fig


def draw_force_frequency(force: float = 4.0, frequency: float = 0.12, gait="trot",
                         steps: int = EPISODE_STEPS - SETTLE_STEPS) -> Figure:
    """``gait`` (a name or a Gait) with another force (N*m) and frequency (rad/step) in 2D.

    ``steps`` steps of control: by default the paper's whole run, as in notebook 02's force x frequency map.

    Left: the torso's x over time; right: a filmstrip, titled with the distance.
    """
    base = load_gait(gait) if isinstance(gait, str) else as_gait(gait)
    changed = base.with_gene("force", force).with_gene("frequency", frequency)
    changed = Gait(changed.genes, name=f"{base.name or 'gait'} at {force:g} N*m, {frequency:g} rad/step")
    rollout = walk_rollout(changed, steps)
    fig = Figure(figsize=(11, 3.2))
    grid = fig.add_gridspec(1, 3)
    path = fig.add_subplot(grid[0, 0])
    path.plot(rollout.time, rollout.base_position[:, 0])
    path.set(xlabel="time (s)", ylabel="torso x (m)", title="the torso's path")
    walk_picture(rollout, fig.add_subplot(grid[0, 1:]))
    return fig


def draw_space(space, ax, alpha: float = 1.0, color: str = "#6baed6", ground_from: tuple = (-0.5, 0.5)):
    """Draw every shape of a pymunk ``space`` on ``ax``: segments as capsules, polygons as they are.

    Static segments (the ground) are drawn as the ground line from ``ground_from`` (x_min, x_max, m).
    """
    import pymunk

    for shape in space.shapes:
        body = shape.body
        if body.body_type == pymunk.Body.STATIC:
            draw_ground(ax, *ground_from)
            continue
        pose = (body.position.x, body.position.y, body.angle)
        if isinstance(shape, pymunk.Segment):
            outline = capsule_outline(tuple(shape.a), tuple(shape.b), shape.radius)
        elif isinstance(shape, pymunk.Poly):
            outline = np.array([tuple(v) for v in shape.get_vertices()])
        else:  # a circle: its outline as a capsule of no length
            outline = capsule_outline(tuple(shape.offset), tuple(shape.offset), shape.radius)
        ax.add_patch(Polygon(place(outline, pose), closed=True, facecolor=color, edgecolor="black",
                             linewidth=0.6, alpha=alpha))
    ax.set_aspect("equal")
    return ax


__all__ = ["WALK_STEPS", "draw_force_frequency", "draw_phase_walk", "draw_sinusoid", "draw_space",
           "walk_picture", "walk_rollout", "walking_template"]
