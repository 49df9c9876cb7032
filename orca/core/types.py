"""The stream types: small, frozen, validated values that flow between pipeline nodes.

Every value is checked once, where it is made, so a NaN or a wrong shape is caught at its source with a message
that says what was wrong, not three nodes later as a MuJoCo warning.  Arrays inside are read-only copies.

Units: radians and metres.  Degrees appear only in the explicitly named ``*_degrees`` constructors/accessors.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from orca.core.joints import JOINT_INDEX, JOINT_NAMES, NUM_JOINTS, Side, unknown_joint_message

RomPolicy = Literal["error", "clamp"]

_ALL_IDX = np.arange(NUM_JOINTS, dtype=np.intp)
_CANONICAL_INDEX = {j: i for i, j in enumerate(JOINT_NAMES)}

# Tolerance when checking ROM: values computed from a limit in degrees (or passed through float32) land a hair
# outside it; that is not a user error.
_ROM_EPS = 1e-9


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=np.float64, copy=True)
    a.setflags(write=False)
    return a


class OrcaJointPositions(Mapping[str, float]):
    """Joint positions of one hand, by canonical joint name, in radians.

    Immutable and validated: unknown names raise, NaN/inf raise, and a value outside the hand model's range of
    motion raises (``rom="error"``, the default) or is clamped (``rom="clamp"``).  A pose may name a subset of the
    17 joints (a command that moves two fingers); :meth:`as_array` fills the others with NaN, and
    :meth:`filled_from` completes it from another pose.

    >>> pose = OrcaJointPositions.from_dict({"thumb_mcp": 0.5, "index_mcp": 0.3})
    >>> pose["index_mcp"]
    0.3
    """

    __slots__ = ("_index", "_names", "_values")

    def __init__(
        self,
        data: Mapping[str, float],
        *,
        model: object | None = None,
        rom: RomPolicy = "error",
    ) -> None:
        bad = [k for k in data if k not in JOINT_INDEX]
        if bad:
            raise ValueError(unknown_joint_message(bad))
        names = tuple(j for j in JOINT_NAMES if j in data)  # canonical order, whatever order was given
        if len(names) == NUM_JOINTS:
            names = JOINT_NAMES
        values = np.array([float(data[j]) for j in names], dtype=np.float64)
        self._init(names, values, np.array([JOINT_INDEX[j] for j in names], dtype=np.intp), model, rom)

    def _init(self, names: tuple[str, ...], values: np.ndarray, idx: np.ndarray, model: object | None,
              rom: RomPolicy) -> None:  # fmt: skip
        if rom not in ("error", "clamp"):  # checked first: an unknown policy must fail in range too
            raise ValueError(f"rom must be 'error' or 'clamp', not {rom!r}")
        if not np.all(np.isfinite(values)):
            bad_j = [j for j, v in zip(names, values, strict=True) if not math.isfinite(v)]
            raise ValueError(f"joint positions must be finite: {', '.join(bad_j)} are NaN or infinite")
        lower, upper = _limits(model)
        lo, hi = lower[idx], upper[idx]
        outside = (values < lo - _ROM_EPS) | (values > hi + _ROM_EPS)
        if outside.any():
            if rom == "error":
                k = int(np.argmax(outside))
                j = names[k]
                raise ValueError(
                    f"{j} = {values[k]:.4f} rad is outside its range of motion "
                    f"[{lo[k]:.4f}, {hi[k]:.4f}] rad: pass rom='clamp' to clamp, or fix the value"
                )
        values = np.minimum(np.maximum(values, lo), hi)
        values.setflags(write=False)
        self._names = names
        self._values = values
        self._index = _CANONICAL_INDEX if names is JOINT_NAMES else {j: i for i, j in enumerate(names)}

    # --- constructors ------------------------------------------------------------------------------------
    @classmethod
    def from_dict(
        cls, data: Mapping[str, float | None], *, model: object | None = None, rom: RomPolicy = "error"
    ) -> OrcaJointPositions:
        """From ``{joint: radians}``; ``None`` values are dropped (joint not commanded)."""
        return cls({k: v for k, v in data.items() if v is not None}, model=model, rom=rom)

    @classmethod
    def from_array(
        cls,
        values: Sequence[float] | np.ndarray,
        order: Sequence[str] = JOINT_NAMES,
        *,
        model: object | None = None,
        rom: RomPolicy = "error",
    ) -> OrcaJointPositions:
        """From an array in ``order`` (canonical by default); NaN entries mean "not commanded"."""
        arr = np.asarray(values, dtype=np.float64).reshape(-1)
        if arr.shape[0] != len(order):
            raise ValueError(
                f"got {arr.shape[0]} joint values for an order of {len(order)} joints: pass one value per joint"
            )
        if (order is JOINT_NAMES or tuple(order) == JOINT_NAMES) and not np.isnan(arr).any():
            out = cls.__new__(cls)  # fast path for the hot loop: a full canonical array, no dict round trip
            out._init(JOINT_NAMES, arr.copy(), _ALL_IDX, model, rom)
            return out
        return cls({j: float(v) for j, v in zip(order, arr, strict=True) if not np.isnan(v)}, model=model, rom=rom)

    from_ndarray = from_array  # the old stack's name

    @classmethod
    def from_degrees(
        cls, data: Mapping[str, float | None], *, model: object | None = None, rom: RomPolicy = "error"
    ) -> OrcaJointPositions:
        """From ``{joint: degrees}``: the edge where people type angles."""
        return cls({k: math.radians(v) for k, v in data.items() if v is not None}, model=model, rom=rom)

    @classmethod
    def neutral(cls, model: object | None = None) -> OrcaJointPositions:
        m = _model(model)
        return cls.from_array(m.neutral, model=m)

    # --- accessors ----------------------------------------------------------------------------------------
    def __getitem__(self, joint: str) -> float:
        try:
            return float(self._values[self._index[joint]])
        except KeyError:
            if joint in JOINT_INDEX:
                raise KeyError(f"{joint} is not set in this pose (it names {', '.join(self._names)})") from None
            raise KeyError(unknown_joint_message([joint])) from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)

    def __repr__(self) -> str:
        body = ", ".join(f"{j}={v:.3f}" for j, v in zip(self._names, self._values, strict=True))
        return f"OrcaJointPositions({body})"

    def __eq__(self, other: object) -> bool:
        if isinstance(other, OrcaJointPositions):
            return self._names == other._names and bool(np.array_equal(self._values, other._values))
        return NotImplemented

    def __hash__(self) -> int:
        return hash((self._names, self._values.tobytes()))

    @property
    def names(self) -> tuple[str, ...]:
        return self._names

    @property
    def is_complete(self) -> bool:
        return len(self._names) == NUM_JOINTS

    def as_dict(self) -> dict[str, float]:
        return {j: float(v) for j, v in zip(self._names, self._values, strict=True)}

    def as_degrees(self) -> dict[str, float]:
        """``{joint: degrees}``: for display and the few interfaces that speak degrees."""
        return {j: math.degrees(v) for j, v in self.as_dict().items()}

    def as_array(self, order: Sequence[str] = JOINT_NAMES) -> np.ndarray:
        """Values in ``order`` (canonical by default); joints this pose does not set are NaN."""
        if order is JOINT_NAMES and self._names is JOINT_NAMES:
            return self._values.copy()
        bad = [j for j in order if j not in JOINT_INDEX]
        if bad:
            raise ValueError(unknown_joint_message(bad))
        out = np.full(len(order), np.nan)
        for i, j in enumerate(order):
            k = self._index.get(j)
            if k is not None:
                out[i] = self._values[k]
        return out

    def as_list(self, order: Sequence[str] = JOINT_NAMES) -> list[float]:
        return self.as_array(order).tolist()

    def filled_from(self, base: OrcaJointPositions | np.ndarray) -> OrcaJointPositions:
        """This pose completed with ``base`` for the joints it does not set."""
        base_arr = base.as_array() if isinstance(base, OrcaJointPositions) else np.asarray(base, dtype=float)
        arr = self.as_array()
        missing = np.isnan(arr)
        arr[missing] = base_arr[missing]
        if np.any(np.isnan(arr)):
            raise ValueError("cannot complete the pose: the base pose does not set every joint")
        return OrcaJointPositions.from_array(arr, rom="clamp")

    def clamped(self, model: object | None = None) -> OrcaJointPositions:
        return OrcaJointPositions(self.as_dict(), model=model, rom="clamp")


def _model(model: object | None):  # -> HandModel, kept loose to avoid import cycles and pydantic at import
    if model is None:
        from orca.core.hand_model import default_hand_model

        return default_hand_model()
    return model


def _limits(model: object | None) -> tuple[np.ndarray, np.ndarray]:
    m = _model(model)
    return m.lower, m.upper


# MediaPipe / OpenPose 21-landmark order.
LANDMARK_NAMES: tuple[str, ...] = (
    "wrist",
    "thumb_cmc", "thumb_mcp", "thumb_ip", "thumb_tip",
    "index_mcp", "index_pip", "index_dip", "index_tip",
    "middle_mcp", "middle_pip", "middle_dip", "middle_tip",
    "ring_mcp", "ring_pip", "ring_dip", "ring_tip",
    "pinky_mcp", "pinky_pip", "pinky_dip", "pinky_tip",
)  # fmt: skip
NUM_LANDMARKS = 21
#: Landmark index of each fingertip, thumb first.
LANDMARK_TIPS: dict[str, int] = {"thumb": 4, "index": 8, "middle": 12, "ring": 16, "pinky": 20}


@dataclass(frozen=True, slots=True)
class Pose:
    """A rigid pose: position (m) and unit quaternion (w, x, y, z) of a body in a named frame."""

    position: np.ndarray
    quaternion: np.ndarray
    frame: str = "world"

    def __post_init__(self) -> None:
        p = np.asarray(self.position, dtype=np.float64).reshape(-1)
        q = np.asarray(self.quaternion, dtype=np.float64).reshape(-1)
        if p.shape != (3,) or q.shape != (4,):
            raise ValueError(f"a Pose needs position (3,) and quaternion (4,), got {p.shape} and {q.shape}")
        if not (np.isfinite(p).all() and np.isfinite(q).all()):
            raise ValueError("a Pose must be finite: position or quaternion holds NaN or inf")
        n = math.sqrt(float(q @ q))
        if not 0.5 < n < 1.5:
            raise ValueError(f"the quaternion must be (close to) unit length, got norm {n:.3f}")
        object.__setattr__(self, "position", _frozen(p))
        object.__setattr__(self, "quaternion", _frozen(q / n))

    def matrix(self) -> np.ndarray:
        """4×4 homogeneous transform."""
        w, x, y, z = self.quaternion
        r = np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
            ]
        )
        t = np.eye(4)
        t[:3, :3] = r
        t[:3, 3] = self.position
        return t


@dataclass(frozen=True, slots=True)
class HandFrame:
    """One observation of a human hand: 21 landmarks in metres, in the hand's wrist frame.

    The wrist frame is the one convention every source produces (:mod:`orca.core.frames` computes it):
    origin at the wrist landmark; +y towards the middle-finger knuckle; +z the palm normal, pointing out of the
    palm (the side the fingers curl to); +x = y × z, which points to the thumb side on a right hand and to the
    little-finger side on a left hand, so a left hand's landmarks are the x-mirror of a right hand's.  Landmarks
    follow the MediaPipe/OpenPose order (:data:`LANDMARK_NAMES`).

    ``source_time`` is when the source captured the frame (seconds, the source's clock mapped to the host's
    ``time.time()`` where it can be), ``receive_time`` when orca received it (``time.monotonic()``-based pipeline
    time).  ``wrist_pose``, when the source gives one (Quest, Manus, an estimate from a camera), is the wrist in
    the operator's world frame: x right, y up, z backwards (OpenXR convention), metres.
    """

    landmarks: np.ndarray
    handedness: Side = "right"
    source_time: float = 0.0
    receive_time: float = 0.0
    wrist_pose: Pose | None = None
    source: str = ""
    #: bumped by sources when the operator re-centres; consumers re-anchor relative motion on a change.
    epoch: int = 0
    #: unit direction from the elbow towards the wrist, in the wrist frame, when the source tracks the forearm;
    #: the retargeter sets the wrist joint from it (else the wrist stays at neutral).
    forearm: np.ndarray | None = None

    def __post_init__(self) -> None:
        lm = np.asarray(self.landmarks, dtype=np.float64)
        if lm.shape != (NUM_LANDMARKS, 3):
            raise ValueError(f"a HandFrame needs 21×3 landmarks, got shape {lm.shape}: pass a (21, 3) array in metres")
        if not np.isfinite(lm).all():
            rows = sorted({int(i) for i in np.argwhere(~np.isfinite(lm))[:, 0]})
            raise ValueError(f"HandFrame landmarks hold NaN or inf at {', '.join(LANDMARK_NAMES[i] for i in rows)}")
        d = lm - lm[0]
        span = math.sqrt(float((d * d).sum(axis=1).max()))
        if span > 1.0:
            raise ValueError(
                f"HandFrame landmarks span {span:.2f} m from the wrist: they must be metres in the wrist frame "
                "(convert pixels or millimetres first)"
            )
        if self.handedness not in ("right", "left"):
            raise ValueError(f"handedness must be 'right' or 'left', not {self.handedness!r}")
        if self.wrist_pose is not None and not isinstance(self.wrist_pose, Pose):
            raise ValueError("wrist_pose must be an orca.core.types.Pose or None")
        for name in ("source_time", "receive_time"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"HandFrame.{name} must be a finite number of seconds")
        object.__setattr__(self, "landmarks", _frozen(lm))
        if self.forearm is not None:
            f = np.asarray(self.forearm, dtype=np.float64).reshape(-1)
            n = float(np.linalg.norm(f)) if f.shape == (3,) and np.all(np.isfinite(f)) else 0.0
            if n < 1e-6:
                raise ValueError("HandFrame.forearm must be a finite, non-zero 3-vector (elbow → wrist direction)")
            object.__setattr__(self, "forearm", _frozen(f / n))


@dataclass(frozen=True, slots=True)
class Image:
    """One camera image: HxWx3 uint8 RGB."""

    camera: str
    pixels: np.ndarray
    time: float = 0.0

    def __post_init__(self) -> None:
        px = np.asarray(self.pixels)
        if px.ndim != 3 or px.shape[2] != 3 or px.dtype != np.uint8:
            raise ValueError(f"an Image needs an HxWx3 uint8 array, got shape {px.shape} dtype {px.dtype}")
        if not self.camera:
            raise ValueError("an Image needs a camera name")
        px = px.copy()
        px.setflags(write=False)
        object.__setattr__(self, "pixels", px)

    @property
    def height(self) -> int:
        return int(self.pixels.shape[0])

    @property
    def width(self) -> int:
        return int(self.pixels.shape[1])


@dataclass(frozen=True, slots=True)
class Observation:
    """What a policy and a dataset see at one instant: joint state, camera images, task text, extras.

    ``state`` is the measured joint positions; ``action`` the command that was sent this tick (if any), so a
    recorder can store (observation, action) pairs from one value.  ``extras`` carries named float vectors that
    some sinks know (velocities, object pose in simulation).  ``tactile`` is the fingertip forces where the hand
    (or the simulation) has touch sensors and the sink reads them, else None.
    """

    state: OrcaJointPositions
    images: Mapping[str, Image] = field(default_factory=dict)
    task: str = ""
    time: float = 0.0
    action: OrcaJointPositions | None = None
    extras: Mapping[str, np.ndarray] = field(default_factory=dict)
    tactile: Tactile | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.state, OrcaJointPositions):
            raise ValueError("Observation.state must be an OrcaJointPositions")
        if self.tactile is not None and not isinstance(self.tactile, Tactile):
            raise ValueError("Observation.tactile must be an orca.core.types.Tactile or None")
        for name, img in self.images.items():
            if not isinstance(img, Image):
                raise ValueError(f"Observation.images['{name}'] must be an Image")
        extras = {}
        for k, v in self.extras.items():
            arr = np.asarray(v, dtype=np.float64)
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"Observation.extras['{k}'] holds NaN or inf")
            extras[k] = _frozen(arr)
        object.__setattr__(self, "images", dict(self.images))
        object.__setattr__(self, "extras", extras)


#: Force axes of each fingertip reading: fx, fy tangential (shear), fz normal to the pad (N).
TACTILE_AXES: tuple[str, ...] = ("fx", "fy", "fz")


@dataclass(frozen=True, slots=True)
class Tactile:
    """Fingertip contact forces at one instant: the resultant ``[fx, fy, fz]`` (N) on each finger's pad.

    ``forces`` is ``(5, 3)``, rows in :data:`~orca.core.joints.FINGERS` order (thumb to pinky), axes
    :data:`TACTILE_AXES` in the sensor's pad frame (fz along the outward pad normal, pressing is positive).  A
    finger without a sensor (unplugged, or a hand model without one) is a row of NaN, never zeros, so "no contact"
    and "no sensor" stay apart; every other value must be finite and fz non-negative.  ``taxels`` optionally holds
    each finger's per-taxel ``(n, 3)`` forces (N, each in its taxel's own axes).  ``saturated`` names fingers whose
    fz reached the sensor's ceiling (25.5 N on the real pads): their force is at least that.  ``time`` is the
    receive time (``time.monotonic()``), ``seq`` counts frames since the stream started.
    """

    forces: np.ndarray
    taxels: Mapping[str, np.ndarray] = field(default_factory=dict)
    time: float = 0.0
    seq: int = 0
    saturated: frozenset[str] = frozenset()
    source: str = ""

    def __post_init__(self) -> None:
        from orca.core.joints import FINGERS

        f = np.asarray(self.forces, dtype=np.float64)
        if f.shape != (len(FINGERS), 3):
            raise ValueError(f"Tactile.forces must be (5, 3) [fx, fy, fz] per finger (thumb..pinky), got {f.shape}")
        absent = np.isnan(f).all(axis=1)
        bad = ~absent & ~np.isfinite(f).all(axis=1)
        if bad.any():
            raise ValueError(
                f"Tactile.forces of {', '.join(FINGERS[i] for i in np.flatnonzero(bad))} hold NaN or inf: a finger is "
                "either all NaN (no sensor) or finite"
            )
        neg = ~absent & (f[:, 2] < -1e-9)
        if neg.any():
            raise ValueError(
                f"Tactile fz of {', '.join(FINGERS[i] for i in np.flatnonzero(neg))} is negative: fz is the normal "
                "force pressing on the pad (N, >= 0); clamp zeroed readings at 0"
            )
        taxels = {}
        for name, t in self.taxels.items():
            if name not in FINGERS:
                raise ValueError(f"Tactile.taxels has unknown finger '{name}': use {', '.join(FINGERS)}")
            arr = np.asarray(t, dtype=np.float64)
            if arr.ndim != 2 or arr.shape[1] != 3 or not np.isfinite(arr).all():
                raise ValueError(f"Tactile.taxels['{name}'] must be a finite (n, 3) array of forces in N")
            taxels[name] = _frozen(arr)
        unknown = set(self.saturated) - set(FINGERS)
        if unknown:
            raise ValueError(f"Tactile.saturated names unknown fingers {sorted(unknown)}")
        if not math.isfinite(self.time):
            raise ValueError("Tactile.time must be a finite number of seconds")
        object.__setattr__(self, "forces", _frozen(f))
        object.__setattr__(self, "taxels", taxels)
        object.__setattr__(self, "saturated", frozenset(self.saturated))

    @classmethod
    def from_dict(cls, forces: Mapping[str, Sequence[float]], **kw: object) -> Tactile:
        """From ``{finger: [fx, fy, fz]}``; fingers left out are absent (NaN)."""
        from orca.core.joints import FINGERS

        arr = np.full((len(FINGERS), 3), np.nan)
        for name, v in forces.items():
            if name not in FINGERS:
                raise ValueError(f"unknown finger '{name}': use {', '.join(FINGERS)}")
            arr[FINGERS.index(name)] = np.asarray(v, dtype=np.float64)
        return cls(arr, **kw)  # type: ignore[arg-type]

    @property
    def present(self) -> np.ndarray:
        """(5,) bool: which fingers have a sensor reading."""
        return ~np.isnan(self.forces).all(axis=1)

    @property
    def normal(self) -> np.ndarray:
        """(5,) normal force fz per finger (N; NaN where absent)."""
        return self.forces[:, 2]

    def as_dict(self) -> dict[str, np.ndarray]:
        from orca.core.joints import FINGERS

        return {f: self.forces[i] for i, f in enumerate(FINGERS) if self.present[i]}

    def as_vector(self) -> np.ndarray:
        """(15,) float32 ``[thumb fx, fy, fz, index fx, ...]`` for datasets and policies; absent fingers read 0."""
        return np.nan_to_num(self.forces, nan=0.0).reshape(-1).astype(np.float32)


#: names of :meth:`Tactile.as_vector`'s 15 values (``thumb.fx`` ... ``pinky.fz``)
TACTILE_NAMES: tuple[str, ...] = tuple(
    f"{finger}.{axis}" for finger in ("thumb", "index", "middle", "ring", "pinky") for axis in TACTILE_AXES
)
