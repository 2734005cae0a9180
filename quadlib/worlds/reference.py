"""Does this installation reproduce the paper's runs? The four gaits against the original's final positions.

The original simulator's own final positions (``data/reference_positions.json``) were measured on
the reference build: pybullet 3.2.7's PyPI wheel (manylinux x86-64). quadlib's 3D world ends at
exactly those floats there. A pybullet compiled otherwise (another compiler, ``-march=native``,
fused multiply-add: an Apple M-series, conda-forge's builds, a source build with other flags) may
round some floats differently; the gaits are chaotic, so after 2500 steps the paths part by
centimetres to metres. Then this machine's numbers are right for this machine and are what every
check must compare against (docs/platforms.md).

- ``compare_with_original(final_positions)``: per gait, the reference and this run's (x, y, z), m,
  and the |x| - |y| fitness of each (``GaitDifference``); equal floats or not.
- ``reproduces_the_original()``: runs the four gaits once (cached per process), True if all four
  end at the reference's floats.
- ``pybullet_build()``: the installed pybullet's version and wheel tag, for the verdict's "why".
- ``is_the_reference_wheel()``: pybullet 3.2.7 from PyPI's manylinux x86-64 wheel.
- ``the_verdict(differences)``: what ``quadlib reproduce`` prints after its table.
- ``expects_the_original()``: where the original's floats must come out (the tests of the reference
  build's own numbers run only there): the reference wheel itself, where a difference is a bug, or
  any build that reproduces them.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import metadata

from quadlib.gait import PAPER_GAITS
from quadlib.worlds.episode import EPISODE_STEPS
from quadlib.worlds.world3d import World3D, original_final_positions

WHY = ("the 3D gaits are chaotic: a pybullet compiled by another compiler, with other flags or for another "
       "CPU (fused multiply-add, -march=native) rounds some floats differently, and over {steps} steps the "
       "paths part. This machine's numbers are right for this machine: the course's checks compute theirs "
       "here (docs/platforms.md)")


@dataclass(frozen=True)
class GaitDifference:
    """One paper gait: the original's final (x, y, z), m, beside this run's, and |x| - |y| of each, m."""

    name: str
    original: tuple[float, float, float]
    here: tuple[float, float, float]

    @property
    def equal(self) -> bool:
        """Equal floats in all three coordinates (bit for bit)."""
        return self.original == self.here

    @property
    def distance(self) -> float:
        """How far apart the two final positions are in the ground plane, m."""
        return ((self.original[0] - self.here[0]) ** 2 + (self.original[1] - self.here[1]) ** 2) ** 0.5

    @staticmethod
    def fitness(position) -> float:
        """|x| - |y| of a final position, m (the paper's fitness)."""
        return abs(position[0]) - abs(position[1])

    def line(self) -> str:
        """'trot: x -9.273 -> -9.401, y ..., |x|-|y| 9.058 -> 9.433 (+0.375), 0.41 m apart'."""
        (x0, y0, _), (x1, y1, _) = self.original, self.here
        f0, f1 = self.fitness(self.original), self.fitness(self.here)
        return (f"{self.name}: x {x0:.3f} -> {x1:.3f}, y {y0:.3f} -> {y1:.3f}, |x|-|y| {f0:.3f} -> {f1:.3f} "
                f"({f1 - f0:+.3f}), {self.distance:.3g} m apart")


def compare_with_original(final_positions: dict) -> list[GaitDifference]:
    """Each gait of ``final_positions`` (name -> (x, y, z), m, after 2500 steps) beside the original's."""
    original = original_final_positions()
    return [GaitDifference(name, tuple(float(v) for v in original[name]),
                           tuple(float(v) for v in position))
            for name, position in final_positions.items()]


@lru_cache(maxsize=1)
def reproduces_the_original() -> bool:
    """True if the four paper gaits end here at the original's floats (runs them once, a few seconds)."""
    with World3D() as world:
        here = {name: world.final_position(name, EPISODE_STEPS) for name in PAPER_GAITS}
    return all(d.equal for d in compare_with_original(here))


def pybullet_build() -> str:
    """'pybullet 3.2.7, wheel cp313-cp313-linux_x86_64': the installed version and its wheel tag."""
    try:
        dist = metadata.distribution("pybullet")
    except metadata.PackageNotFoundError:
        return "pybullet (no package metadata)"
    wheel = dist.read_text("WHEEL") or ""
    tags = [line.split(":", 1)[1].strip() for line in wheel.splitlines() if line.startswith("Tag:")]
    return f"pybullet {dist.version}" + (f", wheel {tags[0]}" if tags else "")


def is_the_reference_wheel() -> bool:
    """pybullet 3.2.7 from PyPI's manylinux x86-64 wheel, the build the original's positions were measured on."""
    build = pybullet_build()
    return build.startswith("pybullet 3.2.7, wheel ") and "manylinux" in build and build.endswith("x86_64")


def expects_the_original() -> bool:
    """True where the original's floats must come out: the reference wheel, or any build that reproduces them."""
    return is_the_reference_wheel() or reproduces_the_original()


def the_verdict(differences: list[GaitDifference], steps: int = EPISODE_STEPS) -> str:
    """The lines ``quadlib reproduce`` prints after its table: bit for bit, or which gaits differ, by how much, why."""
    differ = [d for d in differences if not d.equal]
    if not differ:
        return (f"all {len(differences)} final positions equal the original simulator's own, bit for bit "
                f"(data/reference_positions.json; {pybullet_build()})")
    here = (f"here the reference wheel itself ({pybullet_build()}): so something else changed the floats, another "
            "libm or CPU, or a change to quadlib's physics, URDF or target arithmetic" if is_the_reference_wheel()
            else f"here {pybullet_build()}, the reference is PyPI's manylinux x86-64 wheel")
    lines = [f"DIFFERENT from the original simulator's final positions: {len(differ)} of {len(differences)} gaits "
             f"(data/reference_positions.json; {here}):"]
    lines += ["  " + d.line() for d in differ]
    lines.append("this installation does not reproduce the paper's runs bit for bit. Why: " + WHY.format(steps=steps))
    return "\n".join(lines)


__all__ = ["GaitDifference", "compare_with_original", "expects_the_original", "is_the_reference_wheel", "pybullet_build",
           "reproduces_the_original", "the_verdict"]
