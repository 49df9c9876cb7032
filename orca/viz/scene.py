"""The hand as a viewer draws it: the URDF's link tree, its primitive visuals, and joint transforms for a pose.

Viewers (Foxglove's 3D panel, Rerun) compose a tree of parent->child transforms themselves, so what they need is
one transform per URDF joint (origin x rotation about the axis by the joint angle) and the visuals of each link in
its own frame; no forward kinematics is evaluated here.  The rotation is the same Rodrigues formula the
retargeter's kinematics uses (imported from there).  Parsed once per URDF path.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from orca.core.joints import JOINT_INDEX, NUM_JOINTS
from orca.errors import OrcaError
from orca.retarget.kinematics import _skew
from orca.teleop.landmarks import quat_from_matrix


@dataclass(frozen=True)
class Visual:
    """One primitive of a link, in the link's frame: ``kind`` box (``size`` = full extents), cylinder (``size`` =
    (radius, radius, length), along z) or sphere (``size`` = (r, r, r))."""

    link: str
    kind: str
    size: tuple[float, float, float]
    origin: np.ndarray  # 4x4
    rgba: tuple[float, float, float, float]


@dataclass(frozen=True)
class SceneJoint:
    name: str
    parent: str
    child: str
    origin: np.ndarray  # 4x4
    axis: np.ndarray  # unit, in the joint frame
    index: int  # into the canonical joint vector; -1 = fixed


@dataclass(frozen=True)
class Frame:
    """A parent->child transform: translation (m) and unit quaternion (x, y, z, w)."""

    parent: str
    child: str
    translation: tuple[float, float, float]
    rotation: tuple[float, float, float, float]


def _xyzw(m: np.ndarray) -> tuple[float, float, float, float]:
    w, x, y, z = quat_from_matrix(m)
    return float(x), float(y), float(z), float(w)


def _frame(parent: str, child: str, t: np.ndarray) -> Frame:
    return Frame(parent, child, (float(t[0, 3]), float(t[1, 3]), float(t[2, 3])), _xyzw(t[:3, :3]))


class HandScene:
    """The URDF's tree and visuals; :meth:`frames` gives the joint transforms for a canonical joint vector."""

    def __init__(self, root: str, joints: list[SceneJoint], visuals: list[Visual], name: str) -> None:
        self.root = root
        self.joints = joints
        self.visuals = visuals
        self.name = name
        self.links = [root, *(j.child for j in joints)]
        self._fixed = [j for j in joints if j.index < 0]
        self._moving = [j for j in joints if j.index >= 0]
        # batched Rodrigues: R_j(q) = O_j (I + sin q K_j + (1 - cos q) K_j^2), for all movable joints at once
        self._m_origin = np.stack([j.origin for j in self._moving]) if self._moving else np.zeros((0, 4, 4))
        k = np.stack([_skew(j.axis) for j in self._moving]) if self._moving else np.zeros((0, 3, 3))
        self._m_k, self._m_kk = k, k @ k
        self._m_index = np.array([j.index for j in self._moving], dtype=np.intp)
        # links in tree order (parents first), each with its parent's row and its joint (fixed or movable)
        depth = {lk: len(self.link_path(lk)) for lk in self.links}
        self._order = sorted(self.links, key=depth.__getitem__)
        self._row = {lk: i for i, lk in enumerate(self._order)}
        by_child = {j.child: j for j in joints}
        moving_row = {j.child: i for i, j in enumerate(self._moving)}
        self._parent_row = [self._row[by_child[lk].parent] if lk in by_child else -1 for lk in self._order]
        self._joint_of = [(moving_row.get(lk, -1), by_child[lk].origin if lk in by_child else np.eye(4))
                          for lk in self._order]  # fmt: skip
        self._vis_row = np.array([self._row[v.link] for v in visuals], dtype=np.intp)
        self._vis_origin = np.stack([v.origin for v in visuals]) if visuals else np.zeros((0, 4, 4))

    @classmethod
    def from_urdf(cls, path: str | Path) -> HandScene:
        import yourdfpy

        path = Path(path)
        if not path.is_file():
            raise OrcaError(f"no URDF at {path}: pass an existing hand model")
        robot = yourdfpy.URDF.load(
            str(path), build_scene_graph=False, build_collision_scene_graph=False, load_meshes=False
        ).robot
        colours = {m.name: tuple(float(c) for c in m.color.rgba) for m in robot.materials if m.color is not None}
        children = {j.child for j in robot.joints}
        roots = [lk.name for lk in robot.links if lk.name not in children]
        if len(roots) != 1:
            raise OrcaError(f"URDF {path.name}: needs exactly one root link, found {roots}: regenerate the model")
        joints = []
        for j in robot.joints:
            if j.type not in ("revolute", "continuous", "fixed"):
                raise OrcaError(f"URDF {path.name}: joint {j.name} is {j.type}; the hand has only revolute and fixed")
            moving = j.type != "fixed"
            if moving and j.name not in JOINT_INDEX:
                raise OrcaError(f"URDF {path.name}: movable joint {j.name} is not a canonical joint name")
            axis = np.asarray(j.axis if j.axis is not None else (1.0, 0.0, 0.0), dtype=np.float64)
            joints.append(SceneJoint(
                name=j.name, parent=j.parent, child=j.child,
                origin=np.eye(4) if j.origin is None else np.asarray(j.origin, dtype=np.float64),
                axis=axis / np.linalg.norm(axis), index=JOINT_INDEX[j.name] if moving else -1,
            ))  # fmt: skip
        visuals = []
        for lk in robot.links:
            for v in lk.visuals:
                g = v.geometry
                if g.box is not None:
                    kind, size = "box", tuple(float(s) for s in g.box.size)
                elif g.cylinder is not None:
                    kind, size = "cylinder", (g.cylinder.radius, g.cylinder.radius, g.cylinder.length)
                elif g.sphere is not None:
                    kind, size = "sphere", (g.sphere.radius,) * 3
                else:
                    continue  # meshes: the shipped model has none
                mat = v.material
                rgba = colours.get(mat.name) if mat is not None else None
                if mat is not None and mat.color is not None:
                    rgba = tuple(float(c) for c in mat.color.rgba)
                visuals.append(Visual(
                    link=lk.name, kind=kind, size=tuple(float(s) for s in size),  # type: ignore[arg-type]
                    origin=np.eye(4) if v.origin is None else np.asarray(v.origin, dtype=np.float64),
                    rgba=rgba or (0.8, 0.8, 0.8, 1.0),  # type: ignore[arg-type]
                ))  # fmt: skip
        return cls(roots[0], joints, visuals, path.stem)

    def static_frames(self, prefix: str = "") -> list[Frame]:
        """The fixed joints' transforms (they never change)."""
        return [_frame(prefix + j.parent, prefix + j.child, j.origin) for j in self._fixed]

    def _moving_transforms(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=np.float64)
        if q.shape != (NUM_JOINTS,):
            raise ValueError(f"a joint vector has {NUM_JOINTS} entries, got shape {q.shape}")
        a = q[self._m_index][:, None, None]
        rot = np.eye(3) + np.sin(a) * self._m_k + (1.0 - np.cos(a)) * self._m_kk
        t = self._m_origin.copy()
        t[:, :3, :3] = self._m_origin[:, :3, :3] @ rot
        return t

    def moving_frames(self, q: np.ndarray, prefix: str = "") -> list[Frame]:
        """The movable joints' transforms for ``q`` (17 canonical joints, rad)."""
        from scipy.spatial.transform import Rotation

        t = self._moving_transforms(q)
        quats = Rotation.from_matrix(t[:, :3, :3]).as_quat()  # x, y, z, w
        return [Frame(prefix + j.parent, prefix + j.child, tuple(t[i, :3, 3].tolist()), tuple(quats[i].tolist()))
                for i, j in enumerate(self._moving)]  # fmt: skip

    def _poses(self, q: np.ndarray) -> np.ndarray:
        moving = self._moving_transforms(q)
        out = np.empty((len(self._order), 4, 4))
        for i, (parent, (m, origin)) in enumerate(zip(self._parent_row, self._joint_of, strict=True)):
            local = moving[m] if m >= 0 else origin
            out[i] = local if parent < 0 else out[parent] @ local
        return out

    def visual_poses(self, q: np.ndarray) -> np.ndarray:
        """(V, 4, 4): every visual's pose in the root's frame, in :attr:`visuals` order."""
        return self._poses(q)[self._vis_row] @ self._vis_origin

    def frames(self, q: np.ndarray, prefix: str = "") -> list[Frame]:
        return self.static_frames(prefix) + self.moving_frames(q, prefix)

    def link_path(self, link: str) -> list[str]:
        """Links from the root down to ``link`` (Rerun's entity paths mirror the tree)."""
        parent = {j.child: j.parent for j in self.joints}
        out = [link]
        while out[-1] in parent:
            out.append(parent[out[-1]])
        return out[::-1]


_CACHE: dict[str, HandScene] = {}


def load_scene(side: str = "right", urdf: str | Path | None = None) -> HandScene:
    """The scene of the shipped hand model for ``side`` (or of ``urdf``), parsed once per process."""
    if urdf is None:
        from orca.sim.models import hand_urdf_path

        urdf = hand_urdf_path(side)  # type: ignore[arg-type]
    key = str(Path(urdf).resolve())
    if key not in _CACHE:
        _CACHE[key] = HandScene.from_urdf(key)
    return _CACHE[key]
