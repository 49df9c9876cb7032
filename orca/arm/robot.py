"""A compiled arm platform: the MuJoCo model and data, and where each arm's and hand's joints, servos and sites are.

Everything that drives a platform (the pipeline sink, the gym envs, the benchmarks) goes through :class:`ArmRobot`,
so the name → index bookkeeping lives once.  The names are fixed in :mod:`orca.arm.platforms`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from orca.arm.platforms import ArmMount, Platform, get_platform
from orca.core.joints import JOINT_NAMES, Side


@dataclass(frozen=True)
class ArmIndex:
    """Indices of one arm and the hand it carries in a compiled model (``hand_*`` empty when it carries none)."""

    mount: ArmMount
    qadr: np.ndarray
    dadr: np.ndarray
    actuators: np.ndarray
    flange_site: int
    #: the site the operator's wrist drives: the hand's wrist pivot, or the flange when there is no hand
    control_site: int
    hand_qadr: np.ndarray
    hand_dadr: np.ndarray
    hand_actuators: np.ndarray
    palm_site: int
    #: arm home posture, hand neutral (rad)
    home: np.ndarray
    hand_home: np.ndarray

    @property
    def has_hand(self) -> bool:
        return self.hand_qadr.size > 0


def _ids(model: Any, kind: Any, names: tuple[str, ...], what: str, required: bool = True) -> np.ndarray:
    import mujoco

    out = []
    for n in names:
        i = mujoco.mj_name2id(model, kind, n)
        if i < 0:
            if not required:
                return np.zeros(0, dtype=np.intp)
            raise KeyError(f"the platform model has no {what} '{n}': regenerate it with python -m orca.arm.generate")
        out.append(i)
    return np.array(out, dtype=np.intp)


class ArmRobot:
    """One platform's MuJoCo model and state, addressed by side (``"right"``, ``"left"``)."""

    def __init__(self, platform: str | Platform, model: Any | None = None, data: Any | None = None) -> None:
        import mujoco

        self._mj = mujoco
        self.platform = get_platform(platform) if isinstance(platform, str) else platform
        if model is None:
            model = mujoco.MjModel.from_xml_path(str(platform_mjcf_path(self.platform.name)))
        self.model = model
        self.data = data if data is not None else mujoco.MjData(model)
        self.arms: dict[Side, ArmIndex] = {}
        for mount in self.platform.mounts:
            self.arms[mount.side] = self._index(mount)

    def _index(self, mount: ArmMount) -> ArmIndex:
        mj, m = self._mj, self.model
        T = mj.mjtObj
        jids = _ids(m, T.mjOBJ_JOINT, mount.joint_names, "joint")
        acts = _ids(m, T.mjOBJ_ACTUATOR, mount.joint_names, "actuator")
        hjids = _ids(m, T.mjOBJ_JOINT, mount.hand_joint_names, "joint", required=False)
        hacts = _ids(m, T.mjOBJ_ACTUATOR, mount.hand_joint_names, "actuator", required=False) if hjids.size else hjids
        palm = mj.mj_name2id(m, T.mjOBJ_SITE, mount.palm_site) if hjids.size else -1
        flange = _ids(m, T.mjOBJ_SITE, (mount.flange_site,), "site")[0]
        wrist = mj.mj_name2id(m, T.mjOBJ_SITE, mount.wrist_site) if hjids.size else -1
        if hjids.size:
            from orca.core.hand_model import default_hand_model

            hand_home = np.clip(default_hand_model(mount.side).neutral, m.jnt_range[hjids, 0], m.jnt_range[hjids, 1])
        else:
            hand_home = np.zeros(0)
        return ArmIndex(
            mount=mount,
            qadr=m.jnt_qposadr[jids].copy(),
            dadr=m.jnt_dofadr[jids].copy(),
            actuators=acts,
            flange_site=int(flange),
            control_site=int(wrist if wrist >= 0 else flange),
            hand_qadr=m.jnt_qposadr[hjids].copy() if hjids.size else hjids,
            hand_dadr=m.jnt_dofadr[hjids].copy() if hjids.size else hjids,
            hand_actuators=hacts,
            palm_site=int(palm),
            home=np.array(mount.arm.home, dtype=np.float64),
            hand_home=hand_home,
        )

    # --- state ----------------------------------------------------------------------------------------------
    @property
    def sides(self) -> tuple[Side, ...]:
        return tuple(self.arms)

    def arm(self, side: Side) -> ArmIndex:
        try:
            return self.arms[side]
        except KeyError:
            raise KeyError(
                f"platform '{self.platform.name}' has no {side} arm: it has {', '.join(self.arms)}"
            ) from None

    def reset_home(self) -> None:
        """Arms at home, hands at neutral, at rest, servos holding there."""
        mj, m, d = self._mj, self.model, self.data
        mj.mj_resetData(m, d)
        for a in self.arms.values():
            d.qpos[a.qadr] = a.home
            d.ctrl[a.actuators] = a.home
            if a.has_hand:
                d.qpos[a.hand_qadr] = a.hand_home
                d.ctrl[a.hand_actuators] = a.hand_home
        mj.mj_forward(m, d)

    def arm_q(self, side: Side) -> np.ndarray:
        return self.data.qpos[self.arm(side).qadr].copy()

    def hand_q(self, side: Side) -> np.ndarray:
        return self.data.qpos[self.arm(side).hand_qadr].copy()

    def set_arm_targets(self, side: Side, q: np.ndarray) -> None:
        a = self.arm(side)
        lo, hi = self.model.actuator_ctrlrange[a.actuators].T
        self.data.ctrl[a.actuators] = np.clip(q, lo, hi)

    def set_hand_targets(self, side: Side, q: np.ndarray) -> None:
        """Hand servo targets (17,), canonical joint order, radians (clipped into the servo range)."""
        a = self.arm(side)
        if not a.has_hand:
            raise KeyError(f"the {side} arm of '{self.platform.name}' carries no hand in this model")
        q = np.asarray(q, dtype=np.float64)
        if q.shape != (len(JOINT_NAMES),):
            raise ValueError(f"hand targets need {len(JOINT_NAMES)} values in JOINT_NAMES order, got {q.shape}")
        lo, hi = self.model.actuator_ctrlrange[a.hand_actuators].T
        self.data.ctrl[a.hand_actuators] = np.clip(q, lo, hi)

    def site_pose(self, site: int) -> tuple[np.ndarray, np.ndarray]:
        """World position (3,) and quaternion (w, x, y, z) of a site (after the last step/forward)."""
        quat = np.empty(4)
        self._mj.mju_mat2Quat(quat, self.data.site_xmat[site])
        return self.data.site_xpos[site].copy(), quat

    def flange_pose(self, side: Side) -> tuple[np.ndarray, np.ndarray]:
        return self.site_pose(self.arm(side).flange_site)

    def control_pose(self, side: Side) -> tuple[np.ndarray, np.ndarray]:
        """Pose of the frame the operator's wrist drives (the hand's wrist pivot; the flange without a hand)."""
        return self.site_pose(self.arm(side).control_site)

    def step(self, n: int = 1) -> None:
        self._mj.mj_step(self.model, self.data, nstep=n)

    def forward(self) -> None:
        self._mj.mj_forward(self.model, self.data)


def platform_mjcf_path(name: str) -> Path:
    """The shipped MJCF of a platform (``models/arms/<name>.xml``)."""
    from orca.paths import models_dir

    platform = get_platform(name)
    path = models_dir() / "arms" / f"{platform.name}.xml"
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: regenerate the arm models with python -m orca.arm.generate")
    return path
