"""JSON codecs for the stream types, with JSON Schemas, shared by the MCAP recorder and the replay source.

Messages are plain JSON with a JSON Schema per type, which Foxglove Studio (and ``mcap`` CLI tools) display as
they are.  Images use Foxglove's ``foxglove.RawImage`` layout (rgb8, base64 data) so they show as images.
"""

from __future__ import annotations

import base64
import json
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from orca.core.joints import JOINT_NAMES
from orca.core.types import TACTILE_AXES, HandFrame, Image, Observation, OrcaJointPositions, Pose, Tactile

_NUM = {"type": "number"}
_VEC3 = {"type": "object", "properties": {"x": _NUM, "y": _NUM, "z": _NUM}}
_QUAT = {"type": "object", "properties": {"x": _NUM, "y": _NUM, "z": _NUM, "w": _NUM}}
_TIME = {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}
_JOINTS = {
    "type": "object",
    "title": "orca.JointPositions",
    "description": "Joint positions in radians, by canonical joint name",
    "properties": {
        "timestamp": _TIME,
        "names": {"type": "array", "items": {"type": "string"}},
        "positions": {"type": "array", "items": _NUM},
    },
}


def _stamp(t: float) -> dict[str, int]:
    sec = int(np.floor(t))
    return {"sec": sec, "nsec": int(round((t - sec) * 1e9))}


def _joints_to(v: OrcaJointPositions, t: float) -> dict[str, Any]:
    return {"timestamp": _stamp(t), "names": list(v.names), "positions": [float(x) for x in v.as_array(v.names)]}


def _joints_from(d: dict[str, Any]) -> OrcaJointPositions:
    return OrcaJointPositions.from_dict(dict(zip(d["names"], d["positions"], strict=True)), rom="clamp")


def _pose_to(p: Pose | None) -> dict[str, Any] | None:
    if p is None:
        return None
    w, x, y, z = (float(c) for c in p.quaternion)
    px, py, pz = (float(c) for c in p.position)
    return {"position": {"x": px, "y": py, "z": pz}, "orientation": {"x": x, "y": y, "z": z, "w": w}, "frame": p.frame}


def _pose_from(d: dict[str, Any] | None) -> Pose | None:
    if d is None:
        return None
    p, q = d["position"], d["orientation"]
    return Pose(
        position=np.array([p["x"], p["y"], p["z"]]),
        quaternion=np.array([q["w"], q["x"], q["y"], q["z"]]),
        frame=d.get("frame", "world"),
    )


_HAND = {
    "type": "object",
    "title": "orca.HandFrame",
    "description": "21 landmarks (m) in the hand's wrist frame, MediaPipe order",
    "properties": {
        "timestamp": _TIME,
        "landmarks": {"type": "array", "items": _VEC3},
        "handedness": {"type": "string"},
        "source_time": _NUM,
        "receive_time": _NUM,
        "wrist_pose": {"type": ["object", "null"], "properties": {"position": _VEC3, "orientation": _QUAT}},
        "source": {"type": "string"},
        "epoch": {"type": "integer"},
        "forearm": {"anyOf": [_VEC3, {"type": "null"}]},
    },
}


def _hand_to(v: HandFrame, t: float) -> dict[str, Any]:
    return {
        "timestamp": _stamp(t),
        "landmarks": [{"x": float(a), "y": float(b), "z": float(c)} for a, b, c in v.landmarks],
        "handedness": v.handedness,
        "source_time": v.source_time,
        "receive_time": v.receive_time,
        "wrist_pose": _pose_to(v.wrist_pose),
        "source": v.source,
        "epoch": v.epoch,
        "forearm": None if v.forearm is None else dict(zip("xyz", (float(c) for c in v.forearm), strict=True)),
    }


def _hand_from(d: dict[str, Any]) -> HandFrame:
    return HandFrame(
        landmarks=np.array([[p["x"], p["y"], p["z"]] for p in d["landmarks"]]),
        handedness=d["handedness"],
        source_time=d["source_time"],
        receive_time=d["receive_time"],
        wrist_pose=_pose_from(d.get("wrist_pose")),
        source=d.get("source", ""),
        epoch=int(d.get("epoch", 0)),
        forearm=None if d.get("forearm") is None else np.array([d["forearm"][k] for k in "xyz"]),
    )


_IMAGE = {
    "type": "object",
    "title": "foxglove.RawImage",
    "properties": {
        "timestamp": _TIME,
        "frame_id": {"type": "string"},
        "width": {"type": "integer"},
        "height": {"type": "integer"},
        "encoding": {"type": "string"},
        "step": {"type": "integer"},
        "data": {"type": "string", "contentEncoding": "base64"},
    },
}


