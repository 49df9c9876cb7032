"""Derive the shipped CAD assets (visual meshes, collision geometry, inertias) from the published Orcahand v2 CAD.

    python -m orca.sim.generate --meshes PATH/orcahand_description_v2  # derive, then regenerate models/

The source is the official ``orcahand_description`` ``v2/`` folder (MIT): its URDF places every STL part in its
link frame (the URDF link frames are this package's link frames, checked here to 0.5 mm), the STLs are in mm.  This
module needs the optional ``cad`` extra (trimesh, fast-simplification) and runs only when someone rederives
the assets; its outputs are committed under ``models/meshes/`` and everything else reads only those:

- ``<side>/<link>__<part>.stl``: the visual parts, decimated (each part keeps its colour: printed skin ivory, the
  structural parts charcoal), in the link frame, metres.  The left hand's files are the x = 0 mirror of the right's
  (the left description is the mirror of the right, so a right-hand point ``p`` of a link is ``(-x, y, z)`` on the
  left).
- ``<side>/<link>__convex_<i>.stl``: the ``convex`` collision set: each part cut into slabs along its long axis,
  the convex hull of each slab (CoACD was tried: ~1 min a link on 2 cores for a similar fit).
- ``cad.json``: per link, the visual parts, the fitted ``primitive`` collision set (one capsule or box, whichever
  lies closer to the CAD surface), the convex pieces, the inertia (centre of mass and tensor of the filled CAD solid
  at the link's published mass), and the fit: the largest distance (mm) between each collision set's surface and
  the CAD surface, both ways (a symmetric Hausdorff distance on seeded surface samples).

Collision sets (``hand.collision``, :data:`COLLISION_SETS`): ``legacy`` (the primitives sized from link lengths that
the cube plan was tuned on), ``primitive``, ``convex`` and ``mesh`` (the visual parts themselves; MuJoCo collides a
mesh as its convex hull, as the official MJCF and orca-sim do).
"""

from __future__ import annotations

import itertools
import json
import logging
import math
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from orca.errors import OrcaError

log = logging.getLogger(__name__)
COLLISION_SETS = ("legacy", "primitive", "convex", "mesh")
#: printed skin and structural parts (the official MJCF's "white" and "black" materials, as orca's palette)
IVORY = (0.92, 0.89, 0.84, 1.0)
CHARCOAL = (0.20, 0.21, 0.23, 1.0)
SOURCE_COMMIT = "9fa90c180c30b593df43c3b0f8499ab5ee866649"
SOURCE = "https://github.com/orcahand/orcahand_description"


@dataclass(frozen=True)
class _Part:
    stl: str
    name: str
    rgba: tuple[float, float, float, float]
    faces: int  # decimation target (triangles)


def _p(stl: str, name: str, dark: bool, faces: int = 900) -> _Part:
    return _Part(stl, name, CHARCOAL if dark else IVORY, faces)


