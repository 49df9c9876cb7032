"""Retargeting benchmark: orca's ``keyvector`` retargeter against dex-retargeting 0.5.0, side by side.

    PYTHONPATH=. python benchmarks/bench_retarget.py [--rounds 3] [--figures] [--out benchmarks/results_retarget.md]
    PYTHONPATH=. python benchmarks/bench_retarget.py --smoke   # tiny sizes, ~20 s (the test suite runs it)

Full run: about 4 min on 2 cores (3 rounds).  Without the real frames (no tests/data in the checkout,
and no ``--data``) it runs the synthetic programme alone and says so.  ``--smoke`` never reads the real frames:
every 10th frame of the synthetic programme stands in for them, one round; the figures mean nothing.

Input: the 621 real MediaPipe frames of tests/data (a right hand, recorded by dex-retargeting's authors), and
the synthetic source's scripted programme (thumb pinching each fingertip, so ring/pinky reachability is tested
where the human tips really meet).  Every method sees the same frames, in the same wrist frame:

* ``orca`` — ``Retargeter.from_config("right")``, the shipped config; the timed call is the whole public
  ``retarget(raw (21, 3) landmarks)``: normalisation, One-Euro filter, solve, ``OrcaJointPositions``.
* ``orca (no filter)`` — the same with the One-Euro filter off (for an unfiltered comparison with the peer).
* ``orca lbfgsb`` / ``orca slsqp`` — our objective and analytic gradient handed to scipy (solver choice).
* ``dex vector`` — dex-retargeting's VectorOptimizer on our URDF with the key vectors of our metric (wrist →
  5 tips, 4 PIPs, thumb IP), its Huber 0.02 and norm_delta 4e-3, the wrist fixed, scaling = robot/human hand
  length, no low-pass; the timed call is its ``retarget(ref_vectors)`` (the vectors are prepared untimed).
* ``dex DexPilot`` — its DexPilotOptimizer (5 tips + wrist, pinch projection) with the same scaling.

Timing: one process, one core (affinity 0, BLAS/OpenMP/torch threads 1), methods interleaved frame by frame
(every frame runs all methods in a fresh seeded random order, so none always runs after the same one),
``--rounds`` passes each from a fresh state; wall-clock and thread CPU time p50/p99 over all timed frames after
the first 15 (our calibration), and the median over rounds of the per-round p50 ratio.
Metrics: ``orca.retarget.metrics`` (the same code the tests use), on the frames after calibration.
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import datetime  # noqa: E402
import platform  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from _machine import machine, smoke_banner  # noqa: E402 - benchmarks/ is on sys.path when run as a script

from orca.core.joints import JOINT_NAMES  # noqa: E402
from orca.retarget import Retargeter  # noqa: E402
from orca.retarget import metrics as M  # noqa: E402
from orca.retarget.normalise import normalise_landmarks  # noqa: E402

CAL = 15  # frames our retargeter spends calibrating; excluded from every method's figures
DT = 1.0 / 30.0
KV_TASKS = ["thumb_tip", "index_tip", "middle_tip", "ring_tip", "pinky_tip",
            "thumb_dip_site", "index_pip_site", "middle_pip_site", "ring_pip_site", "pinky_pip_site"]  # fmt: skip
KV_HUMAN = [4, 8, 12, 16, 20, 3, 6, 10, 14, 18]


def _machine() -> str:
    return machine()


def _versions() -> str:
    import importlib.metadata as md

    out = [f"python {platform.python_version()}"]
    for pkg in ("numpy", "scipy", "dex_retargeting", "torch", "pin", "nlopt"):
        try:
            out.append(f"{pkg} {md.version(pkg)}")
        except md.PackageNotFoundError:
            pass
    return ", ".join(out)


def _pin_one_core() -> str:
    try:
        os.sched_setaffinity(0, {0})
        return "pinned to core 0"
    except (AttributeError, OSError):
        return "not pinned"


#: the real frames, shipped with the tests (MIT, tests/data/README.md)
REAL_FRAMES = Path(__file__).resolve().parents[1] / "tests" / "data" / "human_hand_right_landmarks.npz"


def load_real(path: Path | None = None) -> np.ndarray | None:
    """The real frames (``path``, else tests/data/human_hand_right_landmarks.npz); None when absent."""
    if path is not None and not path.is_file():
        raise SystemExit(f"--data {path}: no such file (an .npz with 'landmarks', (N, 21, 3))")
    if path is None:
        path = REAL_FRAMES
    if path is None or not path.is_file():
        return None
    return np.load(path)["landmarks"]


def load_synthetic() -> tuple[np.ndarray, list[str]]:
    """One pass of the synthetic source's programme at 30 Hz (seeded noise, no wrist motion)."""
    from orca.core.hand_model import default_hand_model
    from orca.pipeline.component import RunContext
    from orca.sources.synthetic import SyntheticConfig, SyntheticSource

    src = SyntheticSource(
        SyntheticConfig(noise_m=0.0005, wrist_motion=False, cycles=1), RunContext(hand=default_hand_model())
    )
    src.start()
    frames, labels, t = [], [], 0.0
    while True:
        fr = src.frame_at(t, t)
        if src.finished():
            break
        frames.append(np.array(fr.landmarks))
        labels.append(fr.source.split(":", 1)[1])
        t += DT
    return np.array(frames), labels


