"""The key-vector objective: what "the robot hand looks like the human hand" means, as a robust least squares.

Targets are built from the human landmarks (wrist frame) and the robot's own geometry:

* **Key vectors** (palm-relative positions): each finger's PIP joint and tip, the thumb's MCP, IP and tip.  With
  ``scaling="global"`` (the default) a target is the robot's wrist plus the human's wrist → landmark vector times
  one ratio, robot hand length / human hand length (what dex-retargeting's vector optimizer does; it measured
  best on the real frames).  With ``scaling="segment"`` it is the robot's knuckle plus the human's bones, each
  rescaled to the robot's bone length (every human bone keeps its direction, takes the robot's length), which
  keeps a hand of very different proportions reachable; the thumb's chain then starts at the robot's abduction
  joint (the human CMC's counterpart; it swings with ``thumb_cmc``, so those three targets are relative to it: the
  robot's metacarpal, abd → MCP, is rigid, the CMC → MCP distance is not).
* **Fingertip directions**: the distal segment's direction (robot PIP→tip vs human PIP→tip; thumb IP→tip), times
  a lever length so its residual is in metres like the others.  The robot's distal segment is rigid, so
  ``lever · (v/|v| − û)`` is linear in the keypoints (``|v|`` is a constant).
* **Pinch relations**: the thumb-tip → fingertip vector of each finger.  Far apart its target is the one the key
  vectors imply; as the human's thumb closes on a finger (distance from ``pinch_d2`` down to ``pinch_d1``) the
  target blends to the human's *unscaled* vector and its weight rises from ``pinch_far`` to ``pinch_near``:
  contact is contact whatever the hand sizes, so an "OK" sign stays closed on the robot (orca_core #82).

Every block ``b`` is a 3-vector residual ``r_b`` costing ``w_b · huber(|r_b|)``: quadratic below
``huber_delta`` (precise where the robot can follow), linear above (an unreachable target — the human thumb lying
flat in the palm plane, which the Orcahand's thumb cannot — does not drag the whole hand).  A smoothness term
``(λ/2)‖q − q_prev‖²`` ties consecutive frames.  All residuals are linear maps of the robot keypoints, so one
matrix ``G`` turns keypoints into residuals and the keypoint Jacobians into the residual Jacobian
(:class:`~orca.retarget.kinematics.LinearMap`); the solver gets the cost, the exact gradient and the
Gauss-Newton Hessian of Huber as iteratively re-weighted least squares — no autograd anywhere.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from orca.core.frames import wrist_frame_rotation
from orca.core.joints import FINGERS, JOINT_SITES, NUM_JOINTS, TIP_SITES
from orca.retarget.kinematics import HandKinematics
from orca.retarget.normalise import HUMAN_BONES

#: human landmark indices of each finger's chain (base, PIP/MCP, DIP/IP, tip)
HUMAN_CHAIN: dict[str, tuple[int, int, int, int]] = {
    "thumb": (1, 2, 3, 4),
    "index": (5, 6, 7, 8),
    "middle": (9, 10, 11, 12),
    "ring": (13, 14, 15, 16),
    "pinky": (17, 18, 19, 20),
}
_BONE = {pair: i for i, pair in enumerate(HUMAN_BONES)}
_OTHER = FINGERS[1:]

#: residual blocks, in order: 11 key vectors, 5 directions, 4 pinches
BLOCK_NAMES: tuple[str, ...] = (
    "thumb_mcp", "thumb_ip", "thumb_tip",
    *[f"{f}_{k}" for f in _OTHER for k in ("pip", "tip")],
    *[f"{f}_direction" for f in FINGERS],
    *[f"pinch_{f}" for f in _OTHER],
)  # fmt: skip
N_POS, N_DIR, N_PINCH = 11, 5, 4
POS, DIR, PINCH = slice(0, N_POS), slice(N_POS, N_POS + N_DIR), slice(N_POS + N_DIR, N_POS + N_DIR + N_PINCH)
#: rows of the position blocks that are fingertips (thumb first)
TIP_ROWS = np.array([2, 4, 6, 8, 10])


def objective_keypoints() -> tuple[str, ...]:
    """The robot keypoints the objective reads: its 11 position blocks in order, then the thumb's chain root."""
    return (
        JOINT_SITES["thumb_mcp"], JOINT_SITES["thumb_dip"], TIP_SITES["thumb"],
        *[s for f in _OTHER for s in (JOINT_SITES[f"{f}_pip"], TIP_SITES[f])],
        THUMB_ROOT,
    )  # fmt: skip


