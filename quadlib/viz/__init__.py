"""Every picture: ``render`` (3D frames as GIFs, trajectories), ``draw2d`` (the 2D walker),
``gait_plots`` (sinusoids, phase clocks), ``analysis_plots`` (footfalls, couplings),
``evolution_plots`` (fitness curves, selection), ``anatomy`` (the body's quirks drawn).

Pictures depend on the library; nothing in the library depends on them.
"""
