"""The quadruped's body: ``morphology`` (dimensions, masses, hip modes, URDF) and ``kinematics``
(where joints, masses and feet are for given joint angles)."""