#: the robot keypoint the thumb's targets hang from (the human CMC landmark's counterpart)
THUMB_ROOT = JOINT_SITES["thumb_abd"]
_THUMB_ROOT_INDEX = N_POS


@dataclass(frozen=True)
class ObjectiveWeights:
    """Weights and scales of the objective (see the module docstring); lengths in metres."""

    tip: float = 1.0
    intermediate: float = 0.5
    thumb_mcp: float = 0.1
    direction: float = 0.5
    direction_lever: float = 0.05
    pinch_far: float = 0.5
    pinch_near: float = 10.0
    pinch_d1: float = 0.02
    pinch_d2: float = 0.05
    huber_delta: float = 0.02
    smoothness: float = 1e-4
    #: a whisper of pull towards the neutral pose: settles joints the targets leave undetermined
    regularisation: float = 1e-7


class RobotGeometry:
    """The robot-side constants: wrist-frame alignment, knuckle anchors, segment lengths, landmark posing."""

    def __init__(self, full: HandKinematics, side: str) -> None:
        self.kin = full
        self.side = side
        at = dict(zip(full.keypoint_names, full.fk(np.zeros(NUM_JOINTS)), strict=True))
        # Knuckles: the MCP sites with every abduction at zero.  They are fixed in the palm (the MCP sites
        # themselves swing ~19 mm sideways as a finger abducts), so the wrist frame built on them is too.
        self.wrist = at[JOINT_SITES["wrist"]]
        self.knuckle = {f: at[JOINT_SITES[f"{f}_mcp"]] for f in _OTHER}
        pseudo = np.zeros((21, 3))
        pseudo[0] = self.wrist
        for f in _OTHER:
            pseudo[HUMAN_CHAIN[f][0]] = self.knuckle[f]
        #: columns = the canonical wrist frame's axes in palm coordinates: x_palm = wrist + R @ x_wrist
        self.rotation = wrist_frame_rotation(pseudo, side)
        self.anchor = {"thumb": np.zeros(3), **self.knuckle}  # thumb targets are relative to its chain root
        chain = {
            "thumb": [THUMB_ROOT, JOINT_SITES["thumb_mcp"], JOINT_SITES["thumb_dip"], TIP_SITES["thumb"]],
            **{f: [JOINT_SITES[f"{f}_mcp"], JOINT_SITES[f"{f}_pip"], TIP_SITES[f]] for f in _OTHER},
        }
        #: robot segment lengths along each chain (thumb: 3, fingers: 2), zero pose
        self.segments = {
            f: np.linalg.norm(np.diff([at[n] for n in names], axis=0), axis=1) for f, names in chain.items()
        }

    @property
    def hand_length(self) -> float:
        """Wrist → middle knuckle → PIP → tip along the robot's straight middle finger (m)."""
        return float(np.linalg.norm(self.knuckle["middle"] - self.wrist) + self.segments["middle"].sum())

    def default_bones(self) -> np.ndarray:
        """Human bone lengths that make every scale factor 1 (calibration off): the robot's own segments."""
        out = np.zeros(len(HUMAN_BONES))
        out[_BONE[(0, 9)]] = float(np.linalg.norm(self.knuckle["middle"] - self.wrist))
        for f, (a, b, c, d) in HUMAN_CHAIN.items():
            seg = self.segments[f]
            if f == "thumb":
                out[_BONE[(a, b)]], out[_BONE[(b, c)]], out[_BONE[(c, d)]] = seg
            else:
                out[_BONE[(a, b)]] = seg[0]
                out[_BONE[(b, c)]] = out[_BONE[(c, d)]] = seg[1] / 2
        return out

    def landmarks(self, q: np.ndarray) -> np.ndarray:
        """The robot posed as 21 human landmarks (palm frame), ``(..., 21, 3)`` for ``q`` ``(..., 17)``.

        The correspondence the objective assumes: wrist ↔ wrist site; thumb CMC/MCP/IP/tip ↔ thumb abd/mcp/dip
        sites and tip; finger MCP ↔ knuckle (the MCP site at zero abduction, fixed in the palm); PIP ↔ PIP site;
        DIP ↔ halfway along the distal segment; tip ↔ tip.  Round-trip tests feed these back in.
        """
        full = self.kin
        p = full.fk(q)
        at = {n: p[..., i, :] for i, n in enumerate(full.keypoint_names)}
        out = np.zeros(p.shape[:-2] + (21, 3))
        out[..., 0, :] = at[JOINT_SITES["wrist"]]
        for k, name in ((1, "thumb_abd"), (2, "thumb_mcp"), (3, "thumb_dip")):
            out[..., k, :] = at[JOINT_SITES[name]]
        out[..., 4, :] = at[TIP_SITES["thumb"]]
        for f in _OTHER:
            a, b, c, d = HUMAN_CHAIN[f]
            out[..., a, :] = self.knuckle[f]
            out[..., b, :] = at[JOINT_SITES[f"{f}_pip"]]
            out[..., d, :] = at[TIP_SITES[f]]
            out[..., c, :] = 0.5 * (out[..., b, :] + out[..., d, :])
        return out


