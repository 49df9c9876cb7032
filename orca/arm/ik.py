"""Damped least-squares IK on MuJoCo Jacobians, with joint limits, a per-step joint-speed limit and a rest posture.

The solver works on a private ``MjData`` of the platform model, so it never disturbs the simulation it serves, and
computes only what the Jacobian needs (``mj_kinematics`` + ``mj_comPos``: no collision, no dynamics).  Each
iteration solves

    dq = Jᵀ (J Jᵀ + λ² I)⁻¹ e  +  (I − J⁺J) k (q_rest − q)

for the 6-D error ``e`` (position, and orientation weighted by ``rot_weight`` metres per radian), with the error
clipped per iteration so the linearisation holds, joints that sit on a limit and are pushed further taken out of
``J`` (an active set, so the others still converge), and the result clipped into the limits minus a margin.
The null-space term keeps a 7-DoF arm near its rest posture instead of drifting along its self-motion.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field


class IKConfig(BaseModel):
    """Solver parameters (SI units)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    damping: float = Field(0.02, gt=0, description="λ of the damped pseudo-inverse (m)")
    rot_weight: float = Field(0.25, ge=0, description="metres of position error one radian of orientation is worth")
    max_iters: int = Field(30, ge=1, description="iterations per solve at most")
    pos_tol: float = Field(5e-4, gt=0, description="stop when the position error is below this (m)")
    rot_tol: float = Field(5e-3, gt=0, description="... and the orientation error below this (rad)")
    max_pos_step: float = Field(0.05, gt=0, description="clip the position error per iteration (m)")
    max_rot_step: float = Field(0.3, gt=0, description="clip the orientation error per iteration (rad)")
    max_joint_step: float = Field(0.25, gt=0, description="largest joint change per iteration (rad)")
    limit_margin: float = Field(0.01, ge=0, description="stay this far inside the joint limits (rad)")
    nullspace_gain: float = Field(0.05, ge=0, description="pull towards the rest posture per iteration (0..1)")


@dataclass(frozen=True)
class IKResult:
    q: np.ndarray
    pos_error: float
    rot_error: float
    iterations: int
    converged: bool


def quat_error(target: np.ndarray, current: np.ndarray) -> np.ndarray:
    """Rotation vector (world frame, rad) that turns ``current`` into ``target`` (both w, x, y, z)."""
    import mujoco

    inv = np.empty(4)
    mujoco.mju_negQuat(inv, current)
    dq = np.empty(4)
    mujoco.mju_mulQuat(dq, target, inv)
    if dq[0] < 0:  # the short way round
        dq = -dq
    vel = np.empty(3)
    mujoco.mju_quat2Vel(vel, dq, 1.0)
    return vel


