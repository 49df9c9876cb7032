"""Optimise the cube demonstrator's plan offline, once: one joint-target plan that succeeds from the task's resets.

``source=plan`` plays ``models/plans/cube_right.npz`` from every episode's reset.  This script makes that file:

1. **A seed trajectory**: the predictive-sampling expert (``source=expert``'s ``CubePlanner``) turns the cube once
   from the seed-0 reset, at the recording rate (30 Hz).
2. **Robust optimisation**: the trajectory becomes knots every ``--knot-ticks`` ticks (linear in between, the last
   knot held).  Each iteration draws ``--candidates`` perturbed knot sets around the current mean, plays every one
   open-loop from the same ``--resets`` fresh seeded resets of ``OrcaHandRightCubeOrientation-v1`` (the task's own
   reset distribution: hand noise, cube jitter, random yaw), scores them, and moves the mean to the average of the
   best ``--elites`` (the cross-entropy method).  Every 5 iterations the mean is scored on a fixed validation
   batch; the best one is kept.  The score of one rollout: success before any drop (1), red face still up and the
   cube on the palm at the end (0.5), the best alignment before a drop (0.25 x cos), minus 0.2 x time to success.
3. **Check**: the kept plan is played open-loop from ``--check`` seeded resets it never saw; the success rate and
   the mean |jerk| of its commands (beside the expert's) are written into the plan file and printed.

Rollouts use ``mujoco.rollout`` (threaded C), with exactly the tick pattern of the ``sim`` sink at 30 Hz.  Every
iteration is saved (``--out``/``state.npz``), so an interrupted run continues where it stopped.

    PYTHONPATH=. python experiments/cube_plan.py --out outputs/experiments/cube_plan    # ~30 min on 2 cores
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

import numpy as np  # noqa: E402

FPS = 30
VAL_SEEDS = range(5000, 5064)  # validation resets (the check and the evaluations use other seeds)
CHECK_SEED0 = 20_000


def say(msg: str) -> None:
    print(f"[{time.strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


class Bench:
    """Open-loop rollouts of plans from seeded resets of the cube env, scored like the task."""

    def __init__(self, knot_ticks: int, plan_ticks: int, hold_ticks: int, threads: int = 2) -> None:
        import gymnasium as gym
        import mujoco

        import orca.sim.envs  # noqa: F401  (registers the envs)

        self.mj = mujoco
        self.env = gym.make("OrcaHandRightCubeOrientation-v1").unwrapped
        self.m = self.env.model
        self.K, self.T, self.hold = knot_ticks, plan_ticks, hold_ticks
        self.nk = plan_ticks // knot_ticks + 1
        self.spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        self.datas = [mujoco.MjData(self.m) for _ in range(threads)]
        # physics steps per tick, exactly as SimOrcaHand.advance splits 1/30 s into 2 ms steps
        steps, carry, dt = [], 0.0, float(self.m.opt.timestep)
        for _ in range(1 + plan_ticks + hold_ticks):
            total = 1.0 / FPS + carry
            n = int(total / dt + 1e-9)
            carry = total - n * dt
            steps.append(n)
        self.steps = np.array(steps)
        self.ends = np.cumsum(self.steps) - 1
        self.lo, self.hi = self.m.actuator_ctrlrange[:, 0], self.m.actuator_ctrlrange[:, 1]
        self.cos_ok = np.cos(self.env.task.success_angle)
        self.drop_z = self.env.task.drop_height_m

    def reset_states(self, seeds) -> tuple[np.ndarray, np.ndarray]:
        """(full physics states, the reset's hand targets) of seeded resets."""
        states, ctrls = [], []
        for s in seeds:
            self.env.reset(seed=int(s))
            st = np.empty(self.mj.mj_stateSize(self.m, self.spec))
            self.mj.mj_getState(self.m, self.env.data, st, self.spec)
            states.append(st)
            ctrls.append(self.env.data.ctrl.copy())
        return np.array(states), np.array(ctrls)

    def ticks(self, knots: np.ndarray) -> np.ndarray:
        """Per-tick targets of a knot set: what ``source=plan`` sends at 30 Hz (the last knot held)."""
        t = np.minimum(np.arange(self.T + self.hold), self.T)
        i = np.minimum(t // self.K, self.nk - 2)
        w = ((t - i * self.K) / self.K)[:, None]
        return (1.0 - w) * knots[i] + w * knots[i + 1]

    def play(self, knot_sets: list[np.ndarray], resets: tuple[np.ndarray, np.ndarray]) -> dict[str, np.ndarray]:
        """Roll every knot set from every reset; per-rollout success, stay, best alignment, time to success."""
        from mujoco import rollout

        states, hold = resets
        n, r = len(knot_sets), len(states)
        per_tick = np.stack([self.ticks(k) for k in knot_sets])  # (n, ticks, nu)
        # tick 0: the sink holds the reset pose while the source sees the reset scene for the first time
        nu = self.m.nu
        ctrl = np.concatenate(
            [
                np.broadcast_to(hold[None, :, None, :], (n, r, 1, nu)),
                np.broadcast_to(per_tick[:, None], (n, r, per_tick.shape[1], nu)),
            ],
            axis=2,
        )
        ctrl = np.repeat(ctrl.reshape(n * r, -1, self.m.nu), self.steps, axis=1)
        out, _ = rollout.rollout([self.m] * (n * r), self.datas, np.tile(states, (n, 1)), ctrl)
        qp = out[:, self.ends, 1 : 1 + self.m.nq]
        a = self.env._cube_qpos
        quat, z = qp[..., a + 3 : a + 7], qp[..., a + 2]
        align = 1.0 - 2.0 * (quat[..., 1] ** 2 + quat[..., 2] ** 2)
        drop, ok = z < self.drop_z, align >= self.cos_ok
        N = align.shape[1]
        first_drop = np.where(drop.any(1), drop.argmax(1), N)
        first_ok = np.where(ok.any(1), ok.argmax(1), N)
        success = first_ok < first_drop
        best = np.where(np.arange(N)[None] < first_drop[:, None], align, -1.0).max(1)
        stay = ~drop.any(1) & ok[:, -1]
        t_ok = np.where(success, first_ok, N) / N
        score = success + 0.5 * stay + 0.25 * best - 0.2 * t_ok
        shape = (n, r)
        return {"score": score.reshape(shape), "success": success.reshape(shape), "stay": stay.reshape(shape),
                "time_to_success_s": np.where(success, first_ok / FPS, np.nan).reshape(shape)}  # fmt: skip


def seed_trajectory(bench: Bench, ticks: int) -> np.ndarray:
    """The predictive-sampling expert turning the cube from the seed-0 reset (per-tick targets, 30 Hz)."""
    from orca.sim.physics import load_model
    from orca.sources.expert import CubePlanner, ExpertConfig

    env, mj = bench.env, bench.mj
    env.reset(seed=0)
    planner = CubePlanner.for_rate(load_model(env.scene), ExpertConfig(), FPS)
    planner.palm_xy = env._cube_rest[:2].copy()
    rng = np.random.default_rng(0)
    d, cur, out = env.data, env.data.ctrl.copy(), []
    for k in range(ticks):
        cur = planner.step(d.qpos.copy(), d.qvel.copy(), cur, rng)
        d.ctrl[:] = cur
        mj.mj_step(env.model, d, int(bench.steps[k]))
        out.append(cur)
        e = env.evaluate()
        if e["success"] or e["dropped"]:
            break
    say(f"seed trajectory: {len(out)} ticks, success {e['success']}, dropped {e['dropped']}")
    return np.array(out)


def mean_abs_jerk(targets: np.ndarray, fps: float = FPS) -> float:
    """Mean |third time derivative| of per-tick targets (rad/s^3), over joints and ticks."""
    return float(np.abs(np.diff(targets, n=3, axis=0)).mean() * fps**3) if len(targets) > 3 else 0.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=REPO / "outputs" / "experiments" / "cube_plan")
    ap.add_argument("--plan", type=Path, default=REPO / "models" / "plans" / "cube_right.npz", help="plan file written")
    ap.add_argument("--iterations", type=int, default=40)
    ap.add_argument("--candidates", type=int, default=24)
    ap.add_argument("--resets", type=int, default=12)
    ap.add_argument("--elites", type=int, default=6)
    ap.add_argument("--sigma", type=float, default=0.06, help="knot perturbation std (rad)")
    ap.add_argument("--knot-ticks", type=int, default=5)
    ap.add_argument("--plan-ticks", type=int, default=200, help="plan length (ticks at 30 Hz)")
    ap.add_argument("--hold-ticks", type=int, default=60, help="ticks the last knot is held while scoring")
    ap.add_argument("--check", type=int, default=100, help="held-out resets the final plan is checked on")
    args = ap.parse_args()
    from orca.sources.plan import JointPlan

    args.out.mkdir(parents=True, exist_ok=True)
    bench = Bench(args.knot_ticks, args.plan_ticks, args.hold_ticks)
    state_path = args.out / "state.npz"
    seed_path = args.out / "seed_trajectory.npy"
    if seed_path.is_file():
        seed = np.load(seed_path)
    else:
        seed = seed_trajectory(bench, args.plan_ticks)
        np.save(seed_path, seed)
    if state_path.is_file():
        st = np.load(state_path, allow_pickle=False)
        mean, best_knots, it0, best_val = st["mean"], st["best"], int(st["iteration"]), float(st["best_val"])
        history = json.loads(str(st["history"]))
        say(f"continuing at iteration {it0} (best validation score {best_val:.3f})")
    else:
        padded = np.vstack([seed, np.repeat(seed[-1:], args.plan_ticks + 1, 0)])[: args.plan_ticks + 1]
        mean = padded[np.arange(bench.nk) * args.knot_ticks].copy()
        best_knots, it0, best_val, history = mean.copy(), 0, -np.inf, []
    val = bench.reset_states(VAL_SEEDS)
    from tqdm import tqdm

    bar = tqdm(range(it0, args.iterations), initial=it0, total=args.iterations, desc="plan search", unit="it")
    for it in bar:
        rng = np.random.default_rng(10_000 + it)  # iteration-seeded: a resumed run draws what it would have
        resets = bench.reset_states(rng.integers(10_000, 1_000_000, args.resets))
        noise = rng.normal(0.0, args.sigma, (args.candidates, bench.nk, bench.m.nu))
        noise[0] = 0.0  # the mean competes too
        noise[:, 0] = 0.0  # the first knot stays at the reset's neighbourhood
        cands = np.clip(mean[None] + noise, bench.lo, bench.hi)
        res = bench.play(list(cands), resets)
        score = res["score"].mean(1)
        elite = np.argsort(-score)[: args.elites]
        mean = cands[elite].mean(0)
        row = {
            "iteration": it,
            "best_batch_score": float(score[elite[0]]),
            "mean_batch_success": float(res["success"][0].mean()),
        }
        if it % 5 == 4 or it == args.iterations - 1:
            v = bench.play([mean], val)
            row.update(val_score=float(v["score"].mean()), val_success=float(v["success"].mean()))
            if row["val_score"] > best_val:
                best_val, best_knots = row["val_score"], mean.copy()
            bar.write(f"iteration {it}: validation success {row['val_success']:.3f}, score {row['val_score']:.3f}")
        history.append(row)
        np.savez(state_path, mean=mean, best=best_knots, iteration=it + 1, best_val=best_val,
                 history=json.dumps(history))  # fmt: skip
    bar.close()

    check = bench.play([best_knots], bench.reset_states(range(CHECK_SEED0, CHECK_SEED0 + args.check)))
    rate = float(check["success"].mean())
    tts = check["time_to_success_s"][0]
    jerk_plan = mean_abs_jerk(bench.ticks(best_knots)[: args.plan_ticks])
    jerk_expert = mean_abs_jerk(seed)
    summary = {
        "date": datetime.date.today().isoformat(), "check_resets": args.check, "check_seeds_from": CHECK_SEED0,
        "open_loop_success": rate, "median_time_to_success_s": float(np.nanmedian(tts)) if np.isfinite(tts).any() else None,
        "validation_score": best_val, "iterations": args.iterations, "mean_abs_jerk_rad_s3": jerk_plan,
        "expert_mean_abs_jerk_rad_s3": jerk_expert, "knot_period_s": args.knot_ticks / FPS,
    }  # fmt: skip
    JointPlan(knots=best_knots, knot_period_s=args.knot_ticks / FPS,
              meta={"task": "cube", "side": "right", "summary": json.dumps(summary)}).save(args.plan)  # fmt: skip
    (args.out / "summary.json").write_text(json.dumps({**summary, "history": history}, indent=1))
    say(f"plan -> {args.plan}: open-loop success {rate:.1%} over {args.check} held-out resets; mean |jerk| "
        f"{jerk_plan:.0f} rad/s^3 (the expert's seed trajectory: {jerk_expert:.0f})")  # fmt: skip


if __name__ == "__main__":
    main()