#: orca link -> (URDF link of the official v2 right hand, its STL parts).  The palm's single mesh (R-Carpals.stl) is
#: not published; its core and skin are.  R-Carpals_CarpalsTeeth is left out: it sits at its own part origin, not in
#: the palm's frame.  Sub-part STLs share their assembly's frame (checked: their bounds tile the assembly's).
LINKS: dict[str, tuple[str, tuple[_Part, ...]]] = {
    "forearm": ("ForeArmStructure-Model_e18f2368", (_p("ForeArmStructure-Model.stl", "structure", True, 1800),
                                                   _p("ForeArmStructure-Model_Logo.stl", "logo", False, 600))),
    "tower": ("TopTower-Model_4a80d30e", (_p("TopTower-Model.stl", "tower", True, 1800),)),
    "carpals": ("R-Carpals_8d1f1041", (_p("R-Carpals_CORE.stl", "core", True, 2400),
                                       _p("R-Carpals_Skin.stl", "skin", False, 3000))),
    "thumb_tp": ("T-TP-R_1c2b802d", (_p("T-TP-R.stl", "tp", True, 1000),)),
    "thumb_ap": ("R-T-AP_a9723101", (_p("R-T-AP.stl", "ap", True, 1000),)),
    "thumb_pp": ("T-PP_68395e98", (_p("T-PP_PP.stl", "pp", True), _p("T-PP_Skin.stl", "skin", False))),
    "thumb_dp": ("T-DP_b7429e50", (_p("T-DP_T-DP.stl", "dp", True), _p("T-DP_Skin.stl", "skin", False))),
    "index_ap": ("I-AP-R_d95d02d1", (_p("I-AP-R.stl", "ap", True, 1000),)),
    "index_pp": ("I-PP_bacbd481", (_p("I-PP_PP.stl", "pp", True), _p("I-PP_Skin.stl", "skin", False))),
    "index_dp": ("I-FingerTipAssembly_ec49c16c", (_p("I-IP_IP.stl", "ip", True),
                                                 _p("I-FingerTipAssembly_I-DP-Skin.stl", "skin", False, 1200))),
    "middle_ap": ("M-AP_e04a96f2", (_p("M-AP.stl", "ap", True, 1000),)),
    "middle_pp": ("M-PP_08efa608", (_p("M-PP_PP.stl", "pp", True), _p("M-PP_Skin.stl", "skin", False))),
    "middle_dp": ("M-FingerTipAssembly_34afb748", (_p("M-IP_IP.stl", "ip", True),
                                                  _p("M-FingerTipAssembly_M-DP-Skin.stl", "skin", False, 1200))),
    "ring_ap": ("M-AP_6ec59111", (_p("M-AP.stl", "ap", True, 1000),)),
    "ring_pp": ("M-PP_8660a1eb", (_p("M-PP_PP.stl", "pp", True), _p("M-PP_Skin.stl", "skin", False))),
    "ring_dp": ("M-FingerTipAssembly_424a8e75", (_p("M-IP_IP.stl", "ip", True),
                                                _p("M-FingerTipAssembly_M-DP-Skin.stl", "skin", False, 1200))),
    "pinky_ap": ("P-AP_f5e42b61", (_p("P-AP.stl", "ap", True, 1000),)),
    "pinky_pp": ("P-PP_1d411b9b", (_p("P-PP_PP.stl", "pp", True), _p("P-PP_Skin.stl", "skin", False))),
    "pinky_dp": ("P-FingerTipAssembly_cd219176", (_p("P-IP_IP.stl", "ip", True),
                                                 _p("P-FingerTipAssembly_P-DP-Skin.stl", "skin", False, 1200))),
}  # fmt: skip

#: surface samples per direction for the fit (seeded): the reported distance is a maximum over these
FIT_SAMPLES = 3000
#: slabs per part for the ``convex`` set (long parts get more)
SLABS = {"forearm": 2, "tower": 2, "carpals": 3, "thumb_tp": 2, "thumb_ap": 2}
MAX_HULL_VERTICES = 48


def _require():
    try:
        import fast_simplification
        import trimesh
    except ImportError as e:
        raise OrcaError(
            f"deriving the CAD assets needs the `cad` extra ({e.name} is missing): pip install 'orca[cad]'"
        ) from None
    return trimesh, fast_simplification


def _source_dir(path: Path) -> Path:
    """Accept the repository root, its ``v2`` folder or ``v2/models``."""
    for cand in (path / "v2" / "models", path / "models", path):
        if (cand / "urdf" / "orcahand_right.urdf").is_file() and (cand / "assets" / "right").is_dir():
            return cand
    raise OrcaError(
        f"{path} is not an orcahand_description checkout: expected v2/models/urdf/orcahand_right.urdf "
        "and v2/models/assets/right/ under it"
    )


