"""The one observation contract shared by recording and rollout.

A dataset frame and a policy input are the same thing seen at two moments: what the commander could see when it
issued an action.  This module is the only place that turns an :class:`~orca.core.types.Observation` into the
LeRobot keys (``observation.state``, ``observation.images.<camera>``, ``action``, ``task``), so a policy trained on
an orca dataset receives at rollout exactly the layout, units (radians, canonical joint order), image size and task
text it was trained on.

Pairing rule (recording): frame *k* holds the observation the commander saw *before* it sent action *k* (the
previous tick's observation) and action *k* itself.  At rollout the policy sees the newest observation and its
action is applied next, which is the same pairing.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from orca.core.joints import JOINT_NAMES, NUM_JOINTS
from orca.core.types import TACTILE_NAMES, Image, Observation, OrcaJointPositions
from orca.errors import ConfigError, OrcaError

STATE_KEY = "observation.state"
ACTION_KEY = "action"
IMAGE_PREFIX = "observation.images."
#: fingertip forces (N), 15 values: [fx, fy, fz] per finger thumb..pinky (absent fingers 0), when declared
TACTILE_KEY = "observation.tactile"
#: LeRobot ``robot_type`` written into datasets recorded by orca.
ROBOT_TYPE = "orca_hand"
DEFAULT_FPS = 30


@dataclass(frozen=True)
class CameraSpec:
    """One camera stream of the contract: its name and the image size stored and fed to policies."""

    name: str
    height: int
    width: int

    @property
    def key(self) -> str:
        return IMAGE_PREFIX + self.name


@dataclass(frozen=True)
class ObservationContract:
    """What a frame (dataset) and an input (policy) contain, and how an orca observation maps onto it."""

    fps: int = DEFAULT_FPS
    task: str = ""
    cameras: tuple[CameraSpec, ...] = ()
    joint_names: tuple[str, ...] = JOINT_NAMES
    robot_type: str = ROBOT_TYPE
    extras: Mapping[str, Any] = field(default_factory=dict)
    #: whether frames carry ``observation.tactile`` (the task's ``tactile: true``; the sink must provide it)
    tactile: bool = False

    # --- construction --------------------------------------------------------------------------------------
    @classmethod
    def from_task(
        cls,
        task: Mapping[str, Any],
        *,
        fps: int | None = None,
        cameras: Sequence[str] | None = None,
        text: str | None = None,
        tactile: bool | None = None,
    ) -> ObservationContract:
        """The contract of a task config (``conf/task/<name>.yaml``): its fps, cameras and task text.

        ``task.cameras`` may be a mapping ``{name: {height, width}}`` or a list of names (sized by
        ``task.camera_height``/``task.camera_width``, else 224×224); ``cameras`` selects a subset by name.  The
        frame rate is :func:`task_fps`.
        """
        task = dict(task or {})
        rate = int(fps if fps is not None else task_fps(task))
        if rate <= 0:
            raise ConfigError(f"task.fps must be a positive integer, got {rate}")
        specs = _camera_specs(task)
        if cameras is not None:
            known = {c.name: c for c in specs}
            missing = [c for c in cameras if c not in known]
            if missing:
                raise ConfigError(
                    f"camera '{missing[0]}' is not a camera of the task (it has {', '.join(known) or 'none'}): "
                    "fix recorder.cameras or add the camera to task.cameras"
                )
            specs = tuple(known[c] for c in cameras)
        words = text if text is not None else task.get("text", task.get("task", ""))
        touch = bool(task.get("tactile", False)) if tactile is None else bool(tactile)
        return cls(fps=rate, task=str(words or ""), cameras=specs, tactile=touch)

    @classmethod
    def from_features(cls, features: Mapping[str, Mapping[str, Any]], fps: int, task: str = "") -> ObservationContract:
        """The contract a dataset (``meta.features``) or a trained policy was made with."""
        cams = []
        for key, ft in features.items():
            if key.startswith(IMAGE_PREFIX):
                shape = tuple(ft["shape"])
                axes = list(ft.get("names") or [])
                if axes[:1] == ["channels"] or (len(shape) == 3 and shape[0] == 3 and shape[-1] != 3):
                    h, w = int(shape[1]), int(shape[2])
                else:
                    h, w = int(shape[0]), int(shape[1])
                cams.append(CameraSpec(key[len(IMAGE_PREFIX) :], h, w))
        state = features.get(STATE_KEY)
        names = tuple(state.get("names") or JOINT_NAMES) if state else JOINT_NAMES
        if isinstance(names, Mapping):  # lerobot sometimes nests {"motors": [...]}
            names = tuple(next(iter(names.values())))
        # lerobot robots name motor features '<joint>.pos' (the plugin's lerobot-record datasets): the joint is the stem
        names = tuple(str(n)[: -len(".pos")] if str(n).endswith(".pos") else str(n) for n in names)
        return cls(fps=int(fps), task=task, cameras=tuple(cams), joint_names=tuple(names),
                   tactile=TACTILE_KEY in features)  # fmt: skip

    # --- LeRobot schema ------------------------------------------------------------------------------------
    def features(self, *, video: bool = True) -> dict[str, dict[str, Any]]:
        """The ``features`` argument of ``LeRobotDataset.create``: 17 joints (rad) in, 17 out, one video per camera."""
        names = list(self.joint_names)
        feats: dict[str, dict[str, Any]] = {
            STATE_KEY: {"dtype": "float32", "shape": (len(names),), "names": names},
            ACTION_KEY: {"dtype": "float32", "shape": (len(names),), "names": names},
        }
        for cam in self.cameras:
            feats[cam.key] = {
                "dtype": "video" if video else "image",
                "shape": (cam.height, cam.width, 3),
                "names": ["height", "width", "channels"],
            }
        if self.tactile:
            feats[TACTILE_KEY] = {"dtype": "float32", "shape": (len(TACTILE_NAMES),), "names": list(TACTILE_NAMES)}
        return feats

    @property
    def camera_names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.cameras)

    # --- observation -> arrays -----------------------------------------------------------------------------
    def state_array(self, obs: Observation) -> np.ndarray:
        """(17,) float32 measured joint positions in radians, contract order."""
        arr = obs.state.as_array(self.joint_names)
        if np.any(np.isnan(arr)):
            missing = [j for j, v in zip(self.joint_names, arr, strict=True) if np.isnan(v)]
            raise OrcaError(
                f"the observation's state does not set {', '.join(missing)}: the sink must report all "
                f"{NUM_JOINTS} joints"
            )
        return arr.astype(np.float32)

    def action_array(self, action: OrcaJointPositions | None, state: np.ndarray) -> np.ndarray:
        """(17,) float32 commanded positions; joints the command leaves out hold their measured value."""
        if action is None:
            return state.astype(np.float32).copy()
        arr = action.as_array(self.joint_names)
        missing = np.isnan(arr)
        arr[missing] = state[missing]
        return arr.astype(np.float32)

    def tactile_array(self, obs: Observation) -> np.ndarray:
        """(15,) float32 fingertip forces (N) of a contract that declares tactile."""
        if obs.tactile is None:
            raise OrcaError(
                "the task declares tactile (observation.tactile) but the sink provides no fingertip forces: use a "
                "touch/full hand (sink=real_touch) or sink.tactile=true in simulation, or drop task.tactile"
            )
        return obs.tactile.as_vector()

    def images(self, obs: Observation, streams: Mapping[str, Image] | None = None) -> dict[str, np.ndarray]:
        """``{observation.images.<cam>: HxWx3 uint8}`` from the observation's images (or separate Image streams).

        A missing camera or a size other than the declared one is an error naming the fix: silently resizing
        would train a policy on images it never sees at rollout.
        """
        out: dict[str, np.ndarray] = {}
        for cam in self.cameras:
            img = obs.images.get(cam.name)
            if img is None and streams is not None:
                img = streams.get(cam.name)
            if img is None:
                have = sorted(set(obs.images) | set(streams or {}))
                raise OrcaError(
                    f"camera '{cam.name}' is declared but no stream provides it (images seen: "
                    f"{', '.join(have) or 'none'}): enable it on the sink (e.g. sink.cameras) or drop it from "
                    "task.cameras / recorder.cameras"
                )
            if (img.height, img.width) != (cam.height, cam.width):
                raise OrcaError(
                    f"camera '{cam.name}' gives {img.height}x{img.width} images but the contract declares "
                    f"{cam.height}x{cam.width}: make the sink render at that size (sink.camera_height/camera_width) or "
                    "change the task's camera size"
                )
            out[cam.key] = np.asarray(img.pixels)
        return out

    def frame(
        self,
        obs: Observation,
        action: OrcaJointPositions | None,
        streams: Mapping[str, Image] | None = None,
    ) -> dict[str, Any]:
        """One ``LeRobotDataset.add_frame`` dict: the observation the commander saw and the action it sent."""
        state = self.state_array(obs)
        frame: dict[str, Any] = {STATE_KEY: state, ACTION_KEY: self.action_array(action, state)}
        frame.update(self.images(obs, streams))
        if self.tactile:
            frame[TACTILE_KEY] = self.tactile_array(obs)
        frame["task"] = obs.task or self.task
        return frame

    def policy_inputs(self, obs: Observation, streams: Mapping[str, Image] | None = None) -> dict[str, np.ndarray]:
        """The raw (unbatched, numpy) policy input for ``obs``: the frame without the action and the task."""
        inputs: dict[str, np.ndarray] = {STATE_KEY: self.state_array(obs)}
        inputs.update({k: v.copy() for k, v in self.images(obs, streams).items()})
        if self.tactile:
            inputs[TACTILE_KEY] = self.tactile_array(obs)
        return inputs

    def joints_from_action(self, values: Any, model: object | None = None) -> OrcaJointPositions:
        """A policy's (17,) / (1, 17) / (1, T, 17) output as joint targets (first step; clamped to the ROM)."""
        arr = np.asarray(values, dtype=np.float64)
        while arr.ndim > 1:
            arr = arr[0]
        if arr.shape[0] != len(self.joint_names):
            raise OrcaError(
                f"the policy outputs {arr.shape[0]} values but the contract has {len(self.joint_names)} joints: "
                "it was trained on another robot's dataset"
            )
        if not np.all(np.isfinite(arr)):
            raise OrcaError("the policy output holds NaN or inf: the checkpoint is broken or was trained on bad data")
        return OrcaJointPositions.from_array(arr, order=self.joint_names, model=model, rom="clamp")

    def check_compatible(self, other: ObservationContract) -> None:
        """Raise when a policy's contract (``other``) cannot be fed from this one (cameras, sizes, joints)."""
        if tuple(other.joint_names) != tuple(self.joint_names):
            raise OrcaError(
                "the policy was trained with joints in another order or set than this hand's: record with orca "
                "(canonical JOINT_NAMES order) or retrain"
            )
        if other.tactile and not self.tactile:
            raise OrcaError(
                "the policy was trained with fingertip forces (observation.tactile) but this run provides none: set "
                "task.tactile=true with a touch sink (sink=real_touch, or sink.tactile=true in simulation)"
            )
        mine = {c.name: c for c in self.cameras}
        for cam in other.cameras:
            have = mine.get(cam.name)
            if have is None:
                raise OrcaError(
                    f"the policy needs camera '{cam.name}' but the sink provides {', '.join(mine) or 'no camera'}: "
                    "enable it on the sink (sink.cameras) or evaluate a policy trained without it"
                )
            if (have.height, have.width) != (cam.height, cam.width):
                raise OrcaError(
                    f"the policy was trained on {cam.height}x{cam.width} '{cam.name}' images but the sink renders "
                    f"{have.height}x{have.width}: set the task's camera size to match"
                )


