"""Pick a generation of a saved run, replay its best gait: the callback behind notebook 06's slider.

A saved run (``EvolutionResult``) keeps the best genome of every generation in its
history (``history[g]["best_genome"]``), so any generation's champion can be replayed in
the run's own world (``result.config["world"]``: its steps and body) and drawn:

- left, the run's best and mean fitness per generation, the chosen generation marked, and
  the reference gait's score (e.g. the paper's Trot) as a horizontal line;
- right, the top view of the chosen champion's torso path beside the reference's.

``GenerationReplay(result, reference=trot)`` is a callable, ``replay(generation) -> Figure``,
for ``quadlib.course.widgets.explore``; ``RunReplays({label: result}, ...)`` is the same over
several runs of one world, ``replays(run, generation)``, for a run Choice beside the slider. It keeps one world for all its draws, records a
sample every ``sample_every`` steps (10: 0.04 s, plenty for a path) and caches each
champion's rollout by its genome: consecutive generations often share their best (the
elites carry it over), and moving the slider back costs nothing. One draw of a new
champion is one 2500-step rollout, under a second and a half on one core; rollouts already
made in the run's world can be handed over (``known=``) and are drawn without a replay.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from quadlib.errors import ResultError
from quadlib.gait import Gait, as_gait
from quadlib.io import floats_from_json
from quadlib.worlds.spec import WorldSpec
from quadlib.viz.evolution_plots import GA_COLOR, plot_history

REFERENCE_COLOR = "black"
FITNESS_LABELS = {"abs_x_minus_abs_y": "|x| - |y|", "x_minus_abs_y": "x - |y|", "euclidean": "distance"}


class GenerationReplay:
    """``replay(generation) -> Figure``: a saved run's best gait of ``generation``, replayed and drawn.

    result: an ``EvolutionResult`` (``quadlib.evolution.load_result``) whose history rows hold
    ``best_genome``. reference: a ``Gait`` (or gait name, or genome) drawn beside every champion
    and scored as a line on the history, or None. sample_every: steps between recorded samples.
    known: rollouts already made in the run's world (its steps; e.g. the last champion's and the
    reference's, replayed for something else): drawn instead of replayed. world: the world to
    replay in (anything with ``rollout(gait, steps, sample_every)``); default: built from the
    run's spec on the first replay, freed by ``close()``. label: the run's name in the titles.
    """

    def __init__(self, result, reference=None, reference_label: str | None = None, sample_every: int = 10,
                 known=(), world=None, label: str = "the run"):
        self.result, self.label = result, label
        self.history = list(result.history)
        if not self.history or any("best_genome" not in row for row in self.history):
            raise ResultError("the run's history has no best_genome per generation: nothing to replay")
        self.spec = WorldSpec.from_dict(result.config["world"])
        self.sample_every = int(sample_every)
        self.reference = None if reference is None else as_gait(reference)
        self.reference_label = reference_label or (self.reference.name if self.reference is not None else None)
        self._world, self._own_world = world, world is None
        self._rollouts: dict[bytes, object] = {}
        for rollout in known:
            self.remember(rollout)

    @property
    def generations(self) -> list[int]:
        """The generations the run saved, in order."""
        return [int(row["generation"]) for row in self.history]

    def row(self, generation: int) -> dict:
        """The history row of ``generation`` (ResultError naming the run's range if it has none)."""
        for row in self.history:
            if int(row["generation"]) == int(generation):
                return row
        first, last = self.generations[0], self.generations[-1]
        raise ResultError(f"generation {generation} is not in the run: it saved generations {first} to {last}")

    def champion(self, generation: int) -> Gait:
        """The best gait of ``generation``, named after it."""
        return Gait(self.row(generation)["best_genome"], name=f"best of generation {int(generation)}")

    @staticmethod
    def _key(gait) -> bytes:
        return np.asarray(as_gait(gait).genes, dtype=float).tobytes()

    def remember(self, rollout) -> None:
        """Keep ``rollout`` (made elsewhere) as its gait's replay; ResultError if it ran another world or length."""
        if rollout.world != self.spec.world or rollout.steps != self.spec.steps:
            raise ResultError(f"a {rollout.world} rollout of {rollout.steps} steps cannot stand for a replay in the "
                              f"run's world ({self.spec.world}, {self.spec.steps} steps)")
        self._rollouts[self._key(rollout.gait)] = rollout

    def rollout(self, gait):
        """``gait`` run in the run's world (cached by genome)."""
        gait = as_gait(gait)
        key = self._key(gait)
        if key not in self._rollouts:
            if self._world is None:
                self._world = self.spec.build()
            self._rollouts[key] = self._world.rollout(gait, steps=self.spec.steps, sample_every=self.sample_every)
        return self._rollouts[key]

    def score(self, rollout) -> float:
        """The run's fitness of a rollout (the spec's fitness of its final position)."""
        return self.spec.score(rollout.final_position)

    def __call__(self, generation: int = -1):
        if int(generation) < 0:
            generation = self.generations[int(generation)]
        run = self.rollout(self.champion(generation))
        reference = None if self.reference is None else self.rollout(self.reference)
        fig, (ax_history, ax_top) = plt.subplots(1, 2, figsize=(11, 3.8), layout="constrained",
                                                 gridspec_kw={"width_ratios": [1.1, 1]})
        self._draw_history(ax_history, generation, reference)
        self._draw_paths(ax_top, generation, run, reference)
        return fig

    def _draw_history(self, ax, generation: int, reference) -> None:
        line = None if reference is None else self.score(reference)
        plot_history(self.history, reference=line, reference_label=self.reference_label or "reference", ax=ax,
                     ylabel=f"{FITNESS_LABELS.get(self.spec.fitness, self.spec.fitness)} (m)")
        best = floats_from_json([self.row(generation)["best_fitness"]])[0]
        ax.plot([generation], [best], "o", color=GA_COLOR, markersize=9, markeredgecolor="black",
                label=f"generation {generation}: {best:.2f}")
        ax.axvline(generation, color=GA_COLOR, alpha=0.4)
        ax.legend(loc="lower right", fontsize="small")
        ax.set_title(f"{self.label}, {len(self.history)} generations")

    def _draw_paths(self, ax, generation: int, run, reference) -> None:
        paths = [(run, f"best of generation {generation}: {self.score(run):.2f} m", GA_COLOR)]
        if reference is not None:
            paths.append((reference, f"{self.reference_label}: {self.score(reference):.2f} m", REFERENCE_COLOR))
        for rollout, label, color in paths:
            x, y = rollout.base_position[:, 0], rollout.base_position[:, 1]
            ax.plot(x, y, color=color, label=label)
            ax.plot(x[-1], y[-1], "o", color=color)
        ax.plot(0, 0, "k+", markersize=12)
        ax.set(title="top view of the torso's path", xlabel="x (m)", ylabel="y (m)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize="small")

    def close(self) -> None:
        """Free the world this object built (the figures drawn stay valid; a world handed in stays open)."""
        if self._own_world and self._world is not None and hasattr(self._world, "close"):
            self._world.close()
            self._world = None


class RunReplays:
    """``replays(run, generation) -> Figure``: several saved runs by label, for a run Choice beside the slider.

    results: {label: EvolutionResult}. The other arguments are ``GenerationReplay``'s, shared:
    one world (built on the first replay unless handed in) and the same ``known`` rollouts.
    """

    def __init__(self, results: dict, reference=None, reference_label: str | None = None, sample_every: int = 10,
                 known=(), world=None):
        if not results:
            raise ResultError("no saved run to replay: give at least one {label: result}")
        self._world, self._own_world = (world, False) if world is not None else (None, True)
        known = list(known)
        self.replays = {label: GenerationReplay(result, reference, reference_label, sample_every, known,
                                                world=_Lazy(self), label=label)
                        for label, result in results.items()}
        bodies = {(r.spec.world, r.spec.morphology, r.spec.options) for r in self.replays.values()}
        if len(bodies) > 1:
            raise ResultError(f"the runs were evolved in different worlds or bodies ({len(bodies)} of them): "
                              "replay each with its own GenerationReplay")

    @property
    def labels(self) -> list[str]:
        return list(self.replays)

    @property
    def last_shared_generation(self) -> int:
        """The last generation every run saved (the slider's end)."""
        return min(replay.generations[-1] for replay in self.replays.values())

    def world(self):
        if self._world is None:
            self._world = next(iter(self.replays.values())).spec.build()
        return self._world

    def __call__(self, run: str, generation: int = -1):
        if run not in self.replays:
            raise ResultError(f"no saved run {run!r}; the runs are {', '.join(self.replays)}")
        return self.replays[run](generation)

    def close(self) -> None:
        if self._own_world and self._world is not None and hasattr(self._world, "close"):
            self._world.close()
        self._world = None


class _Lazy:
    """The shared world of a ``RunReplays``, built on the first rollout."""

    def __init__(self, owner: RunReplays):
        self.owner = owner

    def rollout(self, gait, steps, sample_every):
        return self.owner.world().rollout(gait, steps=steps, sample_every=sample_every)
