"""Pictures for docs/learn.md, made from an experiment's own outputs (dataset, rollout videos, eval report).

PYTHONPATH=. python experiments/figures.py outputs/experiments/cube_act_cpu docs/img
"""

from __future__ import annotations

import json
import logging
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def dataset_strip(root: Path, out: Path, episodes: int = 3, per_episode: int = 4) -> Path:
    """Frames of the first episodes (top camera over wrist camera), start to end, as the dataset stores them."""
    logging.getLogger("lerobot.utils.import_utils").setLevel(logging.ERROR)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("local/orca-cube", root=root, video_backend="pyav")
    eps = ds.meta.episodes
    n = min(episodes, ds.num_episodes)
    fig, axes = plt.subplots(n, per_episode, figsize=(2.1 * per_episode, 2.3 * n), dpi=110, squeeze=False)
    for e in range(n):
        start, stop = int(eps["dataset_from_index"][e]), int(eps["dataset_to_index"][e])
        for j, idx in enumerate(np.linspace(start, stop - 1, per_episode).astype(int)):
            f = ds[int(idx)]
            top = f["observation.images.top"].permute(1, 2, 0).numpy()
            wrist = f["observation.images.wrist"].permute(1, 2, 0).numpy()
            ax = axes[e][j]
            ax.imshow(np.concatenate([top, wrist], axis=0))
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(f"ep {e}  t={float(f['timestamp']):.1f}s", fontsize=8)
    fig.suptitle(f"{ds.num_episodes} expert demonstrations, {ds.fps} fps (top / wrist camera)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out


def rollout_strip(report: Path, out: Path, frames: int = 5, success: bool = True) -> Path | None:
    """Frames of the first successful (``success``) or failed rollout from its video; None when there is none."""
    import av
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rep = json.loads(report.read_text())
    eps = rep["per_episode"]
    ep = next((e for e in eps if bool(e["success"]) == success), None)
    if ep is None:
        return None
    with av.open(ep["video"]) as c:
        imgs = [f.to_ndarray(format="rgb24") for f in c.decode(video=0)]
    pick = np.linspace(0, len(imgs) - 1, frames).astype(int)
    fig, axes = plt.subplots(1, frames, figsize=(2.6 * frames, 1.9), dpi=110)
    for ax, i in zip(axes, pick, strict=True):
        ax.imshow(imgs[i])
        ax.set_xticks([])
        ax.set_yticks([])
    status = "success" if ep["success"] else "failure"
    fig.suptitle(f"policy rollout, episode {ep['index']} (seed {ep['seed']}): {status}", fontsize=9)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out


def checkpoints_figure(results: dict, out: Path) -> Path | None:
    """How far each rollout turned the cube (best alignment of the red face with up), per training checkpoint, beside
    the hold-still floor; successes counted above the points.  None when there is no evaluation to show."""
    evals = results.get("evals") or (
        {} if not results.get("eval") else {str(results["train"]["steps"]): results["eval"]}
    )
    if not evals:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    columns = [(f"ACT\n{int(k):,} steps", v) for k, v in sorted(evals.items(), key=lambda kv: int(kv[0]))]
    if results.get("hold_baseline", {}).get("best_alignment_per_episode"):
        columns.insert(0, ("hold still", results["hold_baseline"]))
    fig, ax = plt.subplots(figsize=(max(4.8, 1.6 + 1.5 * len(columns)), 3.6), dpi=110)
    rng = np.random.default_rng(0)
    for x, (label, ev) in enumerate(columns):
        best = np.array([b for b in ev["best_alignment_per_episode"] if b is not None], float)
        color = "tab:gray" if label == "hold still" else "tab:blue"
        ax.scatter(x + rng.uniform(-0.12, 0.12, len(best)), best, s=22, color=color)
        ax.text(x, 1.1, f"{ev['successes']}/{ev['episodes']} succeed", ha="center", fontsize=8)
    from omegaconf import OmegaConf

    angle = float(OmegaConf.load(REPO / "conf" / "task" / "cube.yaml").success_angle_deg)
    ax.axhline(np.cos(np.radians(angle)), color="tab:green", lw=1, ls="--")
    ax.text(len(columns) - 0.5, np.cos(np.radians(angle)) - 0.09, f"success: within {angle:g}° of up", fontsize=7,
            ha="right", color="tab:green")  # fmt: skip
    ax.set_xticks(range(len(columns)), [c[0] for c in columns], fontsize=8)
    ax.set_xlim(-0.5, len(columns) - 0.5)
    ax.set_ylim(-1.05, 1.22)
    ax.set_ylabel("best alignment of the red face with up")
    ax.set_title("held-out rollouts, one point each", fontsize=9)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out


def success_by_steps_figure(results: dict, out: Path, extra: dict | None = None) -> Path | None:
    """Success rate (with its Wilson 95 % interval) of every evaluated checkpoint against its training step."""
    evals = dict(results.get("evals") or {})
    for k, v in (extra or {}).items():  # more checkpoints (experiments/cube_ablations.py --steps)
        evals.setdefault(k, v)
    if not evals:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = sorted(int(k) for k in evals)
    rate = np.array([evals[str(k)]["success_rate"] for k in steps])
    lo = np.array([evals[str(k)]["wilson95"][0] for k in steps])
    hi = np.array([evals[str(k)]["wilson95"][1] for k in steps])
    n = [evals[str(k)]["episodes"] for k in steps]
    fig, ax = plt.subplots(figsize=(5.2, 3.4), dpi=110)
    ax.errorbar(steps, 100 * rate, yerr=[100 * (rate - lo), 100 * (hi - rate)], fmt="o-", capsize=3, label="ACT")
    for k, r, m in zip(steps, rate, n, strict=True):
        ax.annotate(f"{round(r * m)}/{m}", (k, 100 * r), textcoords="offset points", xytext=(0, 8), ha="center",
                    fontsize=7)  # fmt: skip
    base = results.get("hold_baseline")
    if base:
        ax.axhline(100 * base["success_rate"], color="tab:gray", ls=":", label="hold still")
    ax.axhline(90, color="tab:green", ls="--", lw=1, label="published 9/10")
    ax.set_xlabel("training steps")
    ax.set_ylabel("successful held-out rollouts (%)")
    ax.set_ylim(-5, 105)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title("success against training steps (error bars: Wilson 95 %)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out


def _latest_report(exp: Path) -> Path | None:
    """The evaluation of the experiment's newest checkpoint (``results.json``), else ``eval/report.json``."""
    results = exp / "results.json"
    if results.is_file():
        report = Path(json.loads(results.read_text()).get("eval", {}).get("report", ""))
        if report.is_file():
            return report
    report = exp / "eval" / "report.json"
    return report if report.is_file() else None


def main() -> None:
    exp = Path(sys.argv[1])
    img = Path(sys.argv[2]) if len(sys.argv) > 2 else REPO / "docs" / "img"
    img.mkdir(parents=True, exist_ok=True)
    print(dataset_strip(exp / "dataset", img / "learn_dataset.png"))
    loss = exp / "train" / "loss.png"  # written by orca.learn.train
    if loss.is_file():
        (img / "learn_loss.png").write_bytes(loss.read_bytes())
        print(img / "learn_loss.png")
    if (exp / "results.json").is_file():
        picture = checkpoints_figure(json.loads((exp / "results.json").read_text()), img / "learn_checkpoints.png")
        if picture is not None:
            print(picture)
        abl = exp / "ablations.json"
        extra = json.loads(abl.read_text()).get("checkpoints") if abl.is_file() else None
        picture = success_by_steps_figure(json.loads((exp / "results.json").read_text()), img / "learn_success_steps.png",
                                          extra)  # fmt: skip
        if picture is not None:
            print(picture)
    report = _latest_report(exp)
    if report is not None:
        print(rollout_strip(report, img / "learn_rollout.png", success=True))
        print(rollout_strip(report, img / "learn_rollout_failure.png", success=False))
        plot = report.parent / "alignment.png"
        if plot.is_file():
            (img / "learn_eval_alignment.png").write_bytes(plot.read_bytes())
            print(img / "learn_eval_alignment.png")


if __name__ == "__main__":
    main()