def _link_frames(models: Path) -> dict[str, np.ndarray]:
    """Visual origin (mesh frame in link frame, 4×4) of every mapped URDF link, after checking the URDF's link
    frames against the description's."""
    import yourdfpy

    from orca.sim.description import hand_description

    urdf = yourdfpy.URDF.load(
        str(models / "urdf" / "orcahand_right.urdf"), load_meshes=False, build_collision_scene_graph=False
    )
    ours = hand_description("right").link_poses()
    base = urdf.base_link
    origins = {}
    for link, (urdf_link, _) in LINKS.items():
        if urdf_link not in urdf.link_map:
            raise OrcaError(f"the source URDF has no link {urdf_link} (for {link}): is it the v2 description?")
        t = urdf.get_transform(urdf_link, base)
        err = float(np.linalg.norm(t[:3, 3] - ours[link][:3, 3]))
        rot = float(np.abs(t[:3, :3] - ours[link][:3, :3]).max())
        if err > 5e-4 or rot > 1e-2:
            raise OrcaError(
                f"link {link}: the source URDF puts it {err * 1000:.2f} mm / {rot:.3f} from the "
                "description's frame: the kinematics differ, fix orca/sim/description.py first"
            )
        origins[link] = np.asarray(urdf.link_map[urdf_link].visuals[0].origin, dtype=float)
    return origins


def _load_part(trimesh, path: Path, origin: np.ndarray):
    mesh = trimesh.load(str(path), force="mesh")
    mesh.apply_scale(0.001)
    mesh.apply_transform(origin)
    return mesh


def _decimate(trimesh, fs, mesh, faces: int):
    if len(mesh.faces) <= faces:
        return mesh.copy()
    v, f = fs.simplify(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces), target_count=faces)
    out = trimesh.Trimesh(v, f, process=True)
    out.fix_normals()
    return out


def _mirror(trimesh, mesh):
    v = np.asarray(mesh.vertices).copy()
    v[:, 0] *= -1
    return trimesh.Trimesh(v, np.asarray(mesh.faces)[:, ::-1], process=False)


def _write_stl(mesh, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    # rounded to 1 µm so a rerun on another CPU writes the same bytes
    m = mesh.copy()
    m.vertices = np.round(np.asarray(m.vertices), 6)
    path.write_bytes(m.export(file_type="stl"))


# --- distances -------------------------------------------------------------------------------------------------


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    d = b - a
    t = np.clip(((p - a) @ d) / max(float(d @ d), 1e-18), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * d), axis=1)


def _capsule_samples(a, b, r, n, rng) -> np.ndarray:
    """Points on a capsule surface (area-uniform)."""
    d = b - a
    length = float(np.linalg.norm(d))
    axis = d / max(length, 1e-12)
    u = np.cross(axis, [1.0, 0, 0] if abs(axis[0]) < 0.9 else [0, 1.0, 0])
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    side, caps = 2 * math.pi * r * length, 4 * math.pi * r * r
    n_side = round(n * side / (side + caps))
    phi = rng.uniform(0, 2 * math.pi, n_side)
    t = rng.uniform(0, length, n_side)
    pts = [a + t[:, None] * axis + r * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v)]
    s = rng.normal(size=(n - n_side, 3))
    s /= np.linalg.norm(s, axis=1, keepdims=True)
    end = np.where((s @ axis)[:, None] > 0, b, a)
    pts.append(end + r * s)
    return np.vstack(pts)


def _box_sd(p: np.ndarray, centre, rot, half) -> np.ndarray:
    q = (p - centre) @ rot
    d = np.abs(q) - half
    outside = np.linalg.norm(np.maximum(d, 0), axis=1)
    return outside + np.minimum(d.max(axis=1), 0)


@dataclass
class _Shape:
    """A collision primitive or hull, able to give signed distances and surface samples."""

    kind: str
    params: dict[str, Any]

    def sd(self, p: np.ndarray) -> np.ndarray:
        if self.kind == "capsule":
            return _segment_distance(p, self.params["a"], self.params["b"]) - self.params["r"]
        if self.kind == "box":
            return _box_sd(p, self.params["centre"], self.params["rot"], self.params["half"])
        import trimesh

        hull = self.params["mesh"]  # convex: the sign from its face planes, the magnitude from the closest point
        planes = (p @ hull.face_normals.T) - np.sum(hull.face_normals * hull.triangles[:, 0], axis=1)
        _, dist, _ = trimesh.proximity.closest_point(hull, p)
        return np.where(planes.max(axis=1) > 0, dist, -dist)

    def sample(self, n: int, rng) -> np.ndarray:
        if self.kind == "capsule":
            return _capsule_samples(self.params["a"], self.params["b"], self.params["r"], n, rng)
        import trimesh

        if self.kind == "box":
            box = trimesh.creation.box(extents=2 * self.params["half"])
            t = np.eye(4)
            t[:3, :3], t[:3, 3] = self.params["rot"], self.params["centre"]
            box.apply_transform(t)
            mesh = box
        else:
            mesh = self.params["mesh"]
        pts, _ = trimesh.sample.sample_surface(mesh, n, seed=int(rng.integers(1 << 31)))
        return np.asarray(pts)


