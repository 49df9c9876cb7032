"""Pipeline values as Rerun archetypes: the hand's links under entity paths that mirror the URDF tree.

Each copy of the hand is three batched archetypes (``hand/<prefix>/box``, ``cylinder``, ``sphere``): sizes and
colours once (static), and for every new joint vector the primitives' centres and orientations from the scene's
link poses.  Three log calls per pose instead of one ``Transform3D`` per joint: Rerun's per-call cost (about
0.3 ms) would otherwise dominate.  ``state`` is the measured hand, ``target`` the commanded one (a
translucent ghost); landmarks under ``human/`` beside them; cameras under ``cameras/<name>`` as JPEG; joint
positions as one multi-series ``Scalars`` per stream (``joints/state``, ``joints/target``) and per-node latency
under ``latency/``.  Used live (``viz=rerun``) and for datasets (``orca view``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from orca.core.joints import JOINT_NAMES
from orca.core.types import HandFrame, Image, Observation, OrcaJointPositions
from orca.viz.scene import HandScene

GHOST = (80, 160, 255, 90)


class RerunHand:
    """Logs one hand scene to a ``rerun.RecordingStream``; stateful only in which frames it has already sent."""

    def __init__(self, rec: Any, scene: HandScene, *, jpeg_quality: int = 85, ghost: bool = True,
                 human_offset: tuple[float, float, float] = (0.15, 0.0, 0.0),
                 neutral: np.ndarray | None = None) -> None:  # fmt: skip
        self.rec = rec
        self.scene = scene
        self.jpeg_quality = jpeg_quality
        self.ghost = ghost
        self.human_offset = human_offset
        self.neutral = np.zeros(len(JOINT_NAMES)) if neutral is None else np.asarray(neutral, dtype=np.float64)
        kinds: dict[str, list[int]] = {}
        for i, v in enumerate(scene.visuals):
            kinds.setdefault(v.kind, []).append(i)
        self._kinds: dict[str, np.ndarray] = {k: np.array(v, dtype=np.intp) for k, v in kinds.items()}
        self._last: dict[str, np.ndarray] = {}
        self._sent_images: dict[str, float] = {}
        self._joint_stream_seen = False
        self.images = 0

    def log_static(self) -> None:
        """Sizes and colours of both copies, series names, the human frame: once, as static data."""
        import rerun as rr

        rec = self.rec
        rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        for prefix in ["state", "target"] if self.ghost else ["state"]:
            for kind, idx in self._kinds.items():
                vs = [self.scene.visuals[i] for i in idx]
                colors = [GHOST if prefix == "target" else tuple(int(255 * c) for c in v.rgba) for v in vs]
                path = f"hand/{prefix}/{kind}"
                if kind == "box":
                    half = [tuple(0.5 * c for c in v.size) for v in vs]  # URDF boxes give full extents
                    rec.log(path, rr.Boxes3D.from_fields(half_sizes=half, colors=colors, fill_mode="solid"),
                            static=True)  # fmt: skip
                elif kind == "cylinder":
                    rec.log(path, rr.Cylinders3D.from_fields(lengths=[v.size[2] for v in vs],
                            radii=[v.size[0] for v in vs], colors=colors, fill_mode="solid"), static=True)  # fmt: skip
                else:
                    rec.log(path, rr.Ellipsoids3D.from_fields(half_sizes=[v.size for v in vs], colors=colors,
                                                              fill_mode="solid"), static=True)  # fmt: skip
            rec.log(f"joints/{prefix}", rr.SeriesLines(names=list(JOINT_NAMES)), static=True)
        rec.log("human", rr.Transform3D(translation=self.human_offset), static=True)

    def joints(self, q: OrcaJointPositions, prefix: str) -> None:
        """The hand posed at ``q``: every primitive's centre and orientation, one log per primitive kind."""
        import rerun as rr
        from scipy.spatial.transform import Rotation

        arr = q.as_array()
        last = self._last.setdefault(prefix, self.neutral.copy())
        missing = np.isnan(arr)  # a partial command: the other joints stay where they were
        arr[missing] = last[missing]
        self._last[prefix] = arr
        if prefix == "state" or self.ghost:
            poses = self.scene.visual_poses(arr)
            quats = Rotation.from_matrix(poses[:, :3, :3]).as_quat()
            for kind, idx in self._kinds.items():
                arch: Any = {"box": rr.Boxes3D, "cylinder": rr.Cylinders3D, "sphere": rr.Ellipsoids3D}[kind]
                self.rec.log(f"hand/{prefix}/{kind}", arch.from_fields(centers=poses[idx, :3, 3],
                             quaternions=quats[idx]))  # fmt: skip
        self.rec.log(f"joints/{prefix}", rr.Scalars(arr))

    def image(self, img: Image) -> None:
        import cv2
        import rerun as rr

        if self._sent_images.get(img.camera) == img.time:
            return
        self._sent_images[img.camera] = img.time
        ok, buf = cv2.imencode(".jpg", np.ascontiguousarray(img.pixels[:, :, ::-1]),
                               [cv2.IMWRITE_JPEG_QUALITY, self.jpeg_quality])  # fmt: skip
        if ok:
            self.rec.log(f"cameras/{img.camera}", rr.EncodedImage(contents=buf.tobytes(), media_type="image/jpeg"))
            self.images += 1

    def landmarks(self, frame: HandFrame) -> None:
        import rerun as rr

        from orca.teleop.mediapipe_hands import HAND_BONES

        p = np.asarray(frame.landmarks, dtype=np.float64)
        self.rec.log("human/landmarks", rr.Points3D(p, radii=0.005, colors=(242, 115, 25)))
        self.rec.log("human/bones", rr.LineStrips3D([[p[a], p[b]] for a, b in HAND_BONES], radii=0.0015,
                                                    colors=(255, 204, 77)))  # fmt: skip

    def value(self, stream: str, value: Any) -> None:
        """Log one new value of a pipeline stream (the caller has set the time)."""
        if isinstance(value, Observation):
            self.joints(value.state, "state")
            if value.action is not None and not self._joint_stream_seen:
                self.joints(value.action, "target")
            for img in value.images.values():
                self.image(img)
        elif isinstance(value, OrcaJointPositions):
            self._joint_stream_seen = True
            self.joints(value, "target")
        elif isinstance(value, HandFrame):
            self.landmarks(value)
        elif isinstance(value, Image):
            self.image(value)

    def latency(self, report: Any) -> None:
        import rerun as rr

        for n in report.nodes:
            self.rec.log(f"latency/{n.name}", rr.Scalars(n.p99_ms))
        self.rec.log("latency/tick_p99", rr.Scalars(report.tick_p99_ms))
