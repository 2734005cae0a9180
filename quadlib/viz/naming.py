"""Notebook 05's slider: how the tolerance of the gait classifier decides the names.

``NamingTolerance(verdicts)`` takes the classifier's verdicts (gait -> ``GaitName``, e.g.
``{name: analysis.name for name, analysis in measured.items()}``) and draws, for a given
``tolerance`` (deg), each gait's worst pair error from each textbook pattern (deg) beside the
tolerance line, and the name the phases alone would get at that tolerance: the nearest pattern
if it is within the tolerance, else "none". Evidence the tolerance cannot change (a leg that
barely moves, a pair that wanders) is said in the title.
"""

from __future__ import annotations

from quadlib.analysis.phases import PATTERNS


def name_at(worst_error_deg: dict, tolerance: float) -> str:
    """The nearest pattern if its worst pair error (deg) is within ``tolerance`` (deg), else "none"."""
    nearest = min(worst_error_deg, key=worst_error_deg.get)
    return nearest if worst_error_deg[nearest] <= tolerance else "none"


def _refused(verdict) -> bool:
    return any("barely moves" in reason or "incoherent" in reason for reason in verdict.reasons)


class NamingTolerance:
    """A ``draw(tolerance)`` callback over fixed verdicts: one bar chart per gait. Returns a Figure."""

    def __init__(self, verdicts: dict):
        self.verdicts = dict(verdicts)

    def names(self, tolerance: float) -> dict:
        """gait -> the name its phases get at ``tolerance`` deg."""
        return {gait: name_at(v.worst_error_deg, tolerance) for gait, v in self.verdicts.items()}

    def __call__(self, tolerance: float = 45.0):
        import matplotlib.pyplot as plt

        patterns = list(PATTERNS)
        fig, axes = plt.subplots(1, len(self.verdicts), figsize=(3.2 * len(self.verdicts), 2.8),
                                 layout="constrained", sharey=True, squeeze=False)
        for ax, (gait, verdict) in zip(axes[0], self.verdicts.items()):
            errors = [verdict.worst_error_deg[p] for p in patterns]
            colours = ["tab:green" if e <= tolerance else "tab:gray" for e in errors]
            ax.bar(patterns, errors, color=colours)
            ax.axhline(tolerance, color="black", linestyle="--", linewidth=1)
            name = name_at(verdict.worst_error_deg, tolerance)
            refused = " (but a leg or pair\nis too weak to name)" if _refused(verdict) else ""
            ax.set_title(f"{gait}: phases say {name}{refused}", fontsize="medium")
            ax.set_ylim(0, 180)
            ax.tick_params(axis="x", labelsize="small")
        axes[0, 0].set_ylabel("worst pair error (deg)")
        return fig