def _image_to(v: Image, t: float) -> dict[str, Any]:
    return {
        "timestamp": _stamp(t), "frame_id": v.camera, "width": v.width, "height": v.height, "encoding": "rgb8",
        "step": v.width * 3, "data": base64.b64encode(np.ascontiguousarray(v.pixels).tobytes()).decode("ascii"),
    }  # fmt: skip


def _image_from(d: dict[str, Any]) -> Image:
    px = np.frombuffer(base64.b64decode(d["data"]), dtype=np.uint8).reshape(d["height"], d["width"], 3)
    return Image(camera=d["frame_id"], pixels=px, time=d["timestamp"]["sec"] + d["timestamp"]["nsec"] * 1e-9)


_TACTILE = {
    "type": "object",
    "title": "orca.Tactile",
    "description": "Fingertip forces (N) in each pad's frame: fx, fy shear, fz normal; only fingers with a sensor",
    "properties": {
        "timestamp": _TIME,
        "fingers": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {"finger": {"type": "string"}, "fx": _NUM, "fy": _NUM, "fz": _NUM},
            },
        },
        "saturated": {"type": "array", "items": {"type": "string"}},
        "seq": {"type": "integer"},
        "time": _NUM,
        "source": {"type": "string"},
    },
}


def _tactile_to(v: Tactile, t: float) -> dict[str, Any]:
    return {
        "timestamp": _stamp(t),
        "fingers": [
            {"finger": f, **{a: float(x) for a, x in zip(TACTILE_AXES, row, strict=True)}}
            for f, row in v.as_dict().items()
        ],
        "saturated": sorted(v.saturated),
        "seq": v.seq,
        "time": v.time,
        "source": v.source,
    }


def _tactile_from(d: dict[str, Any]) -> Tactile:
    return Tactile.from_dict(
        {e["finger"]: [e[a] for a in TACTILE_AXES] for e in d["fingers"]},
        saturated=frozenset(d.get("saturated", ())), seq=int(d.get("seq", 0)), time=float(d.get("time", 0.0)),
        source=d.get("source", ""),
    )  # fmt: skip


_OBS = {
    "type": "object",
    "title": "orca.Observation",
    "description": "Joint state and command (rad), task text, extras; images go on their own channels",
    "properties": {
        "timestamp": _TIME,
        "state": _JOINTS,
        "action": {"anyOf": [_JOINTS, {"type": "null"}]},
        "task": {"type": "string"},
        "extras": {"type": "object"},
        "cameras": {"type": "array", "items": {"type": "string"}},
        "tactile": {"anyOf": [_TACTILE, {"type": "null"}]},
    },
}


def _obs_to(v: Observation, t: float) -> dict[str, Any]:
    return {
        "timestamp": _stamp(t),
        "state": _joints_to(v.state, t),
        "action": _joints_to(v.action, t) if v.action is not None else None,
        "task": v.task,
        "extras": {k: np.asarray(a).tolist() for k, a in v.extras.items()},
        "cameras": sorted(v.images),
        "tactile": _tactile_to(v.tactile, t) if v.tactile is not None else None,
    }


def _obs_from(d: dict[str, Any]) -> Observation:
    return Observation(
        state=_joints_from(d["state"]),
        action=_joints_from(d["action"]) if d.get("action") else None,
        task=d.get("task", ""),
        time=d["timestamp"]["sec"] + d["timestamp"]["nsec"] * 1e-9,
        extras={k: np.asarray(a) for k, a in d.get("extras", {}).items()},
        tactile=_tactile_from(d["tactile"]) if d.get("tactile") else None,
    )


@dataclass(frozen=True)
class Codec:
    type: type
    schema_name: str
    schema: dict[str, Any]
    encode: Callable[[Any, float], dict[str, Any]]
    decode: Callable[[dict[str, Any]], Any]

    def encode_bytes(self, value: Any, t: float) -> bytes:
        return json.dumps(self.encode(value, t), separators=(",", ":")).encode()

    def decode_bytes(self, data: bytes) -> Any:
        return self.decode(json.loads(data))


CODECS: tuple[Codec, ...] = (
    Codec(OrcaJointPositions, "orca.JointPositions", _JOINTS, _joints_to, _joints_from),
    Codec(HandFrame, "orca.HandFrame", _HAND, _hand_to, _hand_from),
    Codec(Image, "foxglove.RawImage", _IMAGE, _image_to, _image_from),
    Codec(Observation, "orca.Observation", _OBS, _obs_to, _obs_from),
    Codec(Tactile, "orca.Tactile", _TACTILE, _tactile_to, _tactile_from),
)
BY_TYPE: dict[type, Codec] = {c.type: c for c in CODECS}
BY_SCHEMA: dict[str, Codec] = {c.schema_name: c for c in CODECS}

assert len(JOINT_NAMES) == 17  # the joint schema lists names explicitly, so any order round-trips


def codec_for(value: Any) -> Codec | None:
    for t in type(value).__mro__:
        if t in BY_TYPE:
            return BY_TYPE[t]
    return None
