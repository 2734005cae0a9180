"""Everything at once: ``analyse(rollout)``, and the paper's names beside the classifier's.

The paper names its gaits Boogie, Pacing, Trot and Speed Boat. ``PAPER_CLAIMS``
reads each name (and the paper's description of it) as the textbook pattern it
implies, so that the classifier's verdict can be set beside it. The two may
disagree: the genetic algorithm was asked for distance, not for a textbook gait.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from quadlib.gait import LEGS
from quadlib.analysis.phases import PHASE_TOLERANCE_DEG, Coupling, GaitName, classify, coupling
from quadlib.analysis.footfalls import rollout_duty_factors
from quadlib.analysis.frequency import StrideFrequency, stride_frequency
from quadlib.analysis.motion import GRAVITY, Locomotion, locomotion, torso_angles_deg
from quadlib.analysis.sampling import TRANSIENT_STEPS

# gait -> (the paper's title, the pattern its name and description imply, the paper's words)
PAPER_CLAIMS = {
    "boogie": ("Boogie", "pronk", "symmetric motion across all four legs"),
    "pacing": ("Pacing", "pace", "the front and hind legs move at about the same time"),
    "trot": ("Trot", "trot", "the hind legs move forward while the front legs are moving back"),
    "speed_boat": ("Speed Boat", None, "an extra gait: the best distance"),
}


@dataclass(frozen=True)
class GaitAnalysis:
    """What a rollout's gait is, measured: its rhythm, its name, its motion and its cost."""

    gait: str
    duty_factors: dict  # leg -> fraction of the analysed time on the ground
    frequency: StrideFrequency
    coupling: Coupling
    name: GaitName
    motion: Locomotion

    def summary(self) -> dict:
        """One flat row for tables: the name, the key numbers."""
        m = self.motion
        return {"gait": self.gait, "name": self.name.name, "nearest": self.name.nearest,
                "worst_error_deg": self.name.worst_error_deg[self.name.nearest],
                "commanded_hz": self.frequency.commanded_hz, "joints_hz": self.frequency.joints_hz,
                "contacts_hz": self.frequency.contacts_hz,
                **{f"duty_{leg}": self.duty_factors[leg] for leg in LEGS},
                "dx": m.dx, "dy": m.dy, "speed": m.speed, "backwards": m.backwards,
                "yaw_change_deg": m.yaw_change_deg, "cost_of_transport": m.cost_of_transport}


def analyse(rollout, signal: str = "foot", transient_steps: int = TRANSIENT_STEPS,
            gravity: float = GRAVITY) -> GaitAnalysis:
    """Duty factors, stride frequency, coupling, name, speed and cost of transport of one rollout.

    Needs at least 4 samples per commanded cycle (``SamplingError`` otherwise):
    record fast gaits with a small ``sample_every`` (1 or 2 for the Speed Boat).
    """
    cp = coupling(rollout, signal, transient_steps=transient_steps)
    return GaitAnalysis(gait=rollout.gait.name or "gait",
                        duty_factors=rollout_duty_factors(rollout, transient_steps),
                        frequency=stride_frequency(rollout, transient_steps), coupling=cp, name=classify(cp),
                        motion=locomotion(rollout, gravity))


def paper_comparison(analyses: dict) -> list[dict]:
    """Rows: the paper's name, the pattern it implies, the classifier's name, whether they agree."""
    rows = []
    for key, a in analyses.items():
        title, implied, words = PAPER_CLAIMS.get(key, (key, None, ""))
        rows.append({"gait": key, "paper_name": title, "paper_says": words, "implied_pattern": implied or "-",
                     "classifier": a.name.name, "nearest": a.name.nearest,
                     "agree": None if implied is None else implied == a.name.name,
                     "why": "; ".join(a.name.reasons)})
    return rows


def format_summary(analyses: dict) -> str:
    """A text table of several analyses: name, frequencies, duty factors, motion, cost of transport."""
    header = (f"{'gait':11}{'class':>7}{'cmd Hz':>8}{'jnt Hz':>8}{'cnt Hz':>8}  {'duty LH LF RH RF':17}"
              f"{'dx (m)':>8}{'dy (m)':>8}{'m/s':>6}{'yaw':>6}{'CoT':>7}")
    lines = [header, "-" * len(header)]
    for key, a in analyses.items():
        f, m = a.frequency, a.motion
        duty = " ".join(f"{a.duty_factors[leg]:.2f}"[1:] if a.duty_factors[leg] < 1 else "1.0"
                        for leg in LEGS)
        lines.append(f"{key:11}{a.name.name:>7}{f.commanded_hz:8.2f}{f.joints_hz:8.2f}{f.contacts_hz:8.2f}  "
                     f"{duty:17}{m.dx:8.2f}{m.dy:8.2f}{m.speed:6.2f}{m.yaw_change_deg:6.0f}{m.cost_of_transport:7.2f}")
    return "\n".join(lines)


BOOGIE_MAX_TRAVEL = 0.1  # m: "rocks in place" means ending within this of the start (our choice)
BOOGIE_MIN_PITCH = 10.0  # deg of torso pitch range: "visibly rocks" (our choice)


def paper_claims(analyses: dict, rollouts: dict) -> list[dict]:
    """The paper's claims about its gaits (docs/paper.md, "The four gaits and what the paper claims"), each with ``holds`` and the measured evidence.

    ``analyses`` and ``rollouts`` are keyed by gait name (boogie, pacing, trot,
    speed_boat); a claim whose gait is missing is left out. Thresholds: the Boogie
    ends within 0.1 m and pitches through more than 10 deg; "together" means both
    lateral pairs within the classifier's 45 deg of 0, "in opposition" within 45
    deg of 180.
    """
    rows = []

    def lateral(name):
        cp = analyses[name].coupling
        return [cp.pair(a, b).phase_diff_deg for a, b in (("LH", "LF"), ("RH", "RF"))]

    if "boogie" in analyses:
        m, pitch = analyses["boogie"].motion, torso_angles_deg(rollouts["boogie"])[:, 1]
        rows.append({"claim": "Boogie rocks in place",
                     "holds": bool(m.distance < BOOGIE_MAX_TRAVEL and np.ptp(pitch) > BOOGIE_MIN_PITCH),
                     "evidence": f"ends {m.distance:.3f} m from the start; the torso pitches through "
                                 f"{np.ptp(pitch):.0f} deg"})
    if "pacing" in analyses:
        left, right = lateral("pacing")
        rows.append({"claim": "Pacing: front and hind legs move at about the same time",
                     "holds": bool(max(abs(left), abs(right)) <= PHASE_TOLERANCE_DEG),
                     "evidence": f"LH-LF {left:.0f} deg, RH-RF {right:.0f} deg apart"})
    if "trot" in analyses:
        left, right = lateral("trot")
        rows.append({"claim": "Trot: the hind legs move forward while the front legs move back",
                     "holds": bool(min(abs(left), abs(right)) >= 180 - PHASE_TOLERANCE_DEG),
                     "evidence": f"LH-LF {left:.0f} deg, RH-RF {right:.0f} deg apart"})
    if "speed_boat" in analyses and len(analyses) > 1:
        distance = {name: a.motion.distance for name, a in analyses.items()}
        rows.append({"claim": "Speed Boat goes farthest",
                     "holds": max(distance, key=distance.get) == "speed_boat",
                     "evidence": ", ".join(f"{name} {d:.2f} m" for name, d in distance.items())})
    return rows
