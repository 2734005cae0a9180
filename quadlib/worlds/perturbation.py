"""A perturbed world: some body fields times factors, and the ground's friction.

``Perturbation(factors={"torso_mass": 1.2}, ground_friction=0.4)`` is the paper's
world with a torso 20 % heavier on a ground of friction 0.4. ``factors`` multiply
``Morphology`` fields (``Morphology.scaled``); ``ground_friction`` is the plane's
lateral friction itself, pybullet's default ``PLANE_FRICTION`` (0.5) unless given.
``Physics(ground_friction=0.5)`` gives the same bits as leaving pybullet's default.

Two experiments draw them: ``quadlib.course.experiments.sensitivity`` (tiny
relative changes, ``from_factors``: a ``"ground_friction"`` factor multiplies the
plane's 0.5) and ``quadlib.course.experiments.beyond.robust`` (friction and mass
factors drawn in ranges).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Mapping

from quadlib.errors import ConfigError
from quadlib.worlds.episode import PLANE_FRICTION

# the names of saved robust-gait results (data/results/beyond_robust.json) -> Morphology fields
_LEGACY_SCALES = {"torso_mass_scale": "torso_mass", "prox_mass_scale": "prox_mass", "dist_mass_scale": "dist_mass"}


def _morphology_fields() -> set:
    from dataclasses import fields
    from quadlib.body.morphology import Morphology
    return {f.name for f in fields(Morphology)}


@dataclass(frozen=True)
class Perturbation:
    """One perturbed world (see the module docstring). Hashable: worlds are cached by it."""

    factors: tuple = field(default=())  # sorted (Morphology field, factor) pairs; a dict is accepted
    ground_friction: float = PLANE_FRICTION

    def __post_init__(self):
        factors = dict(self.factors)
        unknown = sorted(set(factors) - _morphology_fields())
        if unknown:
            raise ConfigError(f"unknown body field(s) {unknown} in a perturbation's factors")
        object.__setattr__(self, "factors", tuple(sorted((k, float(v)) for k, v in factors.items())))
        if not float(self.ground_friction) >= 0:
            raise ConfigError(f"a perturbation's ground_friction must be >= 0, got {self.ground_friction!r}")
        object.__setattr__(self, "ground_friction", float(self.ground_friction))

    @classmethod
    def from_factors(cls, factors: Mapping) -> "Perturbation":
        """Relative changes only: body fields and ``"ground_friction"`` as factors on the paper's world."""
        body = {k: v for k, v in factors.items() if k != "ground_friction"}
        return cls(body, PLANE_FRICTION * float(factors.get("ground_friction", 1.0)))

    def factor(self, name: str) -> float:
        """The factor on one body field (1.0 when it is not perturbed)."""
        return dict(self.factors).get(name, 1.0)

    def morphology(self, base=None):
        """The perturbed body (from ``base``, the paper's by default)."""
        if base is None:
            from quadlib.body.morphology import PAPER_BODY
            base = PAPER_BODY
        return base.scaled(**dict(self.factors)) if self.factors else base

    def physics(self, base=None):
        """The perturbed engine settings (from ``base``, the paper's by default): this ground friction."""
        if base is None:
            from quadlib.worlds.world3d import PAPER_PHYSICS
            base = PAPER_PHYSICS
        return replace(base, ground_friction=self.ground_friction)

    def apply(self, morphology=None, physics=None):
        """The perturbed (morphology, physics)."""
        return self.morphology(morphology), self.physics(physics)

    def to_dict(self) -> dict:
        return {"factors": dict(self.factors), "ground_friction": self.ground_friction}

    @classmethod
    def from_dict(cls, data: Mapping) -> "Perturbation":
        """From ``to_dict``, or from the older robust-gait form (``ground_friction``, ``torso_mass_scale``, ...)."""
        if "factors" in data:
            return cls(data["factors"], data.get("ground_friction", PLANE_FRICTION))
        unknown = sorted(set(data) - set(_LEGACY_SCALES) - {"ground_friction"})
        if unknown:
            raise ConfigError(f"unknown perturbation field(s) {unknown}")
        factors = {_LEGACY_SCALES[k]: v for k, v in data.items() if k in _LEGACY_SCALES}
        return cls(factors, data.get("ground_friction", PLANE_FRICTION))

    def __str__(self) -> str:
        parts = [f"friction {self.ground_friction:.4g}"]
        parts += [f"{name} x{factor:.4g}" for name, factor in self.factors]
        return ", ".join(parts)


NOMINAL = Perturbation()  # the paper's world (the plane's friction set explicitly to its default)

__all__ = ["NOMINAL", "PLANE_FRICTION", "Perturbation"]
