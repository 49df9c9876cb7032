"""Ablations of the cube experiment on the same held-out seeds: more checkpoints, and how the policy's chunks run.

    PYTHONPATH=. python experiments/cube_ablations.py outputs/experiments/cube_act_cpu --steps 1000 \
        --variant n_action_steps=20 --variant temporal_ensemble_coeff=0.01,n_action_steps=1 --rollouts 50

* ``--steps``: evaluate more saved checkpoints of the experiment's training run (``--checkpoint-rollouts`` seeds).
* ``--variant``: the experiment's last checkpoint, the same weights, with execution settings of the policy's
  ``config.json`` changed (``n_action_steps``: actions executed per chunk; ``temporal_ensemble_coeff``: ACT's
  temporal ensembling, which needs ``n_action_steps=1``), on ``--rollouts`` seeds.

Every evaluation goes through ``orca eval`` on the experiment's held-out seeds (from 1,000,000) and is written to
``<experiment>/ablations.json``; ones already there are reused.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "experiments"))

from cube_act import HELD_OUT_SEED, say  # noqa: E402


def _variant_checkpoint(src: Path, dst: Path, changes: dict[str, object]) -> Path:
    """A copy of the checkpoint ``src`` whose ``config.json`` has ``changes`` (the weights are the same)."""
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(src, dst)
    cfg_path = dst / "config.json"
    cfg = json.loads(cfg_path.read_text())
    unknown = [k for k in changes if k not in cfg]
    if unknown:
        raise SystemExit(f"--variant: {unknown[0]!r} is not a field of the policy config ({', '.join(sorted(cfg))})")
    cfg.update(changes)
    cfg_path.write_text(json.dumps(cfg, indent=2))
    return dst


def _parse_variant(text: str) -> dict[str, object]:
    out: dict[str, object] = {}
    for part in text.split(","):
        key, _, value = part.partition("=")
        if not value:
            raise SystemExit(f"--variant {text!r}: use KEY=VALUE[,KEY=VALUE]")
        out[key.strip()] = json.loads(value) if value.strip() not in ("null", "None") else None
    return out


def _eval(ckpt: Path, n: int, out: Path, episode_s: float) -> dict:
    from orca.learn.evaluate import run_eval

    started = time.perf_counter()
    report, eval_dir = run_eval([
        "task=cube", f"policy.path={ckpt}", f"eval.episodes={n}", f"eval.episode_s={episode_s}",
        f"eval.output_dir={out}", f"eval.seed={HELD_OUT_SEED}",
    ], echo=say)  # fmt: skip
    lo, hi = report.interval
    return {"successes": report.successes, "episodes": report.n, "success_rate": report.rate, "wilson95": [lo, hi],
            "per_seed_success": [bool(e.success) for e in report.episodes],
            "best_alignment_per_episode": [max(e.curve) if e.curve else None for e in report.episodes],
            "time_to_success_s": [e.time_to_success_s for e in report.episodes],
            "wall_s": time.perf_counter() - started, "report": str(eval_dir / "report.json")}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("experiment", type=Path)
    ap.add_argument("--steps", type=int, action="append", default=[], help="another checkpoint to evaluate")
    ap.add_argument("--checkpoint-rollouts", type=int, default=10)
    ap.add_argument("--variant", action="append", default=[], help="KEY=VALUE[,KEY=VALUE] on the last checkpoint")
    ap.add_argument("--rollouts", type=int, default=50)
    ap.add_argument("--episode-s", type=float, default=10.0)
    args = ap.parse_args()
    exp = args.experiment.resolve()
    path = exp / "ablations.json"
    done = json.loads(path.read_text()) if path.is_file() else {"checkpoints": {}, "variants": {}}
    ckpts = exp / "train" / "checkpoints"
    for step in args.steps:
        key = str(step)
        if done["checkpoints"].get(key, {}).get("episodes") == args.checkpoint_rollouts:
            continue
        say(f"checkpoint {step}: {args.checkpoint_rollouts} rollouts")
        done["checkpoints"][key] = _eval(ckpts / f"{step:06d}" / "pretrained_model", args.checkpoint_rollouts,
                                         exp / f"ablation_step{step:06d}", args.episode_s)  # fmt: skip
        path.write_text(json.dumps(done, indent=1))
    last = (ckpts / "last").resolve()
    for text in args.variant:
        changes = _parse_variant(text)
        key = f"{last.name}:" + ",".join(f"{k}={v}" for k, v in changes.items())
        if done["variants"].get(key, {}).get("episodes") == args.rollouts:
            continue
        say(f"variant {key}: {args.rollouts} rollouts")
        ckpt = _variant_checkpoint(
            last / "pretrained_model", exp / "variants" / key.replace(":", "_").replace(",", "_"), changes
        )
        done["variants"][key] = {
            "changes": changes,
            **_eval(ckpt, args.rollouts, ckpt.with_name(ckpt.name + "_eval"), args.episode_s),
        }
        path.write_text(json.dumps(done, indent=1))
    for kind in ("checkpoints", "variants"):
        for key, ev in done[kind].items():
            lo, hi = ev["wilson95"]
            print(
                f"{kind[:-1]} {key}: {ev['successes']}/{ev['episodes']} (Wilson 95 % {100 * lo:.0f}-{100 * hi:.0f} %)"
            )


if __name__ == "__main__":
    main()