def task_fps(task: Mapping[str, Any]) -> int:
    """The frame rate a task is recorded and rolled out at: its camera rate.

    ``record_fps`` when a task sets it, else ``render_fps`` (the camera rate; a simulator may control faster,
    e.g. the cube task's 100 Hz ``fps``, but a dataset frame needs an image), else ``fps``, else 30.
    """
    for key in ("record_fps", "render_fps", "fps"):
        v = task.get(key)
        if v:
            f = float(v)
            if abs(f - round(f)) > 1e-9 or f <= 0:
                raise ConfigError(f"task.{key} must be a positive whole number of frames per second, got {v}")
            return int(round(f))
    return DEFAULT_FPS


def _camera_specs(task: Mapping[str, Any]) -> tuple[CameraSpec, ...]:
    raw = task.get("cameras") or {}
    default_h = int(task.get("camera_height", task.get("height", 224)))
    default_w = int(task.get("camera_width", task.get("width", 224)))
    specs = []
    if isinstance(raw, Mapping):
        for name, spec in raw.items():
            spec = dict(spec or {})
            specs.append(CameraSpec(str(name), int(spec.get("height", default_h)), int(spec.get("width", default_w))))
    else:
        for item in raw:
            if isinstance(item, Mapping):
                d = dict(item)
                h, w = int(d.get("height", default_h)), int(d.get("width", default_w))
                specs.append(CameraSpec(str(d["name"]), h, w))
            else:
                specs.append(CameraSpec(str(item), default_h, default_w))
    for s in specs:
        if s.height <= 0 or s.width <= 0:
            raise ConfigError(f"task.cameras.{s.name}: height and width must be positive, got {s.height}x{s.width}")
    return tuple(specs)