# --- methods ------------------------------------------------------------------------------------------------------
class Ours:
    def __init__(self, name: str, **overrides) -> None:
        self.name = name
        self.overrides = overrides
        self.reset()

    def reset(self) -> None:
        self.rt = Retargeter.from_config("right", **self.overrides)
        self.evals: list[int] = []

    def prepare(self, raw: np.ndarray, local: np.ndarray, i: int):
        return raw

    def call(self, x, i: int) -> np.ndarray | None:
        out = self.rt.retarget(x, t=i * DT)
        if out is None:
            return None
        if self.rt.last_solve is not None:
            self.evals.append(self.rt.last_solve.evaluations)
        return out.as_array()


class Dex:
    """dex-retargeting on our URDF; human vectors rotated into its root (forearm) frame at the fixed wrist."""

    def __init__(self, name: str, kind: str, scale: float, rotation: np.ndarray, wrist: float) -> None:
        self.name, self.kind, self.scale, self.rot, self.wrist = name, kind, scale, rotation, wrist
        self.reset()

    def reset(self) -> None:
        from dex_retargeting.retargeting_config import RetargetingConfig

        urdf = str(ROOT / "models" / "urdf" / "orcahand_right.urdf")
        common = dict(urdf_path=urdf, target_joint_names=list(JOINT_NAMES[1:]), scaling_factor=self.scale,
                      low_pass_alpha=-1.0)  # fmt: skip
        if self.kind == "vector":
            cfg = RetargetingConfig(type="vector", target_origin_link_names=["wrist_site"] * len(KV_TASKS),
                                    target_task_link_names=KV_TASKS,
                                    target_link_human_indices=np.array([[0] * len(KV_TASKS), KV_HUMAN]), **common)  # fmt: skip
        else:
            cfg = RetargetingConfig(type="dexpilot", wrist_link_name="wrist_site",
                                    finger_tip_link_names=KV_TASKS[:5], **common)  # fmt: skip
        self.rt = cfg.build()
        idx = self.rt.optimizer.target_link_human_indices
        self.origin, self.task = idx[0], idx[1]
        names = self.rt.optimizer.robot.dof_joint_names
        self.to_canonical = np.array([names.index(j) for j in JOINT_NAMES])
        self.fixed = np.array([self.wrist])
        self.evals = []

    def prepare(self, raw: np.ndarray, local: np.ndarray, i: int):
        pts = local @ self.rot.T
        return pts[self.task] - pts[self.origin]

    def call(self, ref, i: int) -> np.ndarray:
        q = self.rt.retarget(ref, fixed_qpos=self.fixed)
        return np.asarray(q, dtype=np.float64)[self.to_canonical]


def _root_rotation(rt: Retargeter, wrist: float) -> np.ndarray:
    """Rotation taking wrist-frame vectors to the URDF root (forearm) frame with the wrist at ``wrist``."""
    import yourdfpy

    u = yourdfpy.URDF.load(str(ROOT / "models" / "urdf" / "orcahand_right.urdf"), load_meshes=False)
    u.update_cfg({"wrist": wrist})
    t_root_palm = u.get_transform("palm", u.base_link)
    return t_root_palm[:3, :3] @ rt.geometry.rotation


