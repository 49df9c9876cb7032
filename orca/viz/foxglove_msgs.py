"""Pipeline values as Foxglove messages (the SDK's own schemas), shared by the MCAP recorder and the live server.

What a researcher opens Foxglove for, on fixed topics the layout in ``docs/foxglove_layout.json`` points at:

* ``/tf`` (``foxglove.FrameTransforms``): the URDF's joints posed twice, the measured state under ``state/`` and
  the commanded target under ``target/``, both below ``world``; the human landmarks' wrist frame ``human`` beside
  them (``human_offset``);
* ``/hand/model`` (``foxglove.SceneUpdate``): every link's primitives in its frame, the target as a translucent
  ghost; republished every few seconds so that seeking in a file always finds it;
* ``/human/landmarks`` (``foxglove.SceneUpdate``): the 21 landmarks as spheres and the bones as lines;
* ``/camera/<name>`` (``foxglove.CompressedImage``): each camera once, JPEG or PNG;
* ``/joints/state``, ``/joints/target``: JSON objects keyed by joint name (rad), plottable as
  ``/joints/state.index_mcp``;
* ``/log`` (``foxglove.Log``) and ``/pipeline/latency`` (JSON, ms per node).

:class:`FoxgloveScene` is stateful (it knows which stream is the target and which camera frame it already sent)
and returns ``(topic, message)`` pairs; the caller logs them to a file or a server.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from orca.core.joints import JOINT_NAMES
from orca.core.types import HandFrame, Image, Observation, OrcaJointPositions
from orca.viz.scene import Frame, HandScene

TF, MODEL, LANDMARKS, LOG, LATENCY = "/tf", "/hand/model", "/human/landmarks", "/log", "/pipeline/latency"
JOINTS_STATE, JOINTS_TARGET = "/joints/state", "/joints/target"
STATE, TARGET, WORLD, HUMAN = "state/", "target/", "world", "human"

#: JSON Schema of the joint topics: one number per canonical joint, so Foxglove's plot panel lists them by name
JOINTS_SCHEMA = {
    "type": "object",
    "title": "orca.JointValues",
    "description": "Joint positions (rad) by canonical joint name",
    "properties": {"stream": {"type": "string"}, **{j: {"type": "number"} for j in JOINT_NAMES}},
}
LATENCY_SCHEMA = {
    "type": "object",
    "title": "orca.NodeLatency",
    "description": "Per-node step latency (ms) and the loop's figures, once per status period",
    "additionalProperties": {"type": "number"},
}
JSON_SCHEMAS: dict[str, dict[str, Any]] = {
    JOINTS_STATE: JOINTS_SCHEMA,
    JOINTS_TARGET: JOINTS_SCHEMA,
    LATENCY: LATENCY_SCHEMA,
}


def camera_topic(camera: str) -> str:
    return f"/camera/{camera}"


def _ts(ns: int):
    from foxglove.messages import Timestamp

    return Timestamp(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000)


def _pose(m: np.ndarray):
    from foxglove.messages import Pose, Quaternion, Vector3

    from orca.teleop.landmarks import quat_from_matrix

    w, x, y, z = quat_from_matrix(m[:3, :3])
    return Pose(position=Vector3(x=float(m[0, 3]), y=float(m[1, 3]), z=float(m[2, 3])),
                orientation=Quaternion(x=float(x), y=float(y), z=float(z), w=float(w)))  # fmt: skip


def frame_transforms(frames: list[Frame], ns: int):
    from foxglove.messages import FrameTransform, FrameTransforms, Quaternion, Vector3

    ts = _ts(ns)
    return FrameTransforms(transforms=[
        FrameTransform(timestamp=ts, parent_frame_id=f.parent, child_frame_id=f.child,
                       translation=Vector3(x=f.translation[0], y=f.translation[1], z=f.translation[2]),
                       rotation=Quaternion(x=f.rotation[0], y=f.rotation[1], z=f.rotation[2], w=f.rotation[3]))
        for f in frames
    ])  # fmt: skip


def hand_model(scene: HandScene, prefix: str, ns: int, *, tint: tuple[float, float, float] | None = None,
               alpha: float = 1.0):  # fmt: skip
    """One entity per link, in the link's frame (``frame_locked``: it moves with the frame's transforms)."""
    from foxglove.messages import (
        Color,
        CubePrimitive,
        CylinderPrimitive,
        SceneEntity,
        SceneUpdate,
        SpherePrimitive,
        Vector3,
    )

    by_link: dict[str, dict[str, Any]] = {}  # link -> SceneEntity's primitive lists (cubes, cylinders, spheres)
    for v in scene.visuals:
        r, g, b, a = v.rgba
        if tint is not None:
            r, g, b = tint
        color = Color(r=r, g=g, b=b, a=a * alpha)
        pose = _pose(v.origin)
        prims = by_link.setdefault(v.link, {"cubes": [], "cylinders": [], "spheres": []})
        if v.kind == "box":
            prims["cubes"].append(CubePrimitive(pose=pose, size=Vector3(x=v.size[0], y=v.size[1], z=v.size[2]),
                                                color=color))  # fmt: skip
        elif v.kind == "cylinder":
            d = 2 * v.size[0]
            prims["cylinders"].append(CylinderPrimitive(pose=pose, size=Vector3(x=d, y=d, z=v.size[2]),
                                                        bottom_scale=1.0, top_scale=1.0, color=color))  # fmt: skip
        else:
            d = 2 * v.size[0]
            prims["spheres"].append(SpherePrimitive(pose=pose, size=Vector3(x=d, y=d, z=d), color=color))
    ts = _ts(ns)
    return SceneUpdate(entities=[
        SceneEntity(timestamp=ts, frame_id=prefix + link, id=prefix + link, frame_locked=True, **prims)
        for link, prims in by_link.items()
    ])  # fmt: skip


def landmarks(frame: HandFrame, ns: int, radius: float = 0.006):
    from foxglove.messages import (
        Color,
        LinePrimitive,
        LinePrimitiveLineType,
        Point3,
        Pose,
        Quaternion,
        SceneEntity,
        SceneUpdate,
        SpherePrimitive,
        Vector3,
    )

    from orca.teleop.mediapipe_hands import HAND_BONES

    p = np.asarray(frame.landmarks, dtype=np.float64)
    ok = np.asarray(np.isfinite(p).all(axis=1))
    ident = Pose(position=Vector3(x=0, y=0, z=0), orientation=Quaternion(x=0, y=0, z=0, w=1))
    d = 2 * radius
    spheres = [
        SpherePrimitive(pose=Pose(position=Vector3(x=float(a), y=float(b), z=float(c)),
                                  orientation=Quaternion(x=0, y=0, z=0, w=1)),
                        size=Vector3(x=d, y=d, z=d), color=Color(r=0.95, g=0.45, b=0.1, a=1.0))
        for (a, b, c), good in zip(p, ok, strict=True) if good
    ]  # fmt: skip
    pts = [Point3(x=float(p[i, 0]), y=float(p[i, 1]), z=float(p[i, 2])) for a, b in HAND_BONES if ok[a] and ok[b]
           for i in (a, b)]  # fmt: skip
    line = LinePrimitive(type=LinePrimitiveLineType.LineList, pose=ident, thickness=0.003, points=pts,
                         color=Color(r=1.0, g=0.8, b=0.3, a=1.0))  # fmt: skip
    ent = SceneEntity(timestamp=_ts(ns), frame_id=HUMAN, id="landmarks", frame_locked=True, spheres=spheres,
                      lines=[line])  # fmt: skip
    return SceneUpdate(entities=[ent])


def compressed_image(img: Image, ns: int, fmt: str = "jpeg", quality: int = 85):
    """``img`` JPEG- or PNG-encoded (OpenCV: a few hundred µs for 224², and it releases the GIL)."""
    import cv2
    from foxglove.messages import CompressedImage

    bgr = np.ascontiguousarray(img.pixels[:, :, ::-1])
    if fmt == "jpeg":
        ok, buf = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    else:
        ok, buf = cv2.imencode(".png", bgr, [cv2.IMWRITE_PNG_COMPRESSION, 1])
    if not ok:
        raise ValueError(f"camera {img.camera}: {fmt} encoding failed")
    return CompressedImage(timestamp=_ts(ns), frame_id=img.camera, data=buf.tobytes(), format=fmt)


def log_message(text: str, ns: int, level: str = "info", name: str = "orca"):
    from foxglove.messages import Log, LogLevel

    lv = {"debug": LogLevel.Debug, "info": LogLevel.Info, "warning": LogLevel.Warning, "error": LogLevel.Error}
    return Log(timestamp=_ts(ns), level=lv.get(level, LogLevel.Info), message=text, name=name)


def joint_values(q: OrcaJointPositions, stream: str) -> bytes:
    d: dict[str, Any] = {"stream": stream}
    d.update((j, float(v)) for j, v in zip(q.names, q.as_array(q.names), strict=True))
    return json.dumps(d, separators=(",", ":")).encode()


class FoxgloveScene:
    """Turns pipeline values into Foxglove messages; see the module docstring for the topics."""

    def __init__(self, scene: HandScene, *, image_format: str = "jpeg", jpeg_quality: int = 85,
                 human_offset: tuple[float, float, float] = (0.15, 0.0, 0.0), model_period_s: float = 5.0,
                 ghost: bool = True, neutral: np.ndarray | None = None) -> None:  # fmt: skip
        self.scene = scene
        self.neutral = np.zeros(len(JOINT_NAMES)) if neutral is None else np.asarray(neutral, dtype=np.float64)
        self._last: dict[str, np.ndarray] = {}
        self.image_format = image_format
        self.jpeg_quality = jpeg_quality
        self.human_offset = human_offset
        self.model_period_s = model_period_s
        self.ghost = ghost
        self._next_model_ns = -1
        self._sent_images: dict[str, float] = {}
        self._joint_stream_seen = False
        self.images = 0

    def _statics(self, ns: int) -> list[tuple[str, Any]]:
        """The tree's fixed parts and the model, at start and then every ``model_period_s``."""
        if ns < self._next_model_ns:
            return []
        self._next_model_ns = ns + int(self.model_period_s * 1e9)
        root = self.scene.root
        eye = (0.0, 0.0, 0.0, 1.0)
        frames = [Frame(WORLD, STATE + root, (0.0, 0.0, 0.0), eye), Frame(WORLD, HUMAN, self.human_offset, eye)]
        frames += self.scene.static_frames(STATE)
        out: list[tuple[str, Any]] = [(MODEL, hand_model(self.scene, STATE, ns))]
        if self.ghost:
            frames += [Frame(WORLD, TARGET + root, (0.0, 0.0, 0.0), eye), *self.scene.static_frames(TARGET)]
            out.append((MODEL, hand_model(self.scene, TARGET, ns, tint=(0.2, 0.6, 1.0), alpha=0.35)))
        return [(TF, frame_transforms(frames, ns)), *out]

    def _joints(self, q: OrcaJointPositions, prefix: str, topic: str, stream: str, ns: int) -> list[tuple[str, Any]]:
        out: list[tuple[str, Any]] = [(topic, joint_values(q, stream))]
        if prefix == STATE or self.ghost:
            arr = q.as_array()
            last = self._last.setdefault(prefix, self.neutral.copy())
            missing = np.isnan(arr)  # a partial command moves some joints: the others stay where they were
            arr[missing] = last[missing]
            self._last[prefix] = arr
            out.insert(0, (TF, frame_transforms(self.scene.moving_frames(arr, prefix), ns)))
        return out

    def _image(self, img: Image, ns: int) -> list[tuple[str, Any]]:
        if self._sent_images.get(img.camera) == img.time:
            return []  # the same frame reached us twice (the sink's camera port and its observation)
        self._sent_images[img.camera] = img.time
        msg = compressed_image(img, ns, self.image_format, self.jpeg_quality)
        self.images += 1
        return [(camera_topic(img.camera), msg)]

    def convert(self, stream: str, value: Any, ns: int) -> list[tuple[str, Any]]:
        """Messages for one new value of ``stream`` (``ns``: the message time, epoch nanoseconds)."""
        out = self._statics(ns)
        if isinstance(value, Observation):
            out += self._joints(value.state, STATE, JOINTS_STATE, stream, ns)
            if value.action is not None and not self._joint_stream_seen:
                out += self._joints(value.action, TARGET, JOINTS_TARGET, stream, ns)
            for img in value.images.values():
                out += self._image(img, ns)
        elif isinstance(value, OrcaJointPositions):
            self._joint_stream_seen = True
            out += self._joints(value, TARGET, JOINTS_TARGET, stream, ns)
        elif isinstance(value, HandFrame):
            out.append((LANDMARKS, landmarks(value, ns)))
        elif isinstance(value, Image):
            out += self._image(value, ns)
        return out

    def warm(self) -> None:
        """Import the encoders now, not on the first frame (about 0.1 s)."""
        import cv2  # noqa: F401
        import foxglove.messages  # noqa: F401

    @staticmethod
    def latency(report: Any) -> bytes:
        """``/pipeline/latency`` from a :class:`~orca.pipeline.scheduler.RunReport`."""
        d = {"rate_hz": report.rate_hz, "tick_p99_ms": report.tick_p99_ms, "overruns": float(report.overruns)}
        d.update({f"{n.name}_p99_ms": n.p99_ms for n in report.nodes})
        return json.dumps(d, separators=(",", ":")).encode()
