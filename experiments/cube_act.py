"""The published experiment, in simulation: 10 demonstrations of in-hand cube reorientation -> ACT -> 10 rollouts.

The published result (orca's predecessor stack, real hand): 10 teleoperated demonstrations, ACT trained with
LeRobot's defaults, 9 of 10 evaluation rollouts succeed.  Here the demonstrations come from ``source=expert``
(no headset), the hand and cube are simulated, and the three stages are orca's own commands:

    orca record task=cube -n 10                      # demonstrations (LeRobot dataset v3)
    orca train dataset.root=... policy=act           # lerobot-train, LeRobot's ACT defaults, offline
    orca eval task=cube policy.path=... eval.episodes=10

``--size full`` is that experiment (224x224 cameras, ``policy=act``: LeRobot's defaults, 100k steps at batch 8;
an accelerator run).  ``--size cpu`` is the version sized for a 2-core CPU: 96x96 cameras, ``policy=act_cpu``
(a smaller transformer, the same ResNet18 backbone), 2000 steps.  Every stage resumes: re-running skips what is
done (the dataset appends missing episodes, a finished checkpoint is reused), so an interrupted run continues.
``--steps N`` beyond the last checkpoint's step continues that training run to step N (lerobot's resume) and
evaluates the new checkpoint beside the earlier ones' evaluations (``results.json`` keeps one per step).

    PYTHONPATH=. python experiments/cube_act.py --size cpu --out outputs/experiments/cube_act_cpu
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from orca.learn.evaluate import EvalReport

os.environ.setdefault("MUJOCO_GL", "egl")
REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

SIZES = {
    "full": {"camera": 224, "policy": "act", "steps": 100_000, "batch_size": 8, "save_freq": 20_000,
             "policy_overrides": []},
    "cpu": {"camera": 64, "policy": "act_cpu", "steps": 6000, "batch_size": 8, "save_freq": 1000,
            "policy_overrides": []},
}  # fmt: skip
#: the held-out seeds: the first 10 are "the 10 held-out seeds", all 50 the wider check (EvalSettings' default seed)
HELD_OUT_SEED = 1_000_000


def say(msg: str) -> None:
    print(f"[{time.strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", choices=sorted(SIZES), default="cpu")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument(
        "--demonstrator",
        choices=("plan", "expert"),
        default="plan",
        help="source of the demonstrations: the offline-optimised plan (default) or the sampling expert",
    )
    ap.add_argument("--demos", type=int, default=10)
    ap.add_argument("--rollouts", type=int, default=10, help="rollouts per checkpoint (the first held-out seeds)")
    ap.add_argument("--final-rollouts", type=int, default=50, help="rollouts of the last checkpoint")
    ap.add_argument(
        "--eval-every",
        type=int,
        default=2000,
        help="also evaluate the checkpoints at multiples of this step (success against training steps)",
    )
    ap.add_argument("--episode-s", type=float, default=10.0, help="longest demonstration / rollout (s)")
    ap.add_argument("--steps", type=int, default=None, help="override the size's training steps")
    ap.add_argument("--camera", type=int, default=None, help="override the size's camera size (px, square)")
    ap.add_argument("--policy", default=None, help="override the size's policy (conf/policy/<name>)")
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="policy field override, e.g. --set n_action_steps=10 (repeatable)",
    )
    ap.add_argument("--device", default="auto")
    ap.add_argument("--num-workers", type=int, default=1)
    ap.add_argument("--no-baseline", action="store_true", help="skip the hold-still baseline")
    args = ap.parse_args()
    size = dict(SIZES[args.size])
    if args.steps:
        size["steps"] = args.steps
    if args.camera:
        size["camera"] = args.camera
    if args.policy:
        size["policy"] = args.policy
    size["policy_overrides"] = [*size["policy_overrides"], *args.set]
    out = (args.out or REPO / "outputs" / "experiments" / f"cube_act_{args.size}").resolve()
    out.mkdir(parents=True, exist_ok=True)
    cam = size["camera"]
    prev = json.loads((out / "results.json").read_text()) if (out / "results.json").is_file() else {}
    results: dict = {
        "experiment": "cube reorientation: demonstrations -> ACT -> rollouts", "size": args.size,
        "date": datetime.date.today().isoformat(), "machine": _machine(), "settings": {**vars(args), **size},
    }  # fmt: skip
    results["settings"]["out"] = str(out)
    results["wall_s"] = dict(prev.get("wall_s") or {})

    # 1. demonstrations
    from orca.learn.recording import record

    root = out / "dataset"
    started = time.perf_counter()
    have = _episodes(root)
    if have < args.demos:
        say(f"recording {args.demos - have} demonstration(s) (source={args.demonstrator}) into {root}")
        rec = record([
            "task=cube", f"source={args.demonstrator}", f"task.camera_width={cam}", f"task.camera_height={cam}",
            f"recorder.root={root}", f"recorder.num_episodes={args.demos - have}",
            f"recorder.episode_time_s={args.episode_s}", "recorder.keyboard=false", "seed=0",
        ], status=False, echo=say)  # fmt: skip
        results["record"] = {
            "demonstrator": args.demonstrator, "saved": rec.episodes_saved, "discarded_failures": rec.discarded,
            "frames": rec.frames,
            "success_rate_over_resets": rec.episodes_saved / max(1, rec.episodes_saved + rec.discarded),
        }  # fmt: skip
        results["wall_s"]["record"] = time.perf_counter() - started
        _save(out, results)
    else:
        say(f"{have} demonstrations already in {root}")
        results["record"] = prev.get("record", {})
    results["dataset"] = _dataset_summary(root)

    # 2. training (lerobot-train): a new run, or the earlier run continued to more steps
    from orca.learn.train import TrainSettings, checkpoint_step, train

    run = out / "train"
    ckpt = run / "checkpoints" / "last" / "pretrained_model"
    policy = _policy_config(size["policy"], size["policy_overrides"])
    legs = list(prev.get("train", {}).get("legs") or [])
    at = checkpoint_step(run) if (ckpt / "config.json").is_file() else 0
    if at < size["steps"]:
        settings = TrainSettings(
            dataset_root=root, policy=policy, steps=size["steps"], batch_size=size["batch_size"], device=args.device,
            num_workers=args.num_workers, output_dir=run, save_freq=min(size["save_freq"], size["steps"]),
            log_freq=max(1, min(100, size["steps"] // 30)), seed=1000, resume=at > 0,
        )  # fmt: skip
        say(f"training {size['policy']} for {size['steps']} steps" + (f" (continuing from step {at})" if at else ""))
        res = train(settings, echo=say)
        legs.append({"from_step": at, "steps": res.steps, "wall_s": res.seconds, "command": res.command,
                     "s_per_step": res.seconds / (res.steps - at)})  # fmt: skip
    else:
        say(f"reusing checkpoint {ckpt} (step {at})")
    step = checkpoint_step(run)
    results["train"] = {"steps": step, "wall_s": sum(leg["wall_s"] for leg in legs), "legs": legs,
                        "final_loss": _final_loss(run), "policy": policy}  # fmt: skip
    results["wall_s"]["train"] = results["train"]["wall_s"]
    _save(out, results)

    # 3. closed-loop evaluation: every checkpoint on the first --rollouts held-out seeds (success against training
    #    steps), the last one on --final-rollouts seeds; evaluations already done are reused
    evals = dict(prev.get("evals") or {})
    for ck in [c for c in _checkpoints(run) if c == step or c % args.eval_every == 0]:
        n = args.final_rollouts if ck == step else args.rollouts
        evals[str(ck)] = _evaluate(run, ck, n, args, out, evals.get(str(ck)) or {})
        results["evals"] = dict(sorted(evals.items(), key=lambda kv: int(kv[0])))
        results["wall_s"]["eval"] = sum(e.get("wall_s", 0.0) for e in evals.values())
        _save(out, results)
    done = evals[str(step)]
    results["eval"] = done
    results["headline"] = {
        "first_10": _subset(done, args.rollouts),
        f"all_{done['episodes']}": _subset(done, done["episodes"]),
    }
    _save(out, results)

    # 4. the floor: a policy that holds the hand still, on the same held-out seeds
    if not args.no_baseline:
        if prev.get("hold_baseline", {}).get("episodes") == args.rollouts:
            results["hold_baseline"] = prev["hold_baseline"]
        else:
            base = hold_baseline(args.rollouts, args.episode_s, seed=HELD_OUT_SEED)
            results["hold_baseline"] = {
                "successes": base.successes, "episodes": base.n, "success_rate": base.rate,
                "wilson95": list(base.interval), "seeds": [e.seed for e in base.episodes],
                "best_alignment_per_episode": [max(e.curve) if e.curve else None for e in base.episodes],
            }  # fmt: skip
        _save(out, results)
    print(json.dumps(results, indent=2, default=str))
    h = results["headline"]
    say(
        f"ACT step {step}: {h['first_10']['successes']}/{h['first_10']['episodes']} on the first held-out seeds, "
        f"{done['successes']}/{done['episodes']} on all ({100 * done['success_rate']:.0f} %, Wilson 95 % "
        f"{100 * done['wilson95'][0]:.0f}-{100 * done['wilson95'][1]:.0f} %); results in {out / 'results.json'}"
    )


def _checkpoints(run: Path) -> list[int]:
    """Steps of the saved checkpoints (``checkpoints/<step>/pretrained_model``), ascending."""
    d = run / "checkpoints"
    steps = (
        [int(p.name) for p in d.iterdir() if p.name.isdigit() and (p / "pretrained_model").is_dir()]
        if d.is_dir()
        else []
    )
    return sorted(steps)


def _subset(ev: dict, n: int) -> dict:
    """Successes and the Wilson interval over the first ``n`` seeds of an evaluation."""
    from orca.learn.stats import wilson_interval

    ok = ev["per_seed_success"][:n]
    lo, hi = wilson_interval(sum(ok), len(ok), 0.95)
    return {"successes": int(sum(ok)), "episodes": len(ok), "success_rate": sum(ok) / len(ok), "wilson95": [lo, hi]}


def _evaluate(run: Path, step: int, n: int, args: argparse.Namespace, out: Path, done: dict) -> dict:
    """``orca eval`` of one checkpoint on the first ``n`` held-out seeds (reused when already done)."""
    from orca.learn.evaluate import run_eval

    if done.get("episodes") == n and Path(done.get("report", "")).is_file():
        say(f"reusing the evaluation of step {step} ({done['successes']}/{n})")
        return done
    say(f"evaluating {n} rollouts of the step-{step} checkpoint")
    started = time.perf_counter()
    ckpt = run / "checkpoints" / f"{step:06d}" / "pretrained_model"
    if not ckpt.is_dir():
        ckpt = run / "checkpoints" / str(step) / "pretrained_model"
    report, eval_dir = run_eval([
        "task=cube", f"policy.path={ckpt}", f"eval.episodes={n}", f"eval.episode_s={args.episode_s}",
        f"eval.output_dir={out / f'eval_step{step:06d}'}", f"policy.device={args.device}", f"eval.seed={HELD_OUT_SEED}",
    ], echo=say)  # fmt: skip
    lo, hi = report.interval
    return {
        "checkpoint_step": step,
        "successes": report.successes, "episodes": report.n, "success_rate": report.rate, "wilson95": [lo, hi],
        "per_seed_success": [bool(e.success) for e in report.episodes],
        "mean_final_alignment": sum(e.final.get("alignment", 0.0) for e in report.episodes) / report.n,
        "best_alignment_per_episode": [max(e.curve) if e.curve else None for e in report.episodes],
        "time_to_success_s": [e.time_to_success_s for e in report.episodes],
        "wall_s": time.perf_counter() - started, "report": str(eval_dir / "report.json"),
        "seeds": [e.seed for e in report.episodes],
    }  # fmt: skip


class HoldStill:
    """The floor a learnt policy must clear: keep commanding the episode's first measured pose (the hand holds
    the pose the reset left it in; commanding each new measurement instead would let it sag under the cube)."""

    def __init__(self) -> None:
        self.pose = None

    def reset(self) -> None:
        self.pose = None

    def select_action(self, observation, task=None, images=None, model=None):
        if self.pose is None:
            self.pose = observation.state
        return self.pose


def hold_baseline(episodes: int, episode_s: float, seed: int) -> EvalReport:
    """``HoldStill`` through the same sink (sim, the cube task, 30 fps) and seeds as the policy's evaluation."""
    from orca.config import compose, load_hand, to_dict
    from orca.learn.evaluate import evaluate
    from orca.learn.tasks import episode_resetter, task_metrics
    from orca.pipeline import make_component
    from orca.pipeline.component import RunContext
    from orca.pipeline.timing import SimClock

    cfg = compose(["task=cube", "sink=sim"])
    task = to_dict(cfg.task)
    ctx = RunContext(hand=load_hand(cfg), rate_hz=30.0, deterministic=True, clock=SimClock(), task=task)
    sink = make_component("sink", to_dict(cfg.sink), ctx)
    sink.start()
    try:
        return evaluate(HoldStill(), sink, episodes=episodes, episode_s=episode_s, seed=seed,
                        metrics=lambda obs: task_metrics(obs, task), resetter=episode_resetter(sink))  # fmt: skip
    finally:
        sink.safe_stop()
        sink.stop()