class KeyVectorObjective:
    """Cost, gradient and Gauss-Newton Hessian over the 16 finger joints (canonical order without the wrist).

    Use: :meth:`set_bones` once calibrated, :meth:`set_frame` per frame, then the solver calls :meth:`trial`
    (cost at a point) and :meth:`accept` (gradient and Hessian at the last trial point), or :meth:`evaluate`.
    """

    def __init__(
        self,
        kin: HandKinematics,
        geometry: RobotGeometry,
        weights: ObjectiveWeights,
        neutral: np.ndarray,
        scaling: str = "segment",
    ):
        if tuple(kin.keypoint_names) != objective_keypoints():
            raise ValueError("the objective needs a HandKinematics built on objective_keypoints()")
        if scaling not in ("segment", "global"):
            raise ValueError(f"scaling must be 'segment' or 'global', not {scaling!r}")
        self.scaling = scaling
        self.geo = geometry
        self.w = weights
        self.neutral = np.asarray(neutral, dtype=np.float64)[1:].copy()
        n_blocks = N_POS + N_DIR + N_PINCH
        g = np.zeros((n_blocks, N_POS + 1))
        g[POS, POS] = np.eye(N_POS)
        if scaling == "segment":
            g[0:3, _THUMB_ROOT_INDEX] = -1.0  # thumb MCP, IP, tip: relative to the thumb's chain root
        base_rows = [1] + [3 + 2 * i for i in range(4)]  # thumb IP, finger PIPs
        lengths = [geometry.segments["thumb"][2]] + [geometry.segments[f][1] for f in _OTHER]
        for i, (tip, base, length) in enumerate(zip(TIP_ROWS, base_rows, lengths, strict=True)):
            g[N_POS + i, tip] = weights.direction_lever / length
            g[N_POS + i, base] = -weights.direction_lever / length
        for i in range(N_PINCH):
            g[N_POS + N_DIR + i, TIP_ROWS[i + 1]] = 1.0
            g[N_POS + N_DIR + i, TIP_ROWS[0]] = -1.0
        self._map = kin.linear_map(g, columns=range(1, NUM_JOINTS))
        wb = np.empty(n_blocks)
        wb[POS] = weights.intermediate
        wb[0] = weights.thumb_mcp
        wb[TIP_ROWS] = weights.tip
        wb[DIR] = weights.direction
        wb[PINCH] = weights.pinch_far
        self.block_weights = wb
        self.targets = np.zeros((n_blocks, 3))
        self.q_prev = self.neutral.copy()
        self.smoothness = float(weights.smoothness)
        self._reg = float(weights.regularisation)
        self._delta = float(weights.huber_delta)
        self._pinch_slope = 1.0 / (weights.pinch_d2 - weights.pinch_d1)
        self._q = np.zeros(NUM_JOINTS)
        self._implied = np.zeros((N_PINCH, N_POS))  # fingertip − thumb tip from absolute position targets
        self._implied[:, TIP_ROWS[1:]] = np.eye(N_PINCH)
        self._implied[:, TIP_ROWS[0]] = -1.0
        self._anchor = np.zeros((N_POS, 3))
        self.set_bones(geometry.default_bones())
        self.evaluations = 0
        self._last_x: np.ndarray | None = None
        self._last_y: np.ndarray | None = None
        self._set_prior()
        self.pinch_alpha = np.zeros(N_PINCH)
        self.human_pinch = np.full(N_PINCH, np.inf)

    # --- per calibration / per frame ---------------------------------------------------------------------------
    def set_bones(self, bones: np.ndarray) -> None:
        """Human bone lengths (:data:`HUMAN_BONES` order, m): fixes the scale factors."""
        geo = self.geo
        m = np.zeros((N_POS + N_DIR + N_PINCH, 21))  # target = anchor + m[:11] @ human; others: raw vectors
        anchor = np.zeros((N_POS, 3))
        self.global_scale = geo.hand_length / float(
            bones[_BONE[(0, 9)]] + sum(bones[_BONE[b]] for b in ((9, 10), (10, 11), (11, 12)))
        )
        row = 0
        for i, f in enumerate(FINGERS):
            a, b, c, d = HUMAN_CHAIN[f]
            seg = geo.segments[f]
            if f == "thumb":
                steps = [((a, b), seg[0] / bones[_BONE[(a, b)]]), ((b, c), seg[1] / bones[_BONE[(b, c)]]),
                         ((c, d), seg[2] / bones[_BONE[(c, d)]])]  # fmt: skip
            else:
                steps = [((a, b), seg[0] / bones[_BONE[(a, b)]]),
                         ((b, d), seg[1] / (bones[_BONE[(b, c)]] + bones[_BONE[(c, d)]]))]  # fmt: skip
            acc = np.zeros(21)
            for (u, v), k in steps:
                acc[v] += k
                acc[u] -= k
                if self.scaling == "segment":
                    m[row] = acc
                    anchor[row] = geo.anchor[f]
                else:  # the wrist → landmark vector times the robot/human hand length
                    m[row, v], m[row, 0] = self.global_scale, -self.global_scale
                    anchor[row] = geo.wrist
                row += 1
            du, dv = (c, d) if f == "thumb" else (b, d)
            m[N_POS + i, dv], m[N_POS + i, du] = 1.0, -1.0
        for i, tip in enumerate((8, 12, 16, 20)):
            m[N_POS + N_DIR + i, tip], m[N_POS + N_DIR + i, 4] = 1.0, -1.0
        self._human_map = m
        self._anchor = anchor
        self.bones = np.asarray(bones, dtype=np.float64).copy()

    def set_frame(self, local: np.ndarray, q_prev: np.ndarray | None = None) -> None:
        """Targets from human landmarks ``local`` (21, 3) in the wrist frame."""
        w = self.w
        z = (self._human_map @ local) @ self.geo.rotation.T  # palm orientation
        pos = self._anchor + z[POS]
        t = self.targets
        t[POS] = pos
        if self.scaling == "segment":
            root = self._map.last_points[_THUMB_ROOT_INDEX]  # the thumb root at the warm start (implied pinch)
            pos = pos.copy()
            pos[0:3] += root
        tail = z[N_POS:]  # direction and pinch rows: one norm computation for both
        norms = np.sqrt(np.einsum("ij,ij->i", tail, tail))
        t[DIR] = z[DIR] * (w.direction_lever / np.maximum(norms[:N_DIR], 1e-9))[:, None]
        raw = z[PINCH]
        dist = norms[N_DIR:]
        alpha = np.minimum(np.maximum((w.pinch_d2 - dist) * self._pinch_slope, 0.0), 1.0)
        implied = self._implied @ pos
        t[PINCH] = implied + alpha[:, None] * (raw - implied)
        self.block_weights[PINCH] = w.pinch_far + alpha * (w.pinch_near - w.pinch_far)
        self.pinch_alpha = alpha
        self.human_pinch = dist
        if q_prev is not None:
            self.q_prev = np.array(q_prev[-16:], dtype=np.float64)
            self._centre = (self.smoothness * self.q_prev + self._reg_neutral) * self._inv_stiffness

    # --- evaluation ------------------------------------------------------------------------------------------
    def start(self, x: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
        """:meth:`evaluate` at a frame's warm start.  The warm start is the previous frame's solution, the last
        point the kinematics were evaluated at: only the targets changed, so no FK runs."""
        if self._last_x is not None and self._last_y is not None and np.array_equal(self._last_x, x):
            cost = self._cost(x, self._last_y - self.targets)
        else:
            cost = self.trial(x)
        g, h = self.accept()
        return cost, g, h

    def trial(self, x: np.ndarray) -> float:
        """The cost at finger joints ``x`` (16,); remembered for :meth:`accept`."""
        self._q[1:] = x
        y = self._map(self._q)
        self._last_x, self._last_y = x, y
        return self._cost(x, y - self.targets)

    def _cost(self, x: np.ndarray, r: np.ndarray) -> float:
        e = np.sqrt(np.einsum("ij,ij->i", r, r))
        s = np.minimum(e, self._delta)
        d = x - self._centre
        self.evaluations += 1
        self._r, self._e, self._x = r, e, x
        return float(self.block_weights @ (s * (e - 0.5 * s)) + self._half_stiffness * (d @ d))

    def accept(self) -> tuple[np.ndarray, np.ndarray]:
        """(gradient (16,), Gauss-Newton Hessian (16, 16)) at the last :meth:`trial` point."""
        a = self._map.jacobian()  # (16, R*3)
        omega = self.block_weights * np.minimum(1.0, self._delta / (self._e + 1e-300))
        aw = a * np.repeat(omega, 3)
        grad = aw @ self._r.reshape(-1)
        hess = aw @ a.T
        grad += self._stiffness * (self._x - self._centre)
        hess.flat[:: hess.shape[0] + 1] += self._stiffness
        return grad, hess

    def evaluate(self, x: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
        """(cost, gradient, Hessian) at ``x``: :meth:`trial` then :meth:`accept`."""
        c = self.trial(x)
        g, h = self.accept()
        return c, g, h

    def cost(self, x: np.ndarray) -> float:
        return self.trial(x)

    def _set_prior(self) -> None:
        # (λ/2)‖x − q_prev‖² + (ρ/2)‖x − neutral‖² = ((λ+ρ)/2)‖x − centre‖² + const
        lam, reg = self.smoothness, self._reg
        self._stiffness = lam + reg
        self._half_stiffness = 0.5 * self._stiffness
        self._inv_stiffness = 1.0 / self._stiffness
        self._reg_neutral = reg * self.neutral
        self._centre = (lam * self.q_prev + self._reg_neutral) * self._inv_stiffness

    def residuals(self, x: np.ndarray) -> np.ndarray:
        """Residual blocks (20, 3) at ``x`` (:data:`BLOCK_NAMES` order), for metrics and debugging."""
        self.trial(x)
        return self._r.copy()
