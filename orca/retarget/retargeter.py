"""The standalone retargeter: human hand landmarks in, Orcahand joint positions out.

>>> from orca.retarget import Retargeter
>>> retargeter = Retargeter.from_config(hand="right")
>>> joints = retargeter.retarget(landmarks)   # (21, 3) array or HandFrame -> OrcaJointPositions, or None

Per frame: normalise into the wrist frame (rejecting NaN and degenerate palms), One-Euro filter, calibrate the
bone lengths online (``None`` until ``calibration_frames`` good frames were seen), build the key-vector targets,
solve the bounded problem warm-started from the previous solution, set the wrist from the forearm direction when
the source gives one, low-pass, clamp into the hand model's range of motion.  A rejected frame returns the last
good output unchanged (``None`` before the first), so a tracker glitch never moves the hand.

Input checks that raise (a bad call, not a bad frame): landmarks of the other hand (the median palm-side score
of the first good frames, see :func:`~orca.retarget.normalise.palm_side_score`) and landmarks in millimetres.
A hand whose bones the calibration refuses says why (``last_error``, and one warning on ``orca.retarget``).
Without ``t`` the frames are taken as ``1 / assumed_fps`` apart, so an offline call is deterministic.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any, cast

import numpy as np

from orca.core.joints import JOINT_INDEX, Side
from orca.core.types import HandFrame, OrcaJointPositions
from orca.errors import ConfigError, OrcaError
from orca.retarget.config import KeyVectorConfig
from orca.retarget.filters import LowPass, OneEuroFilter
from orca.retarget.normalise import BadFrameError, BoneCalibrator, normalise_landmarks, palm_side_score
from orca.retarget.objective import KeyVectorObjective, RobotGeometry, objective_keypoints
from orca.retarget.solver import SolveResult, solve

_WRIST = JOINT_INDEX["wrist"]
log = logging.getLogger("orca.retarget")
#: good frames whose median palm-side score decides the hand's side, and the score below which it is the other
HAND_CHECK_FRAMES = 15
WRONG_HAND_SCORE_M = -0.005
#: wrist → middle knuckle longer than this (m) is no hand in metres (a human's is ~0.09)
MAX_PALM_M = 0.5


def default_config_path() -> Path:
    from orca.paths import conf_dir

    return conf_dir() / "retargeter" / "keyvector.yaml"


def load_config(path: str | Path | None = None, **overrides: Any) -> KeyVectorConfig:
    """``conf/retargeter/keyvector.yaml`` (or ``path``) with ``overrides``, validated."""
    from omegaconf import OmegaConf
    from pydantic import ValidationError

    p = Path(path) if path is not None else default_config_path()
    if not p.is_file():
        raise ConfigError(f"no retargeter config at {p}: pass an existing YAML file")
    raw = OmegaConf.to_container(OmegaConf.load(p), resolve=True)
    assert isinstance(raw, dict)
    raw.pop("type", None)
    raw.update(overrides)
    try:
        return KeyVectorConfig.model_validate(raw)
    except ValidationError as e:
        err = e.errors()[0]
        key = ".".join(str(x) for x in err["loc"]) or "config"
        raise ConfigError(f"retargeter.{key}: {err['msg']} (got {err.get('input')!r})") from None


class Retargeter:
    """Key-vector retargeting for one hand (see the module docstring)."""

    def __init__(self, config: KeyVectorConfig | None = None, side: Side = "right", hand_model: Any = None) -> None:
        from orca.core.hand_model import default_hand_model
        from orca.retarget.kinematics import load_kinematics

        if side not in ("right", "left"):
            raise ConfigError(f"hand must be 'right' or 'left', not {side!r}")
        self.config = cfg = config if config is not None else load_config()
        self.side: Side = side
        self.hand_model = hand_model if hand_model is not None else default_hand_model(side)
        if getattr(self.hand_model, "side", side) != side:
            raise ConfigError(
                f"the hand model is a {self.hand_model.side} hand but the retargeter was asked for {side}"
            )
        self.kinematics = load_kinematics(side, cfg.urdf)
        okin = load_kinematics(side, cfg.urdf, objective_keypoints())
        self.geometry = RobotGeometry(self.kinematics, side)
        self.lower = np.maximum(self.kinematics.lower, self.hand_model.lower)
        self.upper = np.minimum(self.kinematics.upper, self.hand_model.upper)
        neutral = np.clip(self.hand_model.neutral, self.lower, self.upper)
        self.neutral = neutral
        self.objective = KeyVectorObjective(okin, self.geometry, cfg.weights(), neutral, cfg.scaling)
        self._calibrator = BoneCalibrator(
            cfg.calibration_frames, default=self.geometry.default_bones(), refine_window=cfg.refine_window
        )
        self._filter = (
            OneEuroFilter(cfg.one_euro.min_cutoff, cfg.one_euro.beta, cfg.one_euro.d_cutoff)
            if (cfg.one_euro.enabled)
            else None
        )
        self._lowpass = LowPass(cfg.output_alpha)
        self._x = neutral[1:].copy()  # finger joints, the solver's warm start
        self._last: OrcaJointPositions | None = None
        self.frames = 0
        self.rejected = 0
        self.last_error: str | None = None
        self.last_solve: SolveResult | None = None
        self.last_local: np.ndarray | None = None
        self._bones_version = -1
        self._side_scores: list[float] | None = []  # None once the side was confirmed
        self._warned_calibration = False
        self._auto_t = (0.0, 0)  # (base, n): a frame without a time is at base + n / assumed_fps

    # --- construction ---------------------------------------------------------------------------------------
    @classmethod
    def from_config(
        cls,
        hand: Side | Any = "right",
        config: KeyVectorConfig | Mapping[str, Any] | str | Path | None = None,
        **overrides: Any,
    ) -> Retargeter:
        """A retargeter for ``hand`` ("right", "left" or a loaded HandModel) with the shipped defaults,
        ``config`` (a KeyVectorConfig, a mapping or a YAML path) and keyword overrides of its fields."""
        side, model = (hand, None) if isinstance(hand, str) else (getattr(hand, "side", "right"), hand)
        if isinstance(config, KeyVectorConfig):
            cfg = config.model_copy(update=overrides) if overrides else config
            if overrides:
                cfg = KeyVectorConfig.model_validate(cfg.model_dump())
        elif isinstance(config, Mapping):
            cfg = load_config(None, **{**{k: v for k, v in config.items() if k != "type"}, **overrides})
        else:
            cfg = load_config(config, **overrides)
        return cls(cfg, side=cast(Side, side), hand_model=model)  # __init__ validates the side

    # --- state ----------------------------------------------------------------------------------------------
    @property
    def calibrated(self) -> bool:
        return self._calibrator.ready

    @property
    def calibration_progress(self) -> tuple[int, int]:
        """(good frames seen, frames needed) of the online scale calibration."""
        return self._calibrator.progress

    @property
    def bone_lengths(self) -> np.ndarray | None:
        """The calibrated human bone lengths (m, :data:`~orca.retarget.normalise.HUMAN_BONES` order)."""
        return None if self._calibrator.lengths is None else self._calibrator.lengths.copy()

    def recalibrate(self) -> None:
        """Measure the operator's hand again (a new person, or a tracker that changed scale): ``retarget``
        returns None until ``calibration_frames`` good frames were seen.  The hand holds its last pose meanwhile."""
        self._calibrator.reset()
        self._last = None
        self._side_scores = []
        self._warned_calibration = False
        if self._filter is not None:
            self._filter.reset()

    def reset(self) -> None:
        """Forget the motion history (filters, warm start), keep the calibration."""
        self._x = self.neutral[1:].copy()
        self._last = None
        self._lowpass.reset()
        if self._filter is not None:
            self._filter.reset()

    # --- the call ---------------------------------------------------------------------------------------------
    def retarget(
        self, x: HandFrame | np.ndarray, t: float | None = None, forearm: np.ndarray | None = None
    ) -> OrcaJointPositions | None:
        """Joint positions for one observation of the hand, or None while calibrating.

        ``x``: a :class:`HandFrame` or a (21, 3) array of landmarks (m, any frame, MediaPipe order).  ``t``: the
        capture time in seconds (a HandFrame's own time by default), for the One-Euro filter.  ``forearm``: the
        forearm direction (elbow → wrist) in the wrist frame, when the source tracks it; it sets the wrist joint.
        """
        q = self.retarget_array(x, t, forearm)
        if q is None:
            return self._last
        self._last = self.to_joints(q)
        return self._last

    def to_joints(self, q: np.ndarray) -> OrcaJointPositions:
        """17 joint values (canonical order, rad) as an :class:`OrcaJointPositions` of this hand model."""
        return OrcaJointPositions.from_array(q, model=self.hand_model, rom="clamp")

    __call__ = retarget

    def retarget_array(
        self, x: HandFrame | np.ndarray, t: float | None = None, forearm: np.ndarray | None = None
    ) -> np.ndarray | None:
        """:meth:`retarget` returning the 17 joint values (rad, canonical order) as an array, or None when the
        frame was rejected or calibration is still running (then the last output holds)."""
        points, t, forearm = self._unpack(x, t, forearm)
        try:
            local, _ = normalise_landmarks(points, self.side)
        except BadFrameError as e:
            self.rejected += 1
            self.last_error = str(e)
            return None
        self._check_side(local)
        self.frames += 1
        if self._filter is not None:
            local = self._filter(local, t)
        self.last_local = local
        if not self._calibrator.add(local):
            self._explain_calibration()
            return None
        if self._bones_version != self._calibrator.version:
            assert self._calibrator.lengths is not None  # add() said calibrated
            self.objective.set_bones(self._calibrator.lengths)
            self._bones_version = self._calibrator.version
        obj = self.objective
        obj.set_frame(local, self._x)
        cfg = self.config
        try:
            res = solve(
                cfg.solver, obj, self._x, self.lower[1:], self.upper[1:], cfg.max_iterations, cfg.tolerance, cfg.ftol
            )
        except np.linalg.LinAlgError as e:  # pragma: no cover - the damped system is positive definite
            self.rejected += 1
            self.last_error = f"solver failed: {e}"
            return None
        if not np.all(np.isfinite(res.x)):  # pragma: no cover - defensive: never command a NaN
            self.rejected += 1
            self.last_error = "solver returned a non-finite pose"
            return None
        self._x = res.x
        self.last_solve = res
        q = np.empty(17)
        q[1:] = res.x
        q[_WRIST] = self._wrist(forearm)
        q = self._lowpass(q)
        return np.minimum(np.maximum(q, self.lower), self.upper)

    def _unpack(self, x, t, forearm) -> tuple[np.ndarray, float, np.ndarray | None]:
        if isinstance(x, HandFrame):
            if x.handedness != self.side:
                raise OrcaError(
                    f"a {x.handedness} HandFrame reached the {self.side}-hand retargeter: set the source's "
                    f"handedness to {self.side} or retarget onto hand.side={x.handedness}"
                )
            if t is None:  # a HandFrame's times default to 0.0, meaning "not given"
                t = x.source_time if x.source_time > 0 else (x.receive_time if x.receive_time > 0 else None)
            if forearm is None:
                forearm = getattr(x, "forearm", None)
            points = x.landmarks
        else:
            points = np.asarray(x, dtype=np.float64)
            if points.shape != (21, 3):
                raise OrcaError(
                    f"retarget() needs a HandFrame or a (21, 3) array of landmarks in metres, got shape {points.shape}"
                )
        if t is None or not math.isfinite(t):  # not the wall clock: the same inputs give the same outputs
            t = self._auto_t[0] + self._auto_t[1] / self.config.assumed_fps
            self._auto_t = (self._auto_t[0], self._auto_t[1] + 1)
        else:
            self._auto_t = (float(t), 1)  # a frame without a time comes 1/assumed_fps after this one
        palm = float(np.linalg.norm(points[9] - points[0])) if np.all(np.isfinite(points[[0, 9]])) else 0.0
        if palm > MAX_PALM_M:
            unit = "millimetres" if palm > 20 else "centimetres"
            raise OrcaError(
                f"the landmarks put the wrist {palm:.3g} m from the middle knuckle (a human hand: ~0.09 m): they look "
                f"like {unit}; pass metres (divide by {1000 if unit == 'millimetres' else 100})"
            )
        return points, float(t), forearm

    def _check_side(self, local: np.ndarray) -> None:
        """Raise once the first good frames show the other hand (their fingers bend away from this side's palm)."""
        scores = self._side_scores
        if scores is None:
            return
        scores.append(palm_side_score(local))
        if len(scores) < HAND_CHECK_FRAMES:
            return
        median = float(np.median(scores))
        if median >= WRONG_HAND_SCORE_M:
            self._side_scores = None
            return
        other = "left" if self.side == "right" else "right"
        self._side_scores = []
        self._calibrator.reset()
        self._last = None
        raise OrcaError(
            f"these are a {other} hand's landmarks (the fingers bend {-median * 1e3:.0f} mm away from the palm of a "
            f"{self.side} hand) fed to the {self.side}-hand retargeter: use Retargeter.from_config('{other}') / "
            f"hand.side={other}, or mirror x (a mirrored camera swaps hands)"
        )

    def _explain_calibration(self) -> None:
        """Say why calibration does not finish when the calibrator refuses the operator's bones."""
        cal = self._calibrator
        if cal.last_refusal is None or cal.ready:
            return
        self.last_error = f"calibration is waiting: {cal.last_refusal} (are the landmarks a human hand, in metres?)"
        done, need = cal.progress
        if not self._warned_calibration and cal.refused >= max(need, 1):
            self._warned_calibration = True
            log.warning("retargeter not calibrating: %d frames refused, %d/%d good; the latest: %s",
                        cal.refused, done, need, self.last_error)  # fmt: skip

    def _wrist(self, forearm: np.ndarray | None) -> float:
        if forearm is None or self.config.wrist == "neutral":
            return float(self.neutral[_WRIST])
        f = np.asarray(forearm, dtype=np.float64).reshape(3)
        if not np.all(np.isfinite(f)) or np.linalg.norm(f) < 1e-9:
            return float(self.neutral[_WRIST])
        return self.kinematics.wrist_angle_for_forearm(self.geometry.rotation @ f)

    def stats(self) -> dict[str, float]:
        return {"frames": float(self.frames), "rejected": float(self.rejected),
                "calibration_refused": float(self._calibrator.refused)}  # fmt: skip
