"""Simulation throughput, side by side with the peer orca-sim (PyPI 0.1.0, ``OrcaHandRight-v0``).

    PYTHONPATH=. python benchmarks/bench_sim.py            # full run: about 3 min on 2 cores
    PYTHONPATH=. python benchmarks/bench_sim.py --quick    # fewer rounds, about 1 min
    PYTHONPATH=. python benchmarks/bench_sim.py --smoke    # tiny sizes, ~20 s (the test suite runs it)

Measures, interleaved (ours, peer, ours, peer, ...) with medians over rounds and the median of per-round ratios:

1. env steps/s through ``gym.make`` (wrappers included), a fresh 17-D target every step, 2 ms x 5 for both;
   the hand env with each collision set (legacy, primitive, convex, mesh) against the peer's hand env, and our
   cube env (the peer 0.1.0 ships no cube env: its ratio is
   against the peer's hand env, the only one it has);
2. rendering fps of two 224x224 cameras per frame (ours: ``top`` + ``wrist``, the CAD meshes; the peer has no cameras, so two
   free cameras on its scene with the same renderer settings: shadows and reflections off), plus the peer's own
   ``render()`` as shipped (one 240x320 frame, default flags) for reference;
3. vector-env throughput (total env steps/s) for 1, 2, 4, 8 envs, Sync and Async.

Everything runs single-threaded per process (MuJoCo steps are single-threaded); Async uses one process per env.
"""

from __future__ import annotations

import argparse
import datetime
import functools
import os
import platform
import statistics
import time
import warnings
from collections.abc import Callable

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

import numpy as np
from _machine import machine, smoke_banner  # benchmarks/ is on sys.path when run as a script

warnings.filterwarnings("ignore")

PEER_ID = "OrcaHandRight-v0"


def versions() -> str:
    from importlib.metadata import PackageNotFoundError, version

    out = []
    for pkg in ("mujoco", "gymnasium", "orca-sim", "numpy"):
        try:
            out.append(f"{pkg} {version(pkg)}")
        except PackageNotFoundError:
            out.append(f"{pkg} ?")
    return ", ".join(out)


def make_ours(env_id: str, **kw):
    import gymnasium as gym

    import orca.sim  # noqa: F401

    return gym.make(env_id, **kw)


def make_peer(**kw):
    import gymnasium as gym
    import orca_sim

    if PEER_ID not in gym.registry:
        orca_sim.register_envs()
    return gym.make(PEER_ID, **kw)


def actions_for(env, n: int, seed: int = 0) -> np.ndarray:
    """``n`` random targets inside this env's own action box (same fractions of the range for every env)."""
    frac = np.random.default_rng(seed).uniform(0.0, 1.0, size=(n, env.action_space.shape[0]))
    lo, hi = env.action_space.low, env.action_space.high
    return (lo + frac * (hi - lo)).astype(np.float32)


def steps_per_s(env, n: int) -> float:
    acts = actions_for(env, n)
    env.reset(seed=0)
    t = time.perf_counter()
    for a in acts:
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()
    return n / (time.perf_counter() - t)


def interleave(fns: dict[str, Callable[[], float]], rounds: int) -> dict[str, list[float]]:
    out: dict[str, list[float]] = {k: [] for k in fns}
    for _ in range(rounds):
        for k, f in fns.items():
            out[k].append(f())
    return out


def ratio(a: list[float], b: list[float]) -> float:
    return statistics.median(x / y for x, y in zip(a, b, strict=True))


COLLISION_SETS = ("legacy", "primitive", "convex", "mesh")


def bench_steps(rounds: int, n: int, warmup: int = 300) -> list[tuple[str, float, float | None]]:
    """The hand env with each collision set (``collision=``; default ``convex``), the cube env (``legacy``), the peer."""
    envs = {c: make_ours("OrcaHandRight-v1", collision=c) for c in COLLISION_SETS}
    envs["cube"] = make_ours("OrcaHandRightCubeOrientation-v1")
    envs["peer"] = make_peer()
    for e in envs.values():  # warm-up
        steps_per_s(e, warmup)
    res = interleave({k: (lambda e=e: steps_per_s(e, n)) for k, e in envs.items()}, rounds)
    rows: list[tuple[str, float, float | None]] = [
        ("peer orca-sim OrcaHandRight-v0 (mesh collisions)", statistics.median(res["peer"]), None)
    ]
    for c in COLLISION_SETS:
        default = " (default)" if c == "primitive" else ""
        rows.append(
            (f"orca OrcaHandRight-v1, collision={c}{default}", statistics.median(res[c]), ratio(res[c], res["peer"]))
        )
    rows.append(
        (
            "orca OrcaHandRightCubeOrientation-v1 (collision=legacy)",
            statistics.median(res["cube"]),
            ratio(res["cube"], res["peer"]),
        )
    )
    return rows


def _render_fps(render_frame: Callable[[], object], step: Callable[[], object], frames: int) -> float:
    render_frame()
    t = time.perf_counter()
    for _ in range(frames):
        step()
        render_frame()
    return frames / (time.perf_counter() - t)