def _policy_config(name: str, overrides: list[str]) -> dict:
    from orca.config import compose, to_dict

    return to_dict(compose([f"policy={name}", *overrides], config_name="train").policy)


def _episodes(root: Path) -> int:
    try:
        return int(json.loads((root / "meta" / "info.json").read_text())["total_episodes"])
    except (OSError, ValueError, KeyError):
        return 0


def _dataset_summary(root: Path) -> dict:
    info = json.loads((root / "meta" / "info.json").read_text())
    return {"episodes": info["total_episodes"], "frames": info["total_frames"], "fps": info["fps"],
            "seconds": info["total_frames"] / info["fps"], "root": str(root)}  # fmt: skip


def _final_loss(run: Path) -> float | None:
    """The last logged training loss (``loss.csv``, written by ``orca.learn.train``; None when absent)."""
    f = run / "loss.csv"
    rows = f.read_text().splitlines()[1:] if f.is_file() else []
    return float(rows[-1].split(",")[1]) if rows else None


def _machine() -> dict:
    sys.path.insert(0, str(REPO / "benchmarks"))
    from _machine import cpu_model

    model = cpu_model()
    import lerobot
    import torch

    return {"cpu": model, "cores": os.cpu_count(), "python": platform.python_version(), "lerobot": lerobot.__version__,
            "torch": torch.__version__, "cuda": torch.cuda.is_available()}  # fmt: skip


def _save(out: Path, results: dict) -> None:
    tmp = out / "results.json.tmp"
    tmp.write_text(json.dumps(results, indent=2, default=str))
    tmp.replace(out / "results.json")


if __name__ == "__main__":
    main()
