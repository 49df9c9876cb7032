"""Offscreen rendering of named cameras, tuned for CPU (software GL): no shadows, no reflections, no MSAA.

One :class:`CameraRenderer` per image size holds one GL context; rendering two 224×224 cameras is two
``update_scene`` + ``render`` calls on it.  Headless on Linux through EGL (``orca.sim`` sets ``MUJOCO_GL=egl``
unless the user chose a backend).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from orca.errors import OrcaError


def camera_names(model: Any) -> list[str]:
    return [model.camera(i).name for i in range(model.ncam)]


class CameraRenderer:
    """Renders ``model``'s named cameras at ``width`` × ``height`` into RGB uint8 arrays."""

    def __init__(self, model: Any, width: int = 224, height: int = 224) -> None:
        from orca.sim._gl import ensure_gl_backend

        ensure_gl_backend()
        import mujoco

        buf_w, buf_h = int(model.vis.global_.offwidth), int(model.vis.global_.offheight)
        if width > buf_w or height > buf_h:
            raise OrcaError(
                f"a {width}x{height} image is larger than the scene's offscreen buffer {buf_w}x{buf_h}: "
                "ask for a smaller image or raise <visual><global offwidth/offheight> in the scene"
            )
        self._mj = mujoco
        self.model = model
        self.width, self.height = int(width), int(height)
        try:
            self._renderer = mujoco.Renderer(model, self.height, self.width)
        except Exception as e:  # noqa: BLE001 - no GL at all: one line that names the fix
            raise OrcaError(
                f"cannot open an OpenGL context for offscreen rendering ({type(e).__name__}: {e}); on a headless "
                "Linux machine install libegl1 + libgl1-mesa-dri (or libosmesa6 and set MUJOCO_GL=osmesa)"
            ) from None
        self._cameras = {name: i for i, name in enumerate(camera_names(model))}
        self._flags = (mujoco.mjtRndFlag.mjRND_SHADOW, mujoco.mjtRndFlag.mjRND_REFLECTION)

    def camera_id(self, camera: str | int) -> int:
        if isinstance(camera, int):
            return camera
        if camera not in self._cameras:
            raise OrcaError(f"no camera '{camera}' in this scene: cameras are {', '.join(self._cameras) or '(none)'}")
        return self._cameras[camera]

    def render(self, data: Any, camera: str | int | Any = "top") -> np.ndarray:
        """An (H, W, 3) uint8 image from ``camera`` (a name, an id, or an ``mjvCamera``)."""
        cam = camera if not isinstance(camera, (str, int)) else self.camera_id(camera)
        r = self._renderer
        r.update_scene(data, camera=cam)
        flags = r.scene.flags
        for f in self._flags:
            flags[f] = 0
        return r.render()

    def render_many(self, data: Any, cameras: list[str] | tuple[str, ...]) -> dict[str, np.ndarray]:
        return {name: self.render(data, name).copy() for name in cameras}

    def close(self) -> None:
        r = getattr(self, "_renderer", None)
        if r is not None:
            r.close()
            self._renderer = None
