"""The expert (source=expert) turns the cube red-face-up from the task's own seeded resets."""

from __future__ import annotations

import numpy as np
import pytest

SEEDS = range(5)


@pytest.mark.slow
@pytest.mark.timeout(900)  # CPU-bound planning slows with machine load; the suite-wide 300 s is there to catch hangs
def test_expert_succeeds_in_at_least_80_percent_of_seeded_resets():
    """Planner defaults, the env's reset distribution (cradle pose + noise, jitter, random yaw, red face down),
    30 Hz targets as in a recording, 10 s per episode.  The experiment measures more resets
    (benchmarks/results_learn.md)."""
    import mujoco

    from orca.sim.envs.cube import OrcaHandRightCubeOrientation
    from orca.sim.physics import load_model
    from orca.sources.expert import CubePlanner, ExpertConfig

    env = OrcaHandRightCubeOrientation()
    m, d = env.model, env.data
    substeps = round(1 / (30 * m.opt.timestep))  # what the sim sink steps per 30 Hz tick
    results = []
    for seed in SEEDS:
        env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        planner = CubePlanner.for_rate(load_model("cube_right"), ExpertConfig(), 30)
        ok = False
        for _ in range(10 * 30):
            d.ctrl[:] = planner.step(d.qpos.copy(), d.qvel.copy(), d.ctrl.copy(), rng)
            mujoco.mj_step(m, d, substeps)
            e = env.evaluate()
            if e["success"] or e["dropped"]:
                ok = bool(e["success"])
                break
        results.append(ok)
    assert sum(results) >= 0.8 * len(results), f"expert succeeded on {sum(results)}/{len(results)} seeded resets"


def test_expert_refuses_other_tasks_and_missing_state(hand_model):
    from orca.core.types import Observation, OrcaJointPositions
    from orca.errors import ConfigError, OrcaError
    from orca.pipeline.component import RunContext
    from orca.sources.expert import ExpertSource, privileged_state

    with pytest.raises(ConfigError, match="knows the cube task only"):
        ExpertSource(ExpertSource.Config(), RunContext(hand=hand_model, task={"name": "hand"}))

    class _M:
        nq, nv = 24, 23

    obs = Observation(state=OrcaJointPositions.neutral(hand_model), extras={"qvel": np.zeros(17)})
    with pytest.raises(OrcaError, match="needs the simulator's privileged state"):
        privileged_state(obs, _M)
    full = Observation(state=obs.state, extras={"qpos": np.zeros(24), "qvel": np.zeros(23)})
    q, v = privileged_state(full, _M)
    assert q.shape == (24,) and v.shape == (23,)