def _fit_distance(
    shapes: list[_Shape], cad_pts: np.ndarray, cad_mesh, rng, n: int = FIT_SAMPLES
) -> tuple[float, float]:
    """(symmetric Hausdorff distance, median distance) (m) between the union of ``shapes``' surfaces and the CAD
    surface, over samples of both."""
    import trimesh

    sd = np.abs(np.min(np.stack([s.sd(cad_pts) for s in shapes]), axis=0))
    per = max(n // len(shapes), 200)
    outer = []
    for i, s in enumerate(shapes):
        pts = s.sample(per, rng)
        others = [o for j, o in enumerate(shapes) if j != i]
        if others:
            inside = np.min(np.stack([o.sd(pts) for o in others]), axis=0) < -1e-4
            pts = pts[~inside]
        outer.append(pts)
    pts = np.vstack(outer)
    _, dist, _ = trimesh.proximity.closest_point(cad_mesh, pts)
    both = np.concatenate([sd, dist])
    return float(both.max()), float(np.median(both))


def _outer_samples(trimesh, parts: list, tests: list, n: int, rng) -> np.ndarray:
    """Points on the link's outer CAD surface: samples of each part not inside another (watertight) part
    (``tests``: the decimated parts, for the inside test)."""
    areas = np.array([p.area for p in parts])
    pts_all = []
    for i, part in enumerate(parts):
        k = max(int(n * areas[i] / areas.sum()), 50)
        pts, _ = trimesh.sample.sample_surface(part, k, seed=int(rng.integers(1 << 31)))
        keep = np.ones(len(pts), dtype=bool)
        for j, other in enumerate(tests):
            if j != i and parts[j].is_watertight:
                keep &= trimesh.proximity.signed_distance(other, pts) < 1e-4
        pts_all.append(np.asarray(pts)[keep])
    return np.vstack(pts_all)


def _fit_capsule(pts: np.ndarray, rng) -> _Shape:
    """The capsule closest to the CAD surface (minimising a soft maximum of the two-way distances)."""
    from scipy.optimize import minimize

    centre = pts.mean(axis=0)
    _, _, vt = np.linalg.svd(pts - centre, full_matrices=False)
    axis = vt[0]
    t = (pts - centre) @ axis
    radial = np.linalg.norm((pts - centre) - np.outer(t, axis), axis=1)
    r0 = float(np.percentile(radial, 75))
    a0, b0 = centre + axis * (t.min() + r0), centre + axis * (t.max() - r0)
    from scipy.spatial import cKDTree

    sub = pts[rng.choice(len(pts), min(len(pts), 1500), replace=False)]
    tree = cKDTree(pts)  # the capsule-to-CAD direction against the dense samples while optimising (exact at the end)

    def cost(x):
        a, b, r = x[:3], x[3:6], abs(x[6])
        d1 = np.abs(_segment_distance(sub, a, b) - r)
        cs = _capsule_samples(a, b, r, 600, np.random.default_rng(1))
        d2, _ = tree.query(cs)
        d = np.concatenate([d1, d2])
        return float(np.mean(np.sort(d)[-int(0.02 * len(d)) :]))  # soft max: the worst 2 %

    x0 = np.concatenate([a0, b0, [r0]])
    res = minimize(cost, x0, method="Nelder-Mead", options={"maxiter": 500, "xatol": 1e-5, "fatol": 1e-6})
    x = res.x if res.fun < cost(x0) else x0
    return _Shape("capsule", {"a": x[:3], "b": x[3:6], "r": abs(float(x[6]))})


def _fit_box(trimesh, mesh) -> _Shape:
    obb = mesh.bounding_box_oriented
    t = np.asarray(obb.primitive.transform)
    return _Shape("box", {"centre": t[:3, 3], "rot": t[:3, :3], "half": np.asarray(obb.primitive.extents) / 2})


def _convex_pieces(trimesh, fs, parts: list, slabs: int) -> list:
    """Convex pieces of a link: each part cut into ``slabs`` slabs across its long axis, the hull of each (a cheap,
    deterministic decomposition that follows a finger's taper and the palm's cupping along its length)."""
    hulls = []
    for part in parts:
        centre = np.asarray(part.vertices).mean(axis=0)
        _, _, vt = np.linalg.svd(np.asarray(part.vertices) - centre, full_matrices=False)
        axis = vt[0]
        t = (np.asarray(part.vertices) - centre) @ axis
        cuts = np.linspace(t.min(), t.max(), slabs + 1)
        for lo, hi in itertools.pairwise(cuts):
            piece = part.slice_plane(centre + axis * lo, axis, cap=False)
            piece = piece.slice_plane(centre + axis * hi, -axis, cap=False) if piece is not None else None
            if piece is None or len(piece.vertices) < 4:
                continue
            try:
                hull = piece.convex_hull
            except Exception as e:  # noqa: BLE001 - a degenerate (flat) slab: no volume to collide with
                log.debug("slab skipped: %s", e)
                continue
            if hull.volume < 1e-9:
                continue
            if len(hull.vertices) > MAX_HULL_VERTICES:
                sv, sf = fs.simplify(
                    np.asarray(hull.vertices), np.asarray(hull.faces), target_count=2 * MAX_HULL_VERTICES - 4
                )
                hull = trimesh.Trimesh(sv, sf).convex_hull
            hulls.append(hull)
    return hulls


def _inertia(trimesh, parts: list, mass: float) -> tuple[list[float], list[list[float]]]:
    """Centre of mass and inertia (about it, link axes) of the link's CAD solids at ``mass`` (uniform density).

    Each part's volume integrals are exact for a closed mesh; an open one (some skins) counts as its convex hull."""
    vols, coms, inertias = [], [], []
    for part in parts:
        solid = part if part.is_watertight and part.volume > 0 else part.convex_hull
        vols.append(float(solid.volume))
        coms.append(np.asarray(solid.center_mass))
        inertias.append(np.asarray(solid.moment_inertia) / max(float(solid.volume), 1e-18))  # per unit mass
    vols_a = np.array(vols)
    masses = mass * vols_a / vols_a.sum()
    com = (masses[:, None] * np.array(coms)).sum(axis=0) / mass
    inertia: np.ndarray = np.zeros((3, 3))
    for m, c, i_unit in zip(masses, coms, inertias, strict=True):
        d = c - com
        inertia += m * i_unit + m * (float(d @ d) * np.eye(3) - np.outer(d, d))
    inertia = (inertia + inertia.T) / 2
    return [float(f"{v:.9g}") for v in com], [[float(f"{v:.9g}") for v in row] for row in inertia]


def _shape_json(s: _Shape) -> dict[str, Any]:
    def r6(a: Any) -> list[float]:
        return [round(float(v), 7) for v in np.asarray(a).reshape(-1)]

    if s.kind == "capsule":
        return {
            "kind": "capsule",
            "from": r6(s.params["a"]),
            "to": r6(s.params["b"]),
            "radius": round(s.params["r"], 7),
        }
    return {"kind": "box", "centre": r6(s.params["centre"]), "rot": r6(s.params["rot"]), "half": r6(s.params["half"])}


def derive(source: Path, models: Path, log=print) -> dict[str, Any]:
    """Read the CAD under ``source``, write ``models/meshes/`` (both sides, cad.json, LICENSE); returns cad.json."""
    trimesh, fs = _require()
    from orca.sim.description import hand_description

    src = _source_dir(Path(source))
    origins = _link_frames(src)
    out = models / "meshes"
    for side in ("right", "left"):
        if (out / side).is_dir():
            shutil.rmtree(out / side)
    desc = hand_description("right")
    rng = np.random.default_rng(0)
    links: dict[str, Any] = {}
    for link, (_, parts) in LINKS.items():
        full = [_load_part(trimesh, src / "assets" / "right" / p.stl, origins[link]) for p in parts]
        union = trimesh.util.concatenate(full)
        visual = []
        decimated = []
        for p, m in zip(parts, full, strict=True):
            small = _decimate(trimesh, fs, m, p.faces)
            decimated.append(small)
            name = f"{link}__{p.name}.stl"
            _write_stl(small, out / "right" / name)
            _write_stl(_mirror(trimesh, small), out / "left" / name)
            visual.append({"file": name, "rgba": list(p.rgba), "faces": len(small.faces)})
        cad_pts = _outer_samples(trimesh, full, decimated, FIT_SAMPLES, rng)
        candidates = [_fit_capsule(cad_pts, rng), _fit_box(trimesh, union)]
        fits = [_fit_distance([c], cad_pts, union, rng) for c in candidates]
        best = int(np.argmin([f[0] for f in fits]))
        hulls = _convex_pieces(trimesh, fs, decimated, SLABS.get(link, 3))
        convex = []
        for i, h in enumerate(hulls):
            name = f"{link}__convex_{i}.stl"
            _write_stl(h, out / "right" / name)
            _write_stl(_mirror(trimesh, h), out / "left" / name)
            convex.append(name)
        mesh_shapes = [_Shape("hull", {"mesh": m.convex_hull}) for m in decimated]
        fit_m = {
            "primitive": fits[best],
            "convex": _fit_distance([_Shape("hull", {"mesh": h}) for h in hulls], cad_pts, union, rng),
            "mesh": _fit_distance(mesh_shapes, cad_pts, union, rng),
        }
        fit = {k: round(v[0] * 1000, 2) for k, v in fit_m.items()}
        median = {k: round(v[1] * 1000, 2) for k, v in fit_m.items()}
        com, inertia = _inertia(trimesh, full, desc.link(link).mass)
        links[link] = {
            "visual": visual,
            "primitive": [_shape_json(candidates[best])],
            "convex": convex,
            "com": com,
            "inertia": inertia,
            "fit_mm": fit,
            "median_mm": median,
        }
        log(f"{link:10s} {', '.join(f'{k} {v:.2f} mm' for k, v in fit.items())}")
    data = {
        "source": SOURCE,
        "commit": SOURCE_COMMIT,
        "licence": "MIT (models/meshes/LICENSE)",
        "fit_samples": FIT_SAMPLES,
        "links": links,
    }
    (out / "cad.json").write_text(json.dumps(data, indent=1) + "\n")
    licence = src.parent.parent / "LICENSE"
    if licence.is_file():
        shutil.copyfile(licence, out / "LICENSE")
    return data


def fit_table(data: dict[str, Any]) -> str:
    """The per-link fit (markdown), as docs/sim.md shows it."""
    rows = [
        "| link | primitive: max / median (shape) | convex: max / median (pieces) | mesh: max / median (parts) |",
        "|---|---|---|---|",
    ]
    for link, d in data["links"].items():
        f, m = d["fit_mm"], d.get("median_mm", {})
        cells = [
            f"{f[k]:.1f} / {m.get(k, float('nan')):.1f} ({extra})"
            for k, extra in (
                ("primitive", d["primitive"][0]["kind"]),
                ("convex", len(d["convex"])),
                ("mesh", len(d["visual"])),
            )
        ]
        rows.append(f"| {link} | {' | '.join(cells)} |")
    return "\n".join(rows)


FIT_BEGIN, FIT_END = "<!-- fit:begin (python -m orca.sim.generate --meshes) -->", "<!-- fit:end -->"


def update_docs(doc: Path, data: dict[str, Any]) -> bool:
    """Replace the fit table between the markers in ``doc``; False when the markers are absent."""
    if not doc.is_file():
        return False
    text = doc.read_text()
    i, j = text.find(FIT_BEGIN), text.find(FIT_END)
    if i < 0 or j < i:
        return False
    doc.write_text(text[: i + len(FIT_BEGIN)] + "\n" + fit_table(data) + "\n" + text[j:])
    return True