def bench_render(rounds: int, frames: int) -> list[tuple[str, float, float | None]]:
    import mujoco

    ours = make_ours("OrcaHandRightCubeOrientation-v1", render_mode="rgb_array").unwrapped
    ours.reset(seed=0)
    act = ours.nominal_hand_pose().astype(np.float32)

    def ours_frame():
        return ours.render_cameras(("top", "wrist"), 224, 224)

    peer_env = make_peer(render_mode="rgb_array")
    peer_env.reset(seed=0)
    peer = peer_env.unwrapped
    renderer = mujoco.Renderer(peer.model, 224, 224)
    cams = []
    for az in (90.0, 180.0):
        c = mujoco.MjvCamera()
        mujoco.mjv_defaultFreeCamera(peer.model, c)
        c.azimuth = az
        cams.append(c)
    peer_act = actions_for(peer_env, 1)[0]

    def peer_frame():
        for c in cams:
            renderer.update_scene(peer.data, camera=c)
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
            renderer.render()

    res = interleave({
        "ours": lambda: _render_fps(ours_frame, lambda: ours.step(act), frames),
        "peer": lambda: _render_fps(peer_frame, lambda: peer.step(peer_act), frames),
        "peer_shipped": lambda: _render_fps(peer_env.render, lambda: peer.step(peer_act), max(5, frames // 4)),
    }, rounds)  # fmt: skip
    return [
        ("peer, its render() as shipped (1 x 240x320, default flags)", statistics.median(res["peer_shipped"]), None),
        ("peer scene, 2 x 224x224, shadows/reflections off", statistics.median(res["peer"]), None),
        ("orca cube env, top + wrist 224x224", statistics.median(res["ours"]), ratio(res["ours"], res["peer"])),
    ]


def _vector_throughput(make: Callable[[], object], num: int, mode: str, n: int, warmup: int = 20) -> float:
    import gymnasium as gym

    if mode == "sync":
        envs = gym.vector.SyncVectorEnv([make] * num)
    else:
        envs = gym.vector.AsyncVectorEnv([make] * num, context="forkserver")
    try:
        envs.reset(seed=0)
        envs.action_space.seed(0)
        acts = [envs.action_space.sample() for _ in range(64)]
        for k in range(warmup):
            envs.step(acts[k % 64])
        t = time.perf_counter()
        for k in range(n):
            envs.step(acts[k % 64])
        return n * num / (time.perf_counter() - t)
    finally:
        envs.close()


def _ours_hand():
    return make_ours("OrcaHandRight-v1")


def bench_vector(n: int, rounds: int, nums: tuple[int, ...] = (1, 2, 4, 8), min_steps: int = 50,
                 warmup: int = 20) -> list[tuple[str, int, float, float, float]]:  # fmt: skip
    rows = []
    for mode in ("sync", "async"):
        for num in nums:
            steps = max(min_steps, n // num)
            res = interleave({"ours": functools.partial(_vector_throughput, _ours_hand, num, mode, steps, warmup),
                              "peer": functools.partial(_vector_throughput, make_peer, num, mode, steps, warmup)},
                             rounds)  # fmt: skip
            rows.append((mode, num, statistics.median(res["ours"]), statistics.median(res["peer"]),
                         ratio(res["ours"], res["peer"])))  # fmt: skip
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description="orca.sim benchmarks against orca-sim 0.1.0")
    parser.add_argument("--quick", action="store_true", help="fewer rounds and steps")
    parser.add_argument("--smoke", action="store_true", help="tiny sizes, ~20 s; figures mean nothing")
    args = parser.parse_args()
    rounds, n = (3, 2000) if args.quick else (7, 5000)
    warmup, frames, nums, min_steps, vec_warmup = 300, (40 if args.quick else 80), (1, 2, 4, 8), 50, 20
    if args.smoke:
        smoke_banner()
        rounds, n, warmup, frames, nums, min_steps, vec_warmup = 1, 40, 5, 2, (1,), 5, 2
    print(f"machine: {machine()}")
    print(f"date: {datetime.date.today().isoformat()}; {versions()}; python {platform.python_version()}")
    print(f"rounds: {rounds} interleaved, medians; ratio = median of per-round ratios\n")

    print("| env steps/s (gym.make, 2 ms x 5, random 17-D targets) | steps/s | vs peer |")
    print("|---|---:|---:|")
    for name, v, r in bench_steps(rounds, n, warmup):
        print(f"| {name} | {v:,.0f} | {'' if r is None else f'{r:.2f}x'} |")

    print("\n| rendering (step + render, EGL on CPU) | frames/s | vs peer |")
    print("|---|---:|---:|")
    for name, v, r in bench_render(rounds, frames):
        print(f"| {name} | {v:,.1f} | {'' if r is None else f'{r:.2f}x'} |")

    print("\n| vector env (OrcaHandRight) | envs | orca steps/s | peer steps/s | ratio |")
    print("|---|---:|---:|---:|---:|")
    for mode, num, ours, peer, r in bench_vector(n // 2, max(1 if args.smoke else 2, rounds // 2), nums, min_steps,
                                                 vec_warmup):  # fmt: skip
        print(f"| {mode} | {num} | {ours:,.0f} | {peer:,.0f} | {r:.2f}x |")


if __name__ == "__main__":
    main()