def run(methods: list, frames: np.ndarray, rounds: int) -> tuple[dict, dict, dict]:
    """Interleaved timing; returns (times per method, outputs of round 0 per method, evaluations per method)."""
    locals_ = np.array([normalise_landmarks(f, "right")[0] for f in frames])
    times = {m.name: [] for m in methods}
    cpu = {m.name: [] for m in methods}
    outputs: dict[str, list] = {m.name: [None] * len(frames) for m in methods}
    p50s: dict[str, list[float]] = {m.name: [] for m in methods}
    evals: dict[str, list[int]] = {}
    rng = np.random.default_rng(0)
    for r in range(rounds):
        for m in methods:
            m.reset()
        per_round = {m.name: [] for m in methods}
        for i, raw in enumerate(frames):
            order = [methods[k] for k in rng.permutation(len(methods))]  # no method always follows the same one
            for m in order:
                x = m.prepare(raw, locals_[i], i)
                c0 = time.thread_time()
                t0 = time.perf_counter()
                q = m.call(x, i)
                dt = time.perf_counter() - t0
                dc = time.thread_time() - c0
                if i >= CAL:
                    per_round[m.name].append(dt)
                    cpu[m.name].append(dc)
                if r == 0:
                    outputs[m.name][i] = q
        for m in methods:
            times[m.name] += per_round[m.name]
            p50s[m.name].append(float(np.median(per_round[m.name])))
            if r == 0:
                evals[m.name] = list(m.evals)
    return {"times": times, "cpu": cpu, "p50s": p50s}, outputs, evals


def metrics_of(rt: Retargeter, outputs: dict, frames: np.ndarray) -> dict:
    """Metrics after the calibration frames; the key-vector scale is the robot/human hand-length ratio over the
    whole sequence (metrics' default), which no method sees: neutral to all."""
    locals_ = np.array([normalise_landmarks(f, "right")[0] for f in frames])[CAL:]
    out = {}
    for name, qs in outputs.items():
        q = np.array(qs[CAL:], dtype=np.float64)
        out[name] = M.evaluate(rt.kinematics, rt.geometry, q, locals_, DT, lower=rt.lower, upper=rt.upper)
    return out


