"""Demonstrations and evaluation rollouts per hour: one worker against two (``workers=2``) on this machine.

Runs the commands a user runs, end to end, timed by the wall clock: process start-up, simulation, rendering,
encoding, and for the sharded runs the merge (lerobot's ``aggregate_datasets``) or the joined report.

1. **Demonstrations/hour**: ``orca record task=cube -n N`` (the plan demonstrator, the task's two 224x224
   cameras, episodes kept whatever their outcome so both runs record the same N) against the same command with
   ``workers=2``; both with ``sink.episode_clock=true``, so the two datasets are the same episodes (checked).
2. **Evaluation rollouts/hour**: ``orca eval`` of a small ACT (trained here for a few steps on the recorded
   demonstrations: the cost of a rollout is the simulation, rendering and one forward pass per step, not how well
   the policy does) over M seeds, against ``workers=2``; the two reports are checked equal.

python benchmarks/bench_cluster.py [--episodes 6 --rollouts 8]; full run: about 12 min on an idle 2-core machine.
--smoke: 2 half-second episodes and 2 half-second rollouts at 32x32, ~3 min; the figures mean nothing.
On a machine shared with other work the 2-worker figure is what the other work leaves over: the load average
is printed before and after each run.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, smoke_banner  # noqa: E402 - benchmarks/ on sys.path


def orca(*args: str, timeout: float = 3600) -> tuple[float, subprocess.CompletedProcess]:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep),
               HF_HUB_OFFLINE="1", MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))  # fmt: skip
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "orca.cli", *args], capture_output=True, text=True, env=env,
                          timeout=timeout, stdin=subprocess.DEVNULL, check=False)  # fmt: skip
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.exit(f"orca {' '.join(args)} failed ({proc.returncode}):\n{proc.stderr[-3000:]}")
    return wall, proc


HEADER = f"{'what':<16}{'workers':>8}{'count':>7}{'frames':>8}{'wall s':>9}{'per hour':>10}{'load before/after':>20}"


def load() -> str:
    return f"{os.getloadavg()[0]:.1f}" if hasattr(os, "getloadavg") else "?"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--episodes", type=int, default=6, help="demonstrations per run")
    ap.add_argument("--rollouts", type=int, default=8, help="evaluation rollouts per run")
    ap.add_argument("--smoke", action="store_true", help="tiny sizes (the test suite runs this)")
    a = ap.parse_args()
    if a.smoke:
        smoke_banner()
        a.episodes, a.rollouts = 2, 2
    print(f"machine: {machine()}")
    print("note: a shared machine (other jobs running) makes these figures lower bounds; load average shown per run\n")
    size = ["task.camera_width=32", "task.camera_height=32", "recorder.episode_time_s=0.5"] if a.smoke else []
    rec = ["record", "task=cube", *size, "recorder.discard_failures=false", "sink.episode_clock=true", "-q",
           "-n", str(a.episodes)]  # fmt: skip
    rows: list[tuple] = []
    print(HEADER, flush=True)

    def add(row: tuple) -> None:  # printed at once: a long run shows its figures as they come
        rows.append(row)
        what, w, n, frames, wall, lb, la = row
        print(f"{what:<16}{w:>8}{n:>7}{frames:>8}{wall:>9.1f}{3600 * n / wall:>10.0f}{lb + ' / ' + la:>20}", flush=True)

    with tempfile.TemporaryDirectory(prefix="bench_cluster_") as tmp:
        tmp_p = Path(tmp)
        roots = {}
        for workers in (1, 2):
            root = tmp_p / f"ds{workers}"
            before = load()
            wall, _ = orca(*rec, *(["workers=2"] if workers == 2 else []), "--root", str(root))
            info = json.loads((root / "meta" / "info.json").read_text())
            roots[workers] = root
            add(("demonstrations", workers, info["total_episodes"], info["total_frames"], wall, before, load()))
        same = _same_dataset(roots[1], roots[2])
        # a small policy on those demonstrations (what it has learnt does not matter to the cost of a rollout)
        out = tmp_p / "train"
        steps = "1" if a.smoke else "20"
        orca("train", f"dataset.root={roots[1]}", "policy=act_cpu", "policy.dim_model=64", "policy.n_heads=2",
             "policy.dim_feedforward=128", "policy.chunk_size=10", "policy.n_action_steps=10", f"steps={steps}",
             "batch_size=2", "num_workers=0", f"save_freq={steps}", "log_freq=1", f"output_dir={out}")  # fmt: skip
        ev = ["eval", "task=cube", f"policy.path={out}", f"eval.episodes={a.rollouts}",
              f"eval.episode_s={0.5 if a.smoke else 3}", "eval.seed=1000000", "sink.episode_clock=true"]  # fmt: skip
        reports = {}
        for workers in (1, 2):
            d = tmp_p / f"eval{workers}"
            before = load()
            wall, _ = orca(*ev, *(["workers=2"] if workers == 2 else []), f"eval.output_dir={d}")
            rep = json.loads((d / "report.json").read_text())
            reports[workers] = rep
            frames = sum(e["steps"] for e in rep["per_episode"])
            add(("eval rollouts", workers, rep["episodes"], frames, wall, before, load()))
        same_eval = _strip(reports[1]) == _strip(reports[2])
    for what in ("demonstrations", "eval rollouts"):
        one, two = (r[4] for r in rows if r[0] == what)
        print(f"{what}: 2 workers take {two / one:.2f} x the wall time of 1 ({one / two:.2f} x the rate)")
    print(f"the 2-worker dataset equals the 1-worker one episode for episode: {same}")
    print(f"the 2-worker eval report equals the 1-worker one (wall time aside): {same_eval}")
    if not (same and same_eval):
        sys.exit("the sharded results differ from the serial ones")


def _strip(report: dict) -> dict:
    rep = {k: v for k, v in report.items() if k != "wall_s"}
    rep["per_episode"] = [{**e, "video": e["video"] and Path(e["video"]).name} for e in report["per_episode"]]
    return rep


def _same_dataset(a: Path, b: Path) -> bool:
    import logging

    import numpy as np

    logging.getLogger("lerobot").setLevel(logging.ERROR)
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    da, db = (LeRobotDataset("local/x", root=r, video_backend="pyav") for r in (a, b))
    if da.num_frames != db.num_frames or list(da.meta.episodes["length"]) != list(db.meta.episodes["length"]):
        return False
    for i in range(0, da.num_frames, max(1, da.num_frames // 40)):  # a sample of frames, pictures included
        x, y = da[i], db[i]
        for k in ("observation.state", "action", *[k for k in x if k.startswith("observation.images.")]):
            if not np.array_equal(x[k].numpy(), y[k].numpy()):
                return False
    return True


if __name__ == "__main__":
    main()
