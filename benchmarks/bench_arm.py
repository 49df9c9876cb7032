"""Arm benchmarks: IK time per teleop tick (ours vs dm_control's IK), arm-task env steps/s, sink=arm tick cost.

* **IK per tick** — the Panda + right hand model, the flange following a 5 s, 100 Hz wrist trajectory (a figure of
  eight of ±8 cm with ±0.3 rad of turn), each solve warm-started from the previous one, both solvers asked for the
  same accuracy.  Peer: ``dm_control.utils.inverse_kinematics.qpos_from_site_pose`` (damped least squares on the
  same MuJoCo Jacobians; in place, so no physics copy per call).  Interleaved rounds, medians, per-round ratios,
  BLAS limited to one thread.
* **Env steps/s** — random actions in OrcaPandaCubeStacking-v1 and OrcaOpenArmBimanualLift-v1 (20 ms per step),
  with the orca_sim 0.1.0 hand-only ``OrcaHandRight-v0`` (10 ms per step, meshes) beside them for scale; the
  real-time factor (simulated s per wall s) makes the different step lengths comparable.
* **sink=arm tick** — wrist IK + 10 ms of physics per pipeline tick, from the scheduler's per-node stats.

Run: ``.venv/bin/python benchmarks/bench_arm.py`` (full run: about 1 min on 2 cores); ``--smoke``: tiny sizes,
~10 s, the figures mean nothing (the test suite runs it).  Prints figures; asserts nothing.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

warnings.filterwarnings("ignore")

from _machine import machine, smoke_banner  # noqa: E402 - benchmarks/ is on sys.path when run as a script

import orca.arm  # noqa: E402 - sets the GL backend first
from orca.arm.ik import DLSIK, IKConfig  # noqa: E402
from orca.arm.platforms import get_platform  # noqa: E402

TICKS = 500
DT = 0.01
ROUNDS = 5
#: steps per env measurement, its warm-up, rounds; pipeline ticks of the sink measurement (``--smoke`` shrinks all)
ENV_STEPS, ENV_WARMUP, ENV_ROUNDS, SINK_TICKS = 300, 50, 3, 600


def trajectory(ik: DLSIK, home: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    import mujoco

    p0, q0 = ik.forward(home)
    out = []
    for k in range(TICKS):
        s = 2 * np.pi * k * DT / 5.0
        p = p0 + np.array([0.08 * np.sin(s), 0.08 * np.sin(2 * s), 0.05 * np.sin(3 * s)])
        turn = np.empty(4)
        mujoco.mju_axisAngle2Quat(turn, np.array([0.3, 0.5, 1.0]) / np.linalg.norm([0.3, 0.5, 1.0]), 0.3 * np.sin(s))
        q = np.empty(4)
        mujoco.mju_mulQuat(q, turn, q0)
        out.append((p, q))
    return out


def run_ours(ik: DLSIK, home: np.ndarray, traj) -> tuple[list[float], list[float]]:
    q = home.copy()
    times, errs = [], []
    for p, quat in traj:
        t0 = time.perf_counter()
        res = ik.solve(p, quat, q, max_iters=30)
        times.append(time.perf_counter() - t0)
        q = res.q
        errs.append(res.pos_error)
    return times, errs


def run_dm(physics, site: str, joints: list[str], qadr: np.ndarray, home: np.ndarray, traj, tol: float):
    from dm_control.utils import inverse_kinematics as dmik

    physics.data.qpos[qadr] = home
    times, errs = [], []
    for p, quat in traj:
        t0 = time.perf_counter()
        res = dmik.qpos_from_site_pose(
            physics,
            site,
            target_pos=p,
            target_quat=quat,
            joint_names=joints,
            tol=tol,
            rot_weight=0.25,
            max_steps=30,
            inplace=True,
        )
        times.append(time.perf_counter() - t0)
        errs.append(float(np.linalg.norm(physics.named.data.site_xpos[site] - p)))
        del res
    return times, errs


def pct(xs, q):
    return float(np.percentile(np.asarray(xs), q))


def bench_ik() -> None:
    import mujoco
    from dm_control import mujoco as dm_mujoco

    mount = get_platform("panda_right").mount("right")
    model = mujoco.MjModel.from_xml_path(orca.arm.PANDA_RIGHT_MJCF)
    home = np.array(mount.arm.home)
    physics = dm_mujoco.Physics.from_xml_path(orca.arm.PANDA_RIGHT_MJCF)
    qadr = np.array([model.joint(j).qposadr[0] for j in mount.joint_names])
    joints = list(mount.joint_names)
    print("\nIK per tick (Panda + right hand model, 7 arm joints, 6-D target, warm start, 100 Hz trajectory)")
    # default: orca's teleop tolerances (0.5 mm, 5 mrad) vs dm_control at tol 5e-4; strict: both to ~1e-5
    for label, cfg, dm_tol in (("default", IKConfig(), 5e-4), ("strict", IKConfig(pos_tol=1e-5, rot_tol=1e-4), 1e-5)):
        ik = DLSIK(model, mount.flange_site, mount.joint_names, cfg, rest=mount.arm.home)
        traj = trajectory(ik, home)
        run_ours(ik, home, traj[: min(50, TICKS)])
        run_dm(physics, mount.flange_site, joints, qadr, home, traj[: min(50, TICKS)], dm_tol)
        ours_t, dm_t, ratios, ours_e, dm_e = [], [], [], [], []
        for _ in range(ROUNDS):
            t1, e1 = run_ours(ik, home, traj)
            t2, e2 = run_dm(physics, mount.flange_site, joints, qadr, home, traj, dm_tol)
            ours_t += t1
            dm_t += t2
            ours_e += e1
            dm_e += e2
            ratios.append(statistics.median(t2) / statistics.median(t1))
        print(f"  [{label}] {'solver':32s} {'p50 ms':>8s} {'p99 ms':>8s} {'p50 err mm':>11s} {'p99 err mm':>11s}")
        for name, t, e in (("orca DLSIK", ours_t, ours_e), ("dm_control qpos_from_site_pose", dm_t, dm_e)):
            print(
                f"  {'':{len(label) + 3}s}{name:32s} {1e3 * pct(t, 50):8.3f} {1e3 * pct(t, 99):8.3f} "
                f"{1e3 * pct(e, 50):11.4f} {1e3 * pct(e, 99):11.4f}"
            )
        print(f"  {'':{len(label) + 3}s}speed-up (median of per-round ratios): {statistics.median(ratios):.1f}x")
    print("  goal: <= 0.5 ms per tick")


def steps_per_s(env, n: int) -> float:
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    acts = [env.action_space.sample() for _ in range(n)]
    del rng
    t0 = time.perf_counter()
    for a in acts:
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()
    return n / (time.perf_counter() - t0)


def bench_envs() -> None:
    import gymnasium as gym

    envs = {eid: gym.make(eid) for eid in ("OrcaPandaCubeStacking-v1", "OrcaOpenArmBimanualLift-v1")}
    peer = None
    try:
        import orca_sim

        orca_sim.register_envs()
        peer = gym.make("OrcaHandRight-v0")
        envs["orca_sim OrcaHandRight-v0 (peer, hand only)"] = peer
    except Exception as e:  # noqa: BLE001 - the peer is optional
        print(f"  (orca_sim peer unavailable: {type(e).__name__}: {e})")
    rates: dict[str, list[float]] = {k: [] for k in envs}
    for env in envs.values():
        steps_per_s(env, ENV_WARMUP)
    for _ in range(ENV_ROUNDS):
        for name, env in envs.items():
            rates[name].append(steps_per_s(env, ENV_STEPS))
    print("\nEnv steps/s (random actions, 1 process)")
    print(f"  {'env':46s} {'nu':>4s} {'step ms':>8s} {'steps/s':>9s} {'real-time x':>12s}")
    for name, env in envs.items():
        u = env.unwrapped
        dt = float(getattr(u, "dt", 0.0) or u.model.opt.timestep * getattr(u, "frame_skip", 1))
        r = statistics.median(rates[name])
        print(f"  {name:46s} {u.model.nu:4d} {1e3 * dt:8.1f} {r:9.0f} {r * dt:12.1f}")
    for env in envs.values():
        env.close()


def bench_sink() -> None:
    from orca.config import compose
    from orca.pipeline import build_pipeline

    for platform in ("panda", "openarm"):
        cfg = compose(
            [
                "source=synthetic",
                "sink=arm",
                f"platform={platform}",
                "pipeline.deterministic=true",
                "pipeline.status=false",
            ]
        )
        report = build_pipeline(cfg).run(max_ticks=SINK_TICKS)
        node = report.node("sink")
        print(
            f"  sink=arm platform={platform:8s} p50 {node.p50_ms:.3f} ms  p99 {node.p99_ms:.3f} ms per tick "
            "(wrist IK + 10 ms of physics)"
        )


def main() -> None:
    global TICKS, ROUNDS, ENV_STEPS, ENV_WARMUP, ENV_ROUNDS, SINK_TICKS
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help="tiny sizes, ~10 s; figures mean nothing")
    if ap.parse_args().smoke:
        smoke_banner()
        TICKS, ROUNDS, ENV_STEPS, ENV_WARMUP, ENV_ROUNDS, SINK_TICKS = 30, 1, 20, 5, 1, 30
    import gymnasium
    import mujoco

    try:
        from threadpoolctl import threadpool_limits

        limiter = threadpool_limits(limits=1)
    except ImportError:
        limiter = None
    print("orca arm benchmarks")
    print(f"  machine: {machine()}")
    from importlib.metadata import version

    print(
        f"  mujoco {mujoco.__version__}, dm_control {version('dm_control')}, orca_sim {version('orca_sim')}, "
        f"gymnasium {gymnasium.__version__}, numpy {np.__version__}; BLAS threads: 1"
    )
    bench_ik()
    bench_envs()
    print("\nPipeline")
    bench_sink()
    del limiter


if __name__ == "__main__":
    main()
