"""A headless camera for the 3D world: PyBullet's TinyRenderer, which needs no display and no GPU."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from quadlib.worlds._pybullet import p


@dataclass(frozen=True)
class Camera:
    """A camera that looks at the torso from a fixed direction and follows it.

    ``yaw`` and ``pitch`` in degrees (pybullet's convention: yaw 0 looks along
    +y, -90 along... see ``computeViewMatrixFromYawPitchRoll``), ``distance`` in m.
    """

    width: int = 320
    height: int = 240
    distance: float = 0.9
    yaw: float = 30.0
    pitch: float = -25.0
    fov: float = 60.0  # deg
    follow: bool = True

    def capture(self, client: int, target) -> np.ndarray:
        """One RGB frame (height, width, 3) uint8 looking at ``target`` (torso position)."""
        if not self.follow:
            target = (0.0, 0.0, 0.1)
        view = p.computeViewMatrixFromYawPitchRoll(cameraTargetPosition=[target[0], target[1], 0.1],
                                                   distance=self.distance, yaw=self.yaw, pitch=self.pitch,
                                                   roll=0, upAxisIndex=2, physicsClientId=client)
        proj = p.computeProjectionMatrixFOV(fov=self.fov, aspect=self.width / self.height, nearVal=0.01,
                                            farVal=20.0, physicsClientId=client)
        _, _, rgba, _, _ = p.getCameraImage(self.width, self.height, view, proj, renderer=p.ER_TINY_RENDERER,
                                            physicsClientId=client)
        rgba = np.asarray(rgba, dtype=np.uint8).reshape(self.height, self.width, 4)
        return rgba[:, :, :3].copy()