class DLSIK:
    """IK for one site driven by a set of hinge joints of a MuJoCo model."""

    def __init__(
        self,
        model: Any,
        site: str,
        joints: Sequence[str],
        config: IKConfig | None = None,
        rest: npt.ArrayLike | None = None,
    ) -> None:
        import mujoco

        self._mj = mujoco
        self.model = model
        self.data = mujoco.MjData(model)
        self.config = config or IKConfig()
        self.site_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site)
        if self.site_id < 0:
            raise KeyError(f"the model has no site '{site}'")
        jids = []
        for name in joints:
            jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
            if jid < 0:
                raise KeyError(f"the model has no joint '{name}'")
            if model.jnt_type[jid] != mujoco.mjtJoint.mjJNT_HINGE:
                raise ValueError(f"joint '{name}' is not a hinge: the IK drives hinge joints only")
            jids.append(jid)
        self.joint_names = tuple(joints)
        self.qadr = np.array([model.jnt_qposadr[j] for j in jids])
        self.dadr = np.array([model.jnt_dofadr[j] for j in jids])
        rng = np.array([model.jnt_range[j] for j in jids], dtype=np.float64)
        m = self.config.limit_margin
        self.lower = rng[:, 0] + m
        self.upper = rng[:, 1] - m
        self.rest = np.clip(
            np.asarray(rest if rest is not None else (self.lower + self.upper) / 2, float), self.lower, self.upper
        )
        n = len(jids)
        self._jac = np.zeros((6, model.nv))
        self._j = np.zeros((6, n))
        # per task size (3: position only, 6: full pose): C-contiguous buffers for MuJoCo's Cholesky
        self._chol = {m: np.zeros((m, m)) for m in (3, 6)}
        self._sol = {m: np.zeros(m) for m in (3, 6)}
        self._quat = np.empty(4)

    @property
    def dof(self) -> int:
        return len(self.qadr)

    def set_configuration(self, qpos: np.ndarray) -> None:
        """Copy the full configuration (other joints: hands, other arms) the site pose may depend on."""
        self.data.qpos[:] = qpos

    def forward(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Site position (3,) and orientation quaternion (4,) at arm joints ``q``."""
        mj = self._mj
        self.data.qpos[self.qadr] = q
        mj.mj_kinematics(self.model, self.data)
        quat = np.empty(4)
        mj.mju_mat2Quat(quat, self.data.site_xmat[self.site_id])
        return self.data.site_xpos[self.site_id].copy(), quat

    def solve(
        self,
        target_pos: np.ndarray,
        target_quat: np.ndarray | None,
        q_init: np.ndarray,
        max_iters: int | None = None,
    ) -> IKResult:
        """Joint positions that put the site at ``target_pos`` (and ``target_quat``, unless None), from ``q_init``."""
        mj, cfg, model, data = self._mj, self.config, self.model, self.data
        sid = self.site_id
        q = np.clip(np.asarray(q_init, dtype=np.float64), self.lower, self.upper)
        jac, j, quat = self._jac, self._j, self._quat
        jacp, jacr = jac[:3], jac[3:]
        use_rot = target_quat is not None
        w = cfg.rot_weight
        lam2 = cfg.damping**2
        e = np.zeros(6)
        pos_err = rot_err = np.inf
        iters = 0
        converged = False
        for iters in range(1, (max_iters or cfg.max_iters) + 1):
            data.qpos[self.qadr] = q
            mj.mj_kinematics(model, data)
            e[:3] = target_pos - data.site_xpos[sid]
            pos_err = float(np.linalg.norm(e[:3]))
            if use_rot:
                mj.mju_mat2Quat(quat, data.site_xmat[sid])
                e[3:] = quat_error(target_quat, quat)  # type: ignore[arg-type]
                rot_err = float(np.linalg.norm(e[3:]))
            else:
                rot_err = 0.0
            if pos_err < cfg.pos_tol and rot_err < cfg.rot_tol:
                converged = True
                iters -= 1
                break
            if pos_err > cfg.max_pos_step:
                e[:3] *= cfg.max_pos_step / pos_err
            if rot_err > cfg.max_rot_step:
                e[3:] *= cfg.max_rot_step / rot_err
            mj.mj_comPos(model, data)
            mj.mj_jacSite(model, data, jacp, jacr, sid)
            j[:] = jac[:, self.dadr]
            if use_rot:
                j[3:] *= w
                e[3:] *= w
                rows = slice(0, 6)
            else:
                rows = slice(0, 3)
            dq = self._step(j[rows], e[rows], q, lam2)
            q = np.clip(q + dq, self.lower, self.upper)
        else:
            # out of iterations: report the error at the final q
            data.qpos[self.qadr] = q
            mj.mj_kinematics(model, data)
            pos_err = float(np.linalg.norm(target_pos - data.site_xpos[sid]))
            if use_rot:
                mj.mju_mat2Quat(quat, data.site_xmat[sid])
                rot_err = float(np.linalg.norm(quat_error(target_quat, quat)))  # type: ignore[arg-type]
            converged = pos_err < cfg.pos_tol and rot_err < cfg.rot_tol
        return IKResult(q=q, pos_error=pos_err, rot_error=rot_err, iterations=iters, converged=converged)

    def _step(self, j: np.ndarray, e: np.ndarray, q: np.ndarray, lam2: float) -> np.ndarray:
        """One damped least-squares step with an active set for joints pressed against their limits.

        ``dq = Jᵀ (J Jᵀ + λ² I)⁻¹ e  +  (I − Jᵀ (J Jᵀ + ε I)⁻¹ J) z``: the damped task step, plus the rest-posture
        pull ``z`` projected onto the task's null space with a tiny ε (so the pull cannot leave a steady task
        error the way a λ-damped projection would; ``Jᵀ(JJᵀ+εI)⁻¹J`` stays a contraction even at a singularity).
        Both solves use MuJoCo's Cholesky, cheaper than numpy's for 6×6.
        """
        mj, cfg = self._mj, self.config
        z = cfg.nullspace_gain * (self.rest - q) if cfg.nullspace_gain > 0 else None
        active = None
        dq: np.ndarray = np.zeros(self.dof)
        m = j.shape[0]
        chol, sol = self._chol[m], self._sol[m]
        for _ in range(3):
            ja = j if active is None else j * active
            jjt = ja @ ja.T
            np.copyto(chol, jjt)
            chol.flat[:: m + 1] += lam2
            mj.mju_cholFactor(chol, 0.0)
            mj.mju_cholSolve(sol, chol, e)
            dq = ja.T @ sol
            if z is not None:
                za = z if active is None else z * active
                np.copyto(chol, jjt)
                chol.flat[:: m + 1] += 1e-8
                mj.mju_cholFactor(chol, 0.0)
                mj.mju_cholSolve(sol, chol, ja @ za)
                dq += za - ja.T @ sol
            blocked = ((q <= self.lower + 1e-9) & (dq < 0)) | ((q >= self.upper - 1e-9) & (dq > 0))
            if active is not None:
                blocked &= active
            if not blocked.any():
                break
            active = ~blocked if active is None else active & ~blocked
        if active is not None:
            dq = dq * active
        big = float(np.max(np.abs(dq)))
        if big > cfg.max_joint_step:
            dq *= cfg.max_joint_step / big
        return dq
