"""Pictures for docs/viz.md, rendered headlessly from what the recorders wrote (no viewer needed).

1. ``docs/img/viz_mcap_scene.png``: a Foxglove MCAP of a teleop-shaped run (synthetic hand -> keyvector ->
   mock hand, cameras from the bench's camera sink), decoded offline with the file's own schemas and drawn the
   way Foxglove's 3D panel composes it: ``/hand/model`` entities placed by ``/tf`` (state solid, target ghost),
   ``/human/landmarks`` in the ``human`` frame, one camera frame from ``/camera/top``, and ``/joints/*`` plots.
Foxglove's web app and Rerun's viewer cannot be screenshotted here: neither installs offline on this machine
(Foxglove is not on the package registry; Rerun's viewer needs a display and a GPU surface).
Run: PYTHONPATH=. .venv/bin/python benchmarks/figures_viz.py
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))

REPO = Path(__file__).resolve().parents[1]


def record(path: Path, seconds: float = 3.0) -> None:
    from bench_viz import CameraMockSink

    from orca.core.hand_model import default_hand_model
    from orca.pipeline import make_component
    from orca.pipeline.component import RunContext
    from orca.pipeline.graph import build_graph
    from orca.pipeline.scheduler import Scheduler
    from orca.pipeline.timing import SimClock
    from orca.sinks.mock import MockSink

    clock = SimClock()
    ctx = RunContext(hand=default_hand_model(), rate_hz=100, deterministic=True, clock=clock)
    nodes = {"source": make_component("source", {"type": "synthetic"}, ctx),
             "retargeter": make_component("retargeter", {"type": "keyvector"}, ctx),
             "recorder": make_component("recorder", {"type": "mcap", "path": str(path)}, ctx)}  # fmt: skip
    sink = CameraMockSink(MockSink.Config(), ctx)
    sink.node_name = "sink"
    nodes["sink"] = sink
    Scheduler(build_graph(nodes, rate_hz=100), 100, deterministic=True, clock=clock).run(duration_s=seconds)


def _mat(pose) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    m = np.eye(4)
    o = pose.orientation
    m[:3, :3] = Rotation.from_quat([o.x, o.y, o.z, o.w]).as_matrix()
    m[:3, 3] = [pose.position.x, pose.position.y, pose.position.z]
    return m


def _tf(t) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    m = np.eye(4)
    r = t.rotation
    m[:3, :3] = Rotation.from_quat([r.x, r.y, r.z, r.w]).as_matrix()
    m[:3, 3] = [t.translation.x, t.translation.y, t.translation.z]
    return m


def _world(frame: str, tfs: dict[str, tuple[str, np.ndarray]]) -> np.ndarray:
    m = np.eye(4)
    while frame in tfs:
        parent, local = tfs[frame]
        m = local @ m
        frame = parent
    return m


def _box(ax, m, size, color, alpha):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    h = np.array(size) / 2
    c = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h
    p = (m[:3, :3] @ c.T).T + m[:3, 3]
    faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
    ax.add_collection3d(Poly3DCollection([p[f] for f in faces], facecolor=color, alpha=alpha, linewidth=0))


def _cylinder(ax, m, size, color, alpha):
    th = np.linspace(0, 2 * np.pi, 14)
    z = np.array([-size.z / 2, size.z / 2])
    th, z = np.meshgrid(th, z)
    pts = np.stack([size.x / 2 * np.cos(th), size.y / 2 * np.sin(th), z], -1).reshape(-1, 3)
    p = (m[:3, :3] @ pts.T).T + m[:3, 3]
    ax.plot_surface(*(p[:, i].reshape(th.shape) for i in range(3)), color=color, alpha=alpha, linewidth=0)


def _sphere(ax, m, size, color, alpha):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 10), np.linspace(0, np.pi, 6))
    r = size.x / 2
    x, y, z = r * np.cos(u) * np.sin(v), r * np.sin(u) * np.sin(v), r * np.cos(v)
    ax.plot_surface(x + m[0, 3], y + m[1, 3], z + m[2, 3], color=color, alpha=alpha, linewidth=0)


def draw(path: Path, out: Path) -> None:
    import cv2
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from orca.viz.mcap_read import iter_decoded

    tfs: dict[str, tuple[str, np.ndarray]] = {}
    model: dict[str, object] = {}
    landmarks = image = None
    series: dict[str, list] = {"/joints/state": [], "/joints/target": []}
    t0 = None
    for topic, _, ns, msg in iter_decoded(path):
        t0 = ns if t0 is None else t0
        if topic == "/tf":
            for t in msg.transforms:
                tfs[t.child_frame_id] = (t.parent_frame_id, _tf(t))
        elif topic == "/hand/model":
            model.update({e.id: e for e in msg.entities})
        elif topic == "/human/landmarks":
            landmarks = msg.entities[0]
        elif topic == "/camera/top":
            image = cv2.imdecode(np.frombuffer(msg.data, np.uint8), cv2.IMREAD_COLOR)[:, :, ::-1]
        elif topic in series:
            series[topic].append(((ns - t0) * 1e-9, msg))
    fig = plt.figure(figsize=(13, 5.2))
    ax = fig.add_subplot(1, 3, (1, 2), projection="3d")
    for ent in model.values():
        frame = _world(ent.frame_id, tfs)
        ghost = ent.id.startswith("target/")
        for kind, fn in (("cubes", _box), ("cylinders", _cylinder), ("spheres", _sphere)):
            for prim in getattr(ent, kind):
                m = frame @ _mat(prim.pose)
                c = prim.color
                size = prim.size if kind != "cubes" else (prim.size.x, prim.size.y, prim.size.z)
                fn(ax, m, size, (c.r, c.g, c.b), 0.18 if ghost else 0.9)
    if landmarks is not None:
        w = _world("human", tfs)
        p = np.array([[s.pose.position.x, s.pose.position.y, s.pose.position.z, 1] for s in landmarks.spheres])
        p = (w @ p.T).T[:, :3]
        ax.scatter(*p.T, color="#f27319", s=12)
        lp = np.array([[q.x, q.y, q.z, 1] for q in landmarks.lines[0].points])
        lp = (w @ lp.T).T[:, :3]
        for a, b in zip(lp[::2], lp[1::2], strict=True):
            ax.plot(*np.stack([a, b]).T, color="#ffcc4d", lw=1.5)
    palm = _world("state/palm", tfs)[:3, 3]
    human = _world("human", tfs)[:3, 3]
    c = (palm + human) / 2
    r = 0.5 * float(np.linalg.norm(palm - human)) + 0.09
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlim(c[0] - r, c[0] + r), ax.set_ylim(c[1] - r, c[1] + r), ax.set_zlim(c[2] - r, c[2] + r)
    ax.view_init(elev=35, azim=-115)
    ax.set_title("/hand/model posed by /tf: state (solid), target (ghost); /human/landmarks beside", fontsize=9)
    ax.set_xlabel("x (m)"), ax.set_ylabel("y (m)"), ax.set_zlabel("z (m)")
    right = fig.add_subplot(2, 3, 3)
    if image is not None:
        right.imshow(image)
    right.set_title("/camera/top (JPEG, once)", fontsize=9)
    right.axis("off")
    plot = fig.add_subplot(2, 3, 6)
    for joint, color in (("index_mcp", "#3cb44b"), ("thumb_mcp", "#e6194b"), ("middle_pip", "#4363d8")):
        for topic, style in (("/joints/state", "-"), ("/joints/target", "--")):
            pts = [(t, m[joint]) for t, m in series[topic] if joint in m]
            if pts:
                plot.plot(*zip(*pts, strict=True), style, color=color, lw=1.2,
                          label=f"{joint} {topic.rsplit('/', 1)[1]}")  # fmt: skip
    plot.set_xlabel("s"), plot.set_ylabel("rad")
    plot.legend(fontsize=6, ncol=2)
    plot.set_title("/joints/state vs /joints/target", fontsize=9)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


def main() -> None:
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "run.mcap"
        record(path)
        draw(path, REPO / "docs" / "img" / "viz_mcap_scene.png")


if __name__ == "__main__":
    main()
