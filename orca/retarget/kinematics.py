"""Forward kinematics and analytic Jacobians of the hand's keypoints, from the project's URDF.

yourdfpy parses the URDF once; after that everything is numpy on precomputed arrays, batched over any leading
dimensions of ``q`` (one frame for teleop, thousands for tests and offline conversion).  Positions are expressed
in the ``palm`` link frame, so the wrist joint drops out of the finger kinematics: the retargeter solves the 16
finger joints against palm-relative key vectors and sets the wrist separately.

Why not pinocchio or yourdfpy's own FK: both evaluate one configuration at a time through Python objects; a
retargeter evaluates FK and Jacobian several times per frame, so per-call overhead is the budget.  The finger
joints form five chains below the palm; they are evaluated level by level, every level one batched ``matmul``
across all chains (padded to the longest with motionless levels), and the Jacobian column of joint ``j`` at
keypoint ``p`` is the textbook ``ω_j × (p − o_j)`` (revolute axis ``ω_j`` through origin ``o_j``), gathered for
all (keypoint, joint) pairs at once.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from orca.core.joints import FINGERS, JOINT_INDEX, JOINT_NAMES, JOINT_SITES, NUM_JOINTS, PALM_SITE, TIP_SITES, Side
from orca.errors import OrcaError

#: Keypoints the retargeter and the metrics use: the palm origin, every joint site and every fingertip.
DEFAULT_KEYPOINTS: tuple[str, ...] = (
    (PALM_SITE,) + tuple(JOINT_SITES[j] for j in JOINT_NAMES) + tuple(TIP_SITES[f] for f in FINGERS)
)
#: ``w @ _SKEW`` is skew(w) flattened: the cross-product matrix of each row of w
_SKEW = np.array(
    [[0, 0, 0, 0, 0, -1, 0, 1, 0], [0, 0, 1, 0, 0, 0, -1, 0, 0], [0, -1, 0, 1, 0, 0, 0, 0, 0]], dtype=np.float64
)
_SKEW_T = _SKEW.reshape(3, 3, 3).transpose(0, 2, 1).reshape(3, 9)
_WRIST = JOINT_INDEX["wrist"]


def _skew(a: np.ndarray) -> np.ndarray:
    x, y, z = a
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _rot(axis: np.ndarray, angle: float) -> np.ndarray:
    k = _skew(axis)
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)


@dataclass(frozen=True)
class _Chains:
    """Joint chains in a (level, chain) layout.  A level's transform is ``a + sin q · b + (1 − cos q) · c``
    (Rodrigues' formula with the joint origin folded in)."""

    a: np.ndarray  # (D, C, 4, 4) joint origin [R_o | o] (level 0 includes the palm <- chain-root transform)
    b: np.ndarray  # (D, C, 4, 4) [R_o K | 0]   (K = skew(axis))
    c: np.ndarray  # (D, C, 4, 4) [R_o K K | 0]
    axis: np.ndarray  # (D, C, 3, 1) joint axis in the joint frame (0 on pads)
    qidx: np.ndarray  # (D, C) joint index into q extended by one constant zero (pads)


class HandKinematics:
    """Keypoint positions (palm frame, m) and their Jacobians w.r.t. the 17 canonical joints.

    ``q`` is ``(..., 17)`` in :data:`orca.core.joints.JOINT_NAMES` order (radians); the wrist column of every
    Jacobian is zero because all keypoints are palm-relative.
    """

    def __init__(
        self,
        chains: _Chains,
        kp_chain: np.ndarray,
        kp_level: np.ndarray,
        kp_offset: np.ndarray,
        fixed_points: dict[int, np.ndarray],
        pairs: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray],
        keypoint_names: tuple[str, ...],
        lower: np.ndarray,
        upper: np.ndarray,
        forearm_direction: np.ndarray,
        wrist_axis: np.ndarray,
        name: str,
    ) -> None:
        self._ch = chains
        self._kp_chain = kp_chain
        self._kp_level = kp_level
        self._kp_offset = np.concatenate([kp_offset, np.ones((len(kp_offset), 1))], axis=1)[..., None]
        self._fixed_idx = np.array(sorted(fixed_points), dtype=np.intp)
        self._fixed_pos = np.array([fixed_points[i] for i in sorted(fixed_points)]).reshape(-1, 3)
        self._pk, self._pc, self._pm, self._pq = pairs
        self.keypoint_names = keypoint_names
        self.keypoint_index = {n: i for i, n in enumerate(keypoint_names)}
        self.lower = lower
        self.upper = upper
        #: unit vector, palm frame: from the robot's forearm towards the wrist pivot, at wrist = 0
        self.forearm_direction = forearm_direction
        #: unit vector, palm frame: the wrist joint's axis (positive angle = right-hand rule about it)
        self.wrist_axis = wrist_axis
        self.name = name

    @property
    def num_keypoints(self) -> int:
        return len(self.keypoint_names)

    # --- construction -------------------------------------------------------------------------------------
    @classmethod
    def from_urdf(cls, path: str | Path, keypoints: Sequence[str] = DEFAULT_KEYPOINTS) -> HandKinematics:
        """Parse ``path`` (a URDF whose movable joints are named exactly as :data:`JOINT_NAMES`)."""
        import yourdfpy  # parse-time only: keeps ``import orca.retarget`` light

        path = Path(path)
        if not path.is_file():
            raise OrcaError(f"no URDF at {path}: build the hand models (orca.sim.models) or pass an existing file")
        urdf = yourdfpy.URDF.load(
            str(path), build_scene_graph=False, build_collision_scene_graph=False, load_meshes=False
        )
        return cls._from_robot(urdf.robot, tuple(keypoints), name=path.stem)

    @classmethod
    def _from_robot(cls, robot, keypoints: tuple[str, ...], name: str) -> HandKinematics:
        joint_of = {j.child: j for j in robot.joints}  # child link -> the joint that moves it
        links = {lk.name for lk in robot.links}
        movable = {j.name: j for j in robot.joints if j.type in ("revolute", "continuous")}
        bad_type = [j.name for j in robot.joints if j.type not in ("revolute", "continuous", "fixed")]
        if bad_type:
            raise OrcaError(f"URDF {name}: joints {bad_type} are neither revolute nor fixed: the hand has no others")
        missing_j = [j for j in JOINT_NAMES if j not in movable]
        extra_j = [j for j in movable if j not in JOINT_INDEX]
        if missing_j or extra_j:
            raise OrcaError(
                f"URDF {name}: movable joints must be exactly orca.core.joints.JOINT_NAMES "
                f"(missing {missing_j}, unexpected {extra_j}): regenerate the model"
            )
        missing_l = [k for k in (*keypoints, PALM_SITE) if k not in links]
        if missing_l:
            raise OrcaError(f"URDF {name}: links {sorted(set(missing_l))} are missing: regenerate the model")

        def path_to(link: str) -> list:
            out = []
            while link in joint_of:
                out.append(joint_of[link])
                link = joint_of[link].parent
            return out[::-1]

        def origin(j) -> np.ndarray:
            return np.eye(4) if j.origin is None else np.asarray(j.origin, dtype=np.float64)

        def axis(j) -> np.ndarray:
            a = np.asarray(j.axis if j.axis is not None else (1.0, 0.0, 0.0), dtype=np.float64)
            return a / np.linalg.norm(a)

        def pose(path: list, angles: dict[str, float]) -> np.ndarray:
            t = np.eye(4)
            for j in path:
                t = t @ origin(j)
                if j.type != "fixed":
                    t[:3, :3] = t[:3, :3] @ _rot(axis(j), angles.get(j.name, 0.0))
            return t

        palm_path = path_to(PALM_SITE)
        # The chains' root: the child of the last movable joint above the palm (the carpals, below the wrist).
        # Joints above it (the wrist) do not move keypoints relative to the palm.
        last = max((i for i, j in enumerate(palm_path) if j.type != "fixed"), default=-1)
        root_link = palm_path[last].child if last >= 0 else (palm_path[0].parent if palm_path else PALM_SITE)
        t_palm_root = np.linalg.inv(pose(palm_path[last + 1 :], {}))

        # Walk each keypoint's path below the root: movable joints become chain nodes, fixed ones fold into
        # the next node's origin (or the keypoint's offset).
        node_of_joint: dict[str, int] = {}
        node_parent: list[int] = [-1]  # node 0 = the root link
        node_q: list[int] = [-1]
        node_origin: list[np.ndarray] = [np.eye(4)]
        node_axis: list[np.ndarray] = [np.zeros(3)]
        kp_node: list[int] = []
        kp_off: list[np.ndarray] = []
        above_root: list[str] = []
        for kp in keypoints:
            p = path_to(kp)
            if kp != root_link and root_link not in [j.parent for j in p]:
                above_root.append(kp)  # e.g. a wrist site on the forearm side; checked below
                kp_node.append(-1)
                kp_off.append(np.zeros(3))
                continue
            start = next((i for i, j in enumerate(p) if j.parent == root_link), len(p))
            parent, acc = 0, np.eye(4)
            for j in p[start:]:
                acc = acc @ origin(j)
                if j.type == "fixed":
                    continue
                if j.name not in node_of_joint:
                    node_of_joint[j.name] = len(node_parent)
                    node_parent.append(parent)
                    node_q.append(JOINT_INDEX[j.name])
                    node_origin.append(acc)
                    node_axis.append(axis(j))
                parent, acc = node_of_joint[j.name], np.eye(4)
            kp_node.append(parent)
            kp_off.append(acc[:3, 3].copy())

        # Chains (one per finger), padded to the longest with motionless identity levels.
        children: dict[int, list[int]] = {}
        for i in range(1, len(node_parent)):
            children.setdefault(node_parent[i], []).append(i)
        if any(n != 0 and len(ch) > 1 for n, ch in children.items()):
            raise OrcaError(
                f"URDF {name}: the finger joints must form chains, but a joint has several movable children"
            )
        chains: list[list[int]] = []
        for first in children.get(0, []):
            chain = [first]
            while chain[-1] in children:
                chain.append(children[chain[-1]][0])
            chains.append(chain)
        if not chains:
            raise OrcaError(f"URDF {name}: no finger joint lies below the palm: is the palm link on the forearm?")
        n_c, n_d = len(chains), max(len(c) for c in chains)
        a = np.tile(np.eye(4), (n_d, n_c, 1, 1))
        b = np.zeros((n_d, n_c, 4, 4))
        c = np.zeros((n_d, n_c, 4, 4))
        ax = np.zeros((n_d, n_c, 3, 1))
        qidx = np.full((n_d, n_c), NUM_JOINTS, dtype=np.intp)  # pads read a constant zero angle
        where: dict[int, tuple[int, int]] = {}
        for ci, chain in enumerate(chains):
            for li, node in enumerate(chain):
                ro, to = node_origin[node][:3, :3], node_origin[node][:3, 3]
                if li == 0:  # fold the palm <- root transform into the first level
                    ro, to = t_palm_root[:3, :3] @ ro, t_palm_root[:3, :3] @ to + t_palm_root[:3, 3]
                kk = _skew(node_axis[node])
                a[li, ci, :3, :3], a[li, ci, :3, 3] = ro, to
                b[li, ci, :3, :3], c[li, ci, :3, :3] = ro @ kk, ro @ kk @ kk
                ax[li, ci, :, 0] = node_axis[node]
                qidx[li, ci] = node_q[node]
                where[node] = (ci, li)

        kp_chain, kp_level, kp_offset = [], [], []
        fixed: dict[int, np.ndarray] = {}
        pk, pc, pm, pq = [], [], [], []
        for ki, n in enumerate(kp_node):
            if n <= 0:  # on the root link (n == 0) or above it (n == -1, resolved below): constant in the palm
                if n == 0:
                    fixed[ki] = t_palm_root[:3, :3] @ kp_off[ki] + t_palm_root[:3, 3]
                kp_chain.append(0)
                kp_level.append(0)
                kp_offset.append(np.zeros(3))
                continue
            ci, li = where[n]
            kp_chain.append(ci)
            kp_level.append(li)
            kp_offset.append(kp_off[ki])
            for m in range(li + 1):
                pk.append(ki)
                pc.append(ci)
                pm.append(m)
                pq.append(qidx[m, ci])
        for kp in above_root:
            # Fixed in the palm frame only if it sits on the wrist axis; check by turning the wrist.
            pts = []
            for angle in (-0.5, 0.0, 0.5):
                t = np.linalg.inv(pose(palm_path, {"wrist": angle})) @ pose(path_to(kp), {"wrist": angle})
                pts.append(t[:3, 3])
            spread = max(float(np.linalg.norm(x - pts[1])) for x in pts)
            if spread > 1e-6:
                raise OrcaError(
                    f"URDF {name}: keypoint {kp} moves {spread * 1e3:.1f} mm relative to the palm as the wrist turns:"
                    " attach it below the wrist joint"
                )
            fixed[keypoints.index(kp)] = pts[1]

        def ii(v: list) -> np.ndarray:
            return np.array(v, dtype=np.intp)

        lower = np.array([movable[j].limit.lower for j in JOINT_NAMES], dtype=np.float64)
        upper = np.array([movable[j].limit.upper for j in JOINT_NAMES], dtype=np.float64)

        # Wrist geometry (palm frame): the wrist axis, and the forearm direction = root origin -> wrist pivot.
        wrist = movable["wrist"]
        t_base_pivot = pose(path_to(wrist.child), {})
        t_base_palm = pose(palm_path, {})
        r_palm_base = t_base_palm[:3, :3].T
        forearm = r_palm_base @ t_base_pivot[:3, 3]
        nf = float(np.linalg.norm(forearm))
        if nf < 1e-6:
            raise OrcaError(f"URDF {name}: the wrist pivot sits at the root origin, so the forearm has no direction")
        wrist_axis = r_palm_base @ (t_base_pivot[:3, :3] @ axis(wrist))

        return cls(
            _Chains(a, b, c, ax, qidx),
            ii(kp_chain),
            ii(kp_level),
            np.array(kp_offset),
            fixed,
            (ii(pk), ii(pc), ii(pm), ii(pq)),
            keypoints,
            lower,
            upper,
            forearm / nf,
            wrist_axis / np.linalg.norm(wrist_axis),
            name,
        )

    # --- evaluation ---------------------------------------------------------------------------------------
    def _frames(self, q: np.ndarray, qe: np.ndarray | None = None, out: np.ndarray | None = None) -> np.ndarray:
        """Homogeneous pose (..., D, C, 4, 4) of every chain level in the palm frame."""
        ch = self._ch
        if qe is None:
            qe = np.concatenate([q, np.zeros(q.shape[:-1] + (1,))], axis=-1)
        else:
            qe[:NUM_JOINTS] = q
        ang = qe[..., ch.qidx]
        m = ch.a + np.sin(ang)[..., None, None] * ch.b + (1.0 - np.cos(ang))[..., None, None] * ch.c
        if out is None:
            out = np.empty_like(m)
        out[..., 0, :, :, :] = m[..., 0, :, :, :]
        for d in range(1, m.shape[-4]):
            np.matmul(out[..., d - 1, :, :, :], m[..., d, :, :, :], out=out[..., d, :, :, :])
        return out

    def _points(self, t: np.ndarray) -> np.ndarray:
        p = (t[..., self._kp_level, self._kp_chain, :3, :] @ self._kp_offset)[..., 0]
        if len(self._fixed_idx):
            p[..., self._fixed_idx, :] = self._fixed_pos
        return p

    def _columns(self, t: np.ndarray, p: np.ndarray) -> np.ndarray:
        """Jacobian column ``ω × (p − o)`` (..., n_pairs, 3) of every (keypoint, ancestor joint) pair."""
        pm, pc = self._pm, self._pc
        w = (t[..., :3, :3] @ self._ch.axis)[..., 0]  # joint axes in the palm frame
        skew = (w @ _SKEW).reshape(w.shape[:-1] + (3, 3))
        lever = p[..., self._pk, :] - t[..., :3, 3][..., pm, pc, :]
        return (skew[..., pm, pc, :, :] @ lever[..., None])[..., 0]

    def fk(self, q: np.ndarray) -> np.ndarray:
        """Keypoint positions (..., K, 3) in the palm frame for joint positions ``q`` (..., 17)."""
        return self._points(self._frames(self._check(q)))

    def fk_jac(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions (..., K, 3) and Jacobians (..., K, 3, 17): ``J[..., k, :, j] = ∂p_k/∂q_j``."""
        q = self._check(q)
        t = self._frames(q)
        p = self._points(t)
        cols = self._columns(t, p)
        jac = np.zeros(q.shape[:-1] + (self.num_keypoints, 3, NUM_JOINTS))
        if q.ndim == 1:
            jac[self._pk, :, self._pq] = cols
        else:  # advanced indices split by a slice move to the front
            jac[..., self._pk, :, self._pq] = np.moveaxis(cols, -2, 0)
        return p, jac

    def linear_map(self, g: np.ndarray, columns: Sequence[int]) -> LinearMap:
        """A fast evaluator of ``y = g @ p(q)`` and its Jacobian for one configuration at a time."""
        return LinearMap(self, g, columns)

    @staticmethod
    def _check(q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=np.float64)
        if q.shape[-1:] != (NUM_JOINTS,):
            raise ValueError(f"q must end in {NUM_JOINTS} joint values (canonical order), got shape {q.shape}")
        return q

    # --- helpers ------------------------------------------------------------------------------------------
    def index(self, names: Sequence[str]) -> np.ndarray:
        """Keypoint indices of ``names``."""
        try:
            return np.array([self.keypoint_index[n] for n in names], dtype=np.intp)
        except KeyError as e:
            raise KeyError(f"unknown keypoint {e.args[0]!r}: known are {', '.join(self.keypoint_names)}") from None

    def clip(self, q: np.ndarray) -> np.ndarray:
        """``q`` clipped into the URDF's joint limits."""
        return np.clip(q, self.lower, self.upper)

    def wrist_angle_for_forearm(self, forearm_palm: np.ndarray) -> float:
        """Wrist angle that best points the robot's forearm along ``forearm_palm`` (a direction in the palm frame,
        from the elbow towards the wrist).

        As the wrist turns by ``θ`` the palm turns by ``θ`` about the wrist axis, so the forearm, seen from the
        palm, turns by ``−θ``: the best ``θ`` is minus the signed angle from the robot's forearm direction to
        the wanted one, both projected onto the plane normal to the axis, clipped to the wrist's limits.
        """
        a = self.wrist_axis
        f0 = self.forearm_direction - a * float(a @ self.forearm_direction)
        f1 = np.asarray(forearm_palm, dtype=np.float64)
        f1 = f1 - a * float(a @ f1)
        lo, hi = self.lower[_WRIST], self.upper[_WRIST]
        if np.linalg.norm(f1) < 1e-9 or np.linalg.norm(f0) < 1e-9:
            return float(np.clip(0.0, lo, hi))
        ang = float(np.arctan2(a @ np.cross(f0, f1), f0 @ f1))
        return float(np.clip(-ang, lo, hi))


class LinearMap:
    """``y = G p(q)`` (R, 3) for a constant (R, K) matrix ``G`` over the keypoints, and ``∂y/∂q`` for the chosen
    joint columns, laid out as ``A`` (n_cols, R·3) with ``A[j, 3r + c] = ∂y[r, c]/∂q[columns[j]]``.

    This is the objective's inner loop, so it is specialised: one configuration, buffers owned by the map (one map
    per retargeter, not shared between threads), and no keypoint Jacobian in between.  For the joint at node n
    (axis ω_n through o_n) the column of row r is ``Σ_k G_rk [k below n] ω_n × (p_k − o_n) =
    ω_n × (P_nr − c_nr o_n)`` with ``P_nr = Σ_k G_rk [k below n] p_k`` (one constant matrix product for all n, r)
    and ``c_nr = Σ_k G_rk [k below n]`` (a constant): one batched cross product gives all of ``A``.
    """

    def __init__(self, kin: HandKinematics, g: np.ndarray, columns: Sequence[int]) -> None:
        g = np.asarray(g, dtype=np.float64)
        if g.ndim != 2 or g.shape[1] != kin.num_keypoints:
            raise ValueError(f"G must be (rows, {kin.num_keypoints}), got {g.shape}")
        if len(kin._fixed_idx):
            g_fixed = g[:, kin._fixed_idx]
            self._const = g_fixed @ kin._fixed_pos  # fixed keypoints contribute a constant to y
        else:
            self._const = None
        self.kin = kin
        self.g = g
        cols = [int(c) for c in columns]
        n_rows = g.shape[0]
        node_of = {int(q): (int(m), int(c)) for q, m, c in zip(kin._pq, kin._pm, kin._pc, strict=True)}
        # Columns of joints no keypoint depends on stay zero: give them a dummy node and a zero mask.
        lv = np.array([node_of.get(c, (0, 0))[0] for c in cols], dtype=np.intp)
        ch = np.array([node_of.get(c, (0, 0))[1] for c in cols], dtype=np.intp)
        below = np.zeros((len(cols), kin.num_keypoints))
        for k, q in zip(kin._pk, kin._pq, strict=True):
            if int(q) in cols:
                below[cols.index(int(q)), k] = 1.0
        self._mask_g = (below[:, None, :] * g[None, :, :]).reshape(len(cols) * n_rows, kin.num_keypoints)
        self._c = (below[:, None, :] * g[None, :, :]).sum(axis=2)[..., None]  # (n_cols, R, 1)
        self._lv, self._ch = lv, ch
        self._axis = kin._ch.axis[lv, ch]  # (n_cols, 3, 1)
        self.shape = (len(cols), n_rows * 3)
        self._rows = n_rows
        self._qe = np.zeros(NUM_JOINTS + 1)
        d, c = kin._ch.qidx.shape
        self._t = np.empty((d, c, 4, 4))
        self(np.zeros(NUM_JOINTS))

    @property
    def last_points(self) -> np.ndarray:
        """Keypoint positions (K, 3) at the configuration of the last call."""
        return self._p

    def __call__(self, q: np.ndarray) -> np.ndarray:
        """``y`` at ``q`` (17,); remembers the frames so :meth:`jacobian` can follow at little cost."""
        kin = self.kin
        t = kin._frames(q, self._qe, self._t)
        self._p = p = (t[kin._kp_level, kin._kp_chain, :3, :] @ kin._kp_offset)[..., 0]
        y = self.g @ p
        if self._const is not None:
            y = y - self.g[:, kin._fixed_idx] @ p[kin._fixed_idx] + self._const
        return y

    def jacobian(self) -> np.ndarray:
        """``A`` (n_cols, R·3) at the configuration of the last call."""
        tn = self._t[self._lv, self._ch]  # (n_cols, 4, 4)
        w = (tn[:, :3, :3] @ self._axis)[..., 0]
        skew_t = (w @ _SKEW_T).reshape(-1, 3, 3)  # skew(ω)ᵀ, so that Q @ skew(ω)ᵀ = ω × Q row-wise
        big_p = (self._mask_g @ self._p).reshape(self.shape[0], self._rows, 3)
        return ((big_p - self._c * tn[:, None, :3, 3]) @ skew_t).reshape(self.shape)


def load_kinematics(
    side: Side = "right", urdf: str | Path | None = None, keypoints: Sequence[str] = DEFAULT_KEYPOINTS
) -> HandKinematics:
    """The kinematics of the shipped hand model for ``side`` (or of ``urdf``), parsed once per process."""
    if urdf is None:
        from orca.sim.models import hand_urdf_path

        urdf = hand_urdf_path(side)
    key = (str(Path(urdf).resolve()), tuple(keypoints))
    kin = _CACHE.get(key)
    if kin is None:
        kin = _CACHE[key] = HandKinematics.from_urdf(key[0], keypoints)
    return kin


_CACHE: dict[tuple[str, tuple[str, ...]], HandKinematics] = {}
