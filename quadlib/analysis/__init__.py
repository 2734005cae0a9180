"""Gait analysis of rollouts: footfalls, duty factors, stride frequency, leg coupling, names, cost.

- ``footfalls``: contacts, duty factors, touchdowns (Hildebrand's footfall diagram).
- ``signals``: the leg signals rhythms are read from (foot swing, hip, knee, contact).
- ``frequency``: stride frequency from joints and from contacts vs the commanded one.
- ``phases``: pairwise phase differences and coherence (``coupling``); ``classify`` names the gait.
- ``motion``: speed, heading drift, mechanical work and cost of transport (``locomotion``).
- ``sampling``: the Nyquist guard (4 samples per cycle at least) and the analysed window.
- ``synthetic``: rollouts with known answers. ``report``: ``analyse`` runs everything.

Plots are in ``quadlib.viz.analysis_plots``.
"""

from quadlib.analysis.phases import (LEG_PAIRS, MIN_AMPLITUDE, MIN_COHERENCE, PATTERN_DESCRIPTIONS, PATTERNS,
                       PHASE_TOLERANCE_DEG, Coupling, GaitName, LegRhythm, PairCoupling, classify,
                       classify_rollout, coupling, pattern_errors, wrap_deg)
from quadlib.analysis.footfalls import contact_runs, contact_stride_frequency, duty_factors, rollout_duty_factors, touchdowns
from quadlib.analysis.frequency import StrideFrequency, stride_frequency
from quadlib.analysis.motion import Locomotion, cost_of_transport, locomotion, mechanical_work, torso_angles_deg
from quadlib.analysis.report import PAPER_CLAIMS, GaitAnalysis, analyse, format_summary, paper_claims, paper_comparison
from quadlib.analysis.sampling import (MIN_SAMPLES_PER_CYCLE, TRANSIENT_STEPS, SamplingError, SamplingWarning,
                       recommended_sample_every, require_sampling, samples_per_cycle)
from quadlib.analysis.signals import SIGNALS, leg_signals
from quadlib.analysis.synthetic import TEXTBOOK_PHASES, synthetic_rollout

__all__ = [name for name in dir() if not name.startswith("_")]