def fmt_table(timing: dict, mets: dict, evals: dict, ours: str, peers: list[str]) -> str:
    rows = ["| method | wall p50 ms | wall p99 ms | CPU p50 ms | CPU p99 ms | evals/frame | key-vector err mm "
            "| tip err mm | direction cos | pinch err mm (I/M/R/P) | joints at limit | mean jerk rad/s³ |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for name, m in mets.items():
        ts = M.time_stats(timing["times"][name])
        tc = M.time_stats(timing["cpu"][name])
        ev = evals.get(name) or []
        pe = "/".join(f"{v:.1f}" for v in m.pinch_error_mm.values())
        rows.append(
            f"| {name} | {ts['p50_ms']:.3f} | {ts['p99_ms']:.3f} | {tc['p50_ms']:.3f} | {tc['p99_ms']:.3f} | "
            f"{(np.mean(ev) if ev else float('nan')):.2f} | {m.keyvector_error_mm:.1f} | {m.tip_error_mm:.1f} | "
            f"{m.direction_cosine:.3f} | {pe} ({m.pinch_error_mean_mm:.1f}) | {m.fraction_at_limit:.3f} | "
            f"{m.mean_abs_jerk:.0f} |"
        )
    lines = ["\n".join(rows), ""]
    for peer in peers:
        ratios = [p / o for p, o in zip(timing["p50s"][peer], timing["p50s"][ours], strict=True)]
        cpu_ratio = np.median(timing["cpu"][peer]) / np.median(timing["cpu"][ours])
        lines.append(f"- {peer} / {ours} wall p50, median over rounds: **{np.median(ratios):.1f}×** "
                     f"(rounds: {', '.join(f'{x:.1f}' for x in ratios)}); CPU p50: {cpu_ratio:.1f}×")  # fmt: skip
    return "\n".join(lines)


def success_table(mets: dict, title: str) -> str:
    rows = [f"| {title} | index | middle | ring | pinky | false pinches I/M/R/P |", "|---|---|---|---|---|---|"]
    for name, m in mets.items():
        cells = [f"{a}/{b}" if b else "–" for a, b in m.pinch_success.values()]
        false = "/".join(str(a) for a, _ in m.false_pinch.values())
        rows.append(f"| {name} | " + " | ".join(cells) + f" | {false} |")
    return "\n".join(rows)


def time_alone(frames: np.ndarray, rounds: int) -> dict[str, dict[str, float]]:
    """Per-frame time of the default retargeter run by itself."""
    wall, cpu = [], []
    for _ in range(rounds):
        rt = Retargeter.from_config("right")
        for i, f in enumerate(frames):
            c0, t0 = time.thread_time(), time.perf_counter()
            rt.retarget(f, t=i * DT)
            if i >= CAL:
                wall.append(time.perf_counter() - t0)
                cpu.append(time.thread_time() - c0)
    return {"wall": M.time_stats(wall), "cpu": M.time_stats(cpu)}


def reachability(rt: Retargeter, starts: int = 12) -> dict[str, float]:
    """Smallest thumb-tip ↔ fingertip distance (mm) the hand's kinematics allow within its ROM (multi-start
    L-BFGS-B on the analytic Jacobian).  Collisions are not modelled: 0 means the tip sites can meet."""
    from scipy.optimize import minimize

    kin = rt.kinematics
    ix = kin.keypoint_index
    rng = np.random.default_rng(0)
    out = {}
    for f in M.PINCH_FINGERS:

        def fun(q: np.ndarray, f: str = f) -> tuple[float, np.ndarray]:
            p, jac = kin.fk_jac(q)
            v = p[ix[f"{f}_tip"]] - p[ix["thumb_tip"]]
            d = float(np.linalg.norm(v)) + 1e-12
            return d, (v / d) @ (jac[ix[f"{f}_tip"]] - jac[ix["thumb_tip"]])

        best = min(
            minimize(fun, rng.uniform(rt.lower, rt.upper), jac=True, method="L-BFGS-B",
                     bounds=list(zip(rt.lower, rt.upper, strict=True))).fun
            for _ in range(starts)
        )  # fmt: skip
        out[f] = best * 1e3
    return out


# --- figures ------------------------------------------------------------------------------------------------------
def figures(rt: Retargeter, frames: np.ndarray, outputs: dict, scale: float, img_dir: Path,
            synth: tuple[np.ndarray, list[str], dict] | None = None) -> list[Path]:  # fmt: skip
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    img_dir.mkdir(parents=True, exist_ok=True)
    locals_ = np.array([normalise_landmarks(f, "right")[0] for f in frames])
    bones = [(0, 1), (1, 2), (2, 3), (3, 4), (0, 5), (5, 6), (6, 7), (7, 8), (0, 9), (9, 10), (10, 11), (11, 12),
             (0, 13), (13, 14), (14, 15), (15, 16), (0, 17), (17, 18), (18, 19), (19, 20), (5, 9), (9, 13), (13, 17)]  # fmt: skip
    geo = rt.geometry
    hp = M.human_pinch_distances(locals_)
    picks = [CAL + 5, int(np.argmin(hp[:, 0])), int(np.argmin(hp[:, 2])), int(np.argmin(hp[:, 3]))]
    names = ["orca", "dex vector", "dex DexPilot"]
    colors = {"human": "0.25", "orca": "tab:blue", "dex vector": "tab:orange", "dex DexPilot": "tab:green"}
    fig, axes = plt.subplots(2, len(picks), figsize=(4.2 * len(picks), 8.2), gridspec_kw={"height_ratios": [1.6, 1.0]})
    for col, i in enumerate(picks):
        human = locals_[i] * scale
        skel = {"human": human}
        for n in names:
            q = outputs[n][i]
            if q is not None:
                skel[n] = (geo.landmarks(np.asarray(q)) - geo.wrist) @ geo.rotation
        for row, (a, b, label) in enumerate(((0, 1, "palm view (x, y)"), (1, 2, "side view (y, z)"))):
            ax = axes[row, col]
            for n, pts in skel.items():
                for u, v in bones:
                    ax.plot(pts[[u, v], a] * 1e3, pts[[u, v], b] * 1e3, color=colors[n], lw=2.4 if n == "human" else 1.3,
                            ls="--" if n == "dex DexPilot" else "-", alpha=0.9,
                            label=n if (u, v) == (0, 1) else None)  # fmt: skip
                ax.scatter(pts[[4, 8, 12, 16, 20], a] * 1e3, pts[[4, 8, 12, 16, 20], b] * 1e3, s=16, color=colors[n])
            ax.set_aspect("equal")
            ax.set_xlim(*((-85, 65) if row == 0 else (-10, 200)))
            ax.set_ylim(*((-10, 200) if row == 0 else (-35, 95)))
            ax.grid(alpha=0.3)
            ax.set_xlabel(("x", "y")[row] + " (mm)")
            ax.set_ylabel(("y", "z")[row] + " (mm)")
            if row == 0:
                d = hp[i] * 1e3
                ax.set_title(
                    f"frame {i}: human thumb→I/M/R/P {d[0]:.0f}/{d[1]:.0f}/{d[2]:.0f}/{d[3]:.0f} mm", fontsize=9
                )
            if col == 0:
                ax.text(0.02, 0.98, label, transform=ax.transAxes, va="top", fontsize=9)
    axes[0, 0].legend(loc="lower left", fontsize=8)
    fig.suptitle("Human landmarks (× robot/human hand length) and robot keypoints, wrist frame — real frames")
    fig.tight_layout()
    p1 = img_dir / "retarget_keypoints.png"
    fig.savefig(p1, dpi=110)
    plt.close(fig)

    def pinch_plot(ax_row, loc, outs, title, mark_labels=None):
        hpd = M.human_pinch_distances(loc) * 1e3
        tt = np.arange(len(loc)) * DT
        for k, f in enumerate(M.PINCH_FINGERS):
            ax = ax_row[k]
            ax.plot(tt, hpd[:, k], color=colors["human"], lw=2.2, label="human")
            for n in names:
                qs = outs[n]
                valid = np.array([q is not None for q in qs])
                q = np.array([q if q is not None else np.full(17, np.nan) for q in qs])
                tips = M.robot_points_wrist_frame(rt.kinematics, geo, np.nan_to_num(q), KV_TASKS[:5])
                d = M.pinch_distances(tips)[:, k] * 1e3
                d[~valid] = np.nan
                ax.plot(tt, d, color=colors[n], lw=1.2, label=n)
            ax.axhline(15, color="k", ls=":", lw=0.8)
            ax.set_ylim(0, 120)
            ax.set_ylabel(f"thumb ↔ {f} tip (mm)")
            ax.grid(alpha=0.3)
            if k == 0:
                ax.set_title(title, fontsize=10, loc="left")
        ax_row[-1].set_xlabel("time (s)")

    rows = 2 if synth is not None else 1
    fig, axes = plt.subplots(4, rows, figsize=(7.5 * rows, 9.5), sharex="col", squeeze=False)
    pinch_plot(axes[:, 0], locals_, outputs, "621 real frames (dotted: 15 mm)")
    if synth is not None:
        s_frames, _, s_out = synth
        s_loc = np.array([normalise_landmarks(f, "right")[0] for f in s_frames])
        pinch_plot(axes[:, 1], s_loc, s_out, "synthetic programme: the thumb pinches each fingertip")
    axes[0, 0].legend(loc="upper right", fontsize=8, ncol=2)
    fig.tight_layout()
    p2 = img_dir / "retarget_pinch.png"
    fig.savefig(p2, dpi=110)
    plt.close(fig)
    return [p1, p2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--figures", action="store_true", help="write docs/img/retarget_*.png")
    ap.add_argument("--out", type=Path, default=None, help="also write the report (markdown) here")
    ap.add_argument("--no-solvers", action="store_true", help="skip the scipy solver rows")
    ap.add_argument("--data", type=Path, default=None, help="the real frames (.npz with 'landmarks', (N, 21, 3)); "
                    "default tests/data/human_hand_right_landmarks.npz")  # fmt: skip
    ap.add_argument("--smoke", action="store_true", help="tiny sizes, ~20 s, synthetic frames; figures mean nothing")
    args = ap.parse_args()
    if args.smoke:
        smoke_banner()
        args.rounds = 1

    pinned = _pin_one_core()
    import torch

    torch.set_num_threads(1)
    try:
        from threadpoolctl import threadpool_limits

        threadpool_limits(1)
    except ImportError:  # pragma: no cover
        pass

    synth, synth_labels = load_synthetic()
    real_name = "real"
    if args.smoke:
        real, real_name = synth[::10], "synthetic stand-in (--smoke)"
        synth, synth_labels = synth[::10], synth_labels[::10]
    else:
        real = load_real(args.data)
        if real is None:
            print("(no real frames: pass --data or restore tests/data; synthetic programme only)",
                  file=sys.stderr)  # fmt: skip
    probe = Retargeter.from_config("right")
    wrist = float(probe.neutral[0])
    rot = _root_rotation(probe, wrist)

    def scale_of(frames: np.ndarray) -> float:
        """The peers' scaling factor: what our online calibration measures on the same first frames."""
        loc = np.array([normalise_landmarks(f, "right")[0] for f in frames[:CAL]])
        return M.robot_hand_length(probe.kinematics, probe.geometry) / float(np.median(M.hand_length(loc)))

    load0 = os.getloadavg()[0]
    report = ["# Retargeting benchmark\n",
              f"- date: {datetime.date.today().isoformat()}; machine: {_machine()}; {pinned}; threads: 1",
              "- load average: (filled in at the end)",
              f"- versions: {_versions()}",
              f"- command: `PYTHONPATH=. python benchmarks/bench_retarget.py --rounds {args.rounds}"
              f"{' --figures' if args.figures else ''}{' --smoke' if args.smoke else ''}`", ""]  # fmt: skip
    if real is None:
        report += ["**No real frames on this machine: the synthetic programme only.**", ""]
    figs_in = {}
    for label, frames in (("real", real), ("synthetic", synth)):
        if frames is None:
            continue
        scale = scale_of(frames)
        methods = [Ours("orca"), Ours("orca (no filter)", one_euro={"enabled": False})]
        if label == "real" and not args.no_solvers:
            methods += [Ours("orca lbfgsb", solver="lbfgsb"), Ours("orca slsqp", solver="slsqp")]
        methods += [Dex("dex vector", "vector", scale, rot, wrist), Dex("dex DexPilot", "dexpilot", scale, rot, wrist)]
        rounds = args.rounds if label == "real" else 1
        print(f"[{label}] {len(frames)} frames × {len(methods)} methods × {rounds} rounds ...", file=sys.stderr)
        timing, outputs, evals = run(methods, frames, rounds)
        mets = metrics_of(probe, outputs, frames)
        figs_in[label] = outputs
        if label == "real":
            report += [f"## {len(frames)} {real_name} frames (peers' scaling factor {scale:.3f})", "",
                       fmt_table(timing, mets, evals, "orca", ["dex vector", "dex DexPilot"]), "",
                       "Pinch success: frames where the robot's thumb tip is within 15 mm of the fingertip, among "
                       "the frames where the human's is (– = the human never comes that close); false pinches: "
                       "frames where the robot's is within 15 mm while the human's is more than 30 mm away:", "",
                       success_table(mets, "real frames"), ""]  # fmt: skip
        else:
            report += [f"## Synthetic programme ({len(frames)} frames, thumb pinching each fingertip, scale {scale:.3f})",
                       "", fmt_table(timing, mets, evals, "orca", ["dex vector", "dex DexPilot"]), "",
                       success_table(mets, "synthetic"), ""]  # fmt: skip
    alone_frames, alone_name = (real, real_name) if real is not None else (synth, "synthetic")
    alone = time_alone(alone_frames, args.rounds)
    report += ["## orca alone", "",
               f"The shipped retargeter on the {alone_name} frames with nothing interleaved (the peers' torch and "
               "pinocchio "
               "calls evict its caches in the side-by-side run), same core, after calibration: "
               f"CPU p50 {alone['cpu']['p50_ms']:.3f} ms, p99 {alone['cpu']['p99_ms']:.3f} ms; "
               f"wall p50 {alone['wall']['p50_ms']:.3f} ms, p99 {alone['wall']['p99_ms']:.3f} ms "
               f"({args.rounds} rounds × {len(alone_frames) - CAL} frames).", ""]  # fmt: skip
    reach = reachability(probe, starts=2 if args.smoke else 12)
    report += ["## Reachability", "",
               "Smallest thumb-tip ↔ fingertip distance the Orcahand's kinematics allow inside the range of motion "
               "(collisions not modelled): " + ", ".join(f"{f} {d:.1f} mm" for f, d in reach.items()), ""]  # fmt: skip
    report[2] = (
        f"- load average (1 min) at start / end: {load0:.2f} / {os.getloadavg()[0]:.2f} on {os.cpu_count()} "
        "cores shared with other work: wall times include waiting for the CPU, thread CPU time does not"
    )
    text = "\n".join(report)
    print(text)
    if args.figures and real is None:
        print("\nfigures: skipped (they show the real frames, and there are none)")
    elif args.figures:
        paths = figures(probe, real, figs_in["real"], scale_of(real), ROOT / "docs" / "img",
                        synth=(synth, synth_labels, figs_in["synthetic"]))  # fmt: skip
        print("\nfigures: " + ", ".join(str(p.relative_to(ROOT)) for p in paths))
    if args.out:
        args.out.write_text(text + "\n")


if __name__ == "__main__":
    main()
