"""Batched MJX cube env throughput (env steps/s, all envs together) against the CPU Gymnasium env, on this machine.

    PYTHONPATH=. python benchmarks/bench_mjx.py            # full run: about 7 min on 2 cores (mostly jit compiles)
    PYTHONPATH=. python benchmarks/bench_mjx.py --smoke    # 2 envs, 2 steps through the same code (one compile)
    PYTHONPATH=. python benchmarks/bench_mjx.py --envs 1024 4096   # on a GPU: the batch sizes to time

Needs the ``rl`` extra (JAX, mujoco-mjx); without it the script says so and exits 0 (``make bench`` goes on).
Measures, for each batch size: the compile time of ``jit(vmap(step))`` (one env step = 5 physics steps of 2 ms,
the CPU env's), then steps/s over several timed calls with random joint targets (``block_until_ready``).  The
CPU reference is ``OrcaHandRightCubeOrientation-v1`` stepped directly (one process, one core), the figure a
vector of CPU processes multiplies by its worker count at best.  Single precision (JAX's default) for the batched
env, as training uses it.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np
from _machine import machine, smoke_banner


def cpu_env_steps_per_s(n: int) -> float:
    from orca.sim import OrcaHandRightCubeOrientation

    env = OrcaHandRightCubeOrientation()
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    acts = rng.uniform(env._lo, env._hi, size=(n, 17))
    t = time.perf_counter()
    for a in acts:
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()
    rate = n / (time.perf_counter() - t)
    env.close()
    return rate


def batched_steps_per_s(env, num_envs: int, calls: int) -> tuple[float, float, str]:
    """(compile s, env steps/s, device) of ``num_envs`` batched envs."""
    import jax

    reset, step = env.batch()
    states = reset(jax.random.split(jax.random.PRNGKey(0), num_envs))
    rng = np.random.default_rng(0)
    lo, hi = np.asarray(env.lower), np.asarray(env.upper)
    acts = [
        jax.numpy.asarray(rng.uniform(lo, hi, size=(num_envs, 17)), dtype=jax.numpy.float32) for _ in range(calls + 1)
    ]
    t = time.perf_counter()
    states = jax.block_until_ready(step(states, acts[0]))
    compile_s = time.perf_counter() - t
    t = time.perf_counter()
    for a in acts[1:]:
        states = step(states, a)
    jax.block_until_ready(states.obs)
    return compile_s, num_envs * calls / (time.perf_counter() - t), jax.devices()[0].device_kind


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help="2 envs, 2 timed steps")
    ap.add_argument(
        "--envs", type=int, nargs="+", default=None, help="batch sizes (default 4 32; each size is a compile)"
    )
    ap.add_argument("--calls", type=int, default=None, help="timed step calls per batch size")
    args = ap.parse_args()
    if args.smoke:
        smoke_banner()
    try:
        import jax
        from mujoco import mjx  # noqa: F401
    except ImportError as e:
        print(f"bench_mjx: skipped, the batched envs need orca's rl extra ({e.name} is not installed)")
        return
    from importlib.metadata import version

    sizes = args.envs or ([2] if args.smoke else [4, 32])
    calls = args.calls or (2 if args.smoke else 10)
    print(f"machine: {machine()}")
    print(f"versions: mujoco {version('mujoco')}, mujoco-mjx {version('mujoco-mjx')}, jax {jax.__version__}, "
          f"backend {jax.default_backend()}")  # fmt: skip
    cpu = cpu_env_steps_per_s(50 if args.smoke else 2000)
    print(f"CPU env (one MuJoCo, one core): {cpu:,.0f} env steps/s")
    from orca.sim.batched.cube import MjxCubeOrientation

    t = time.perf_counter()
    env = MjxCubeOrientation()
    print(f"batched env built in {time.perf_counter() - t:.1f} s")
    print(f"{'envs':>6} {'compile s':>10} {'env steps/s':>12} {'x CPU env':>10}  device")
    for n in sizes:
        compile_s, rate, device = batched_steps_per_s(env, n, calls)
        print(f"{n:>6} {compile_s:>10.1f} {rate:>12,.0f} {rate / cpu:>10.2f}  {device}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
