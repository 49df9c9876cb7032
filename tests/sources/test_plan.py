"""source=plan: a joint-target plan played from each episode's reset; the shipped cube plan turns the cube."""

from __future__ import annotations

import numpy as np
import pytest

from orca.core.joints import JOINT_NAMES
from orca.errors import ConfigError
from orca.sources.plan import JointPlan, PlanSource, shipped_plan_path


def _plan(k: int = 3) -> JointPlan:
    return JointPlan(knots=np.arange(k * 17, dtype=float).reshape(k, 17) / 100.0, knot_period_s=0.5)


def test_plan_is_linear_between_knots_and_holds_the_ends():
    p = _plan()
    np.testing.assert_allclose(p.at(0.0), p.knots[0])
    np.testing.assert_allclose(p.at(0.25), 0.5 * (p.knots[0] + p.knots[1]))
    np.testing.assert_allclose(p.at(0.5), p.knots[1])
    np.testing.assert_allclose(p.at(-1.0), p.knots[0])
    np.testing.assert_allclose(p.at(7.0), p.knots[-1])
    assert p.duration_s == 1.0
    ticks = p.sample(4, rate_hz=4.0)
    np.testing.assert_allclose(ticks[1], p.at(0.25))


def test_plan_file_round_trip_and_bad_files(tmp_path):
    p = _plan()
    p.save(tmp_path / "p.npz")
    q = JointPlan.load(tmp_path / "p.npz")
    np.testing.assert_array_equal(q.knots, p.knots)
    assert q.knot_period_s == p.knot_period_s
    with pytest.raises(ConfigError, match="no plan file"):
        JointPlan.load(tmp_path / "missing.npz")
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(ConfigError, match="is not a joint plan"):
        JointPlan.load(tmp_path / "junk.npz")
    np.savez(tmp_path / "order.npz", knots=p.knots, knot_period_s=0.5, joint_names=np.asarray(JOINT_NAMES[::-1]))
    with pytest.raises(ConfigError, match="canonical order"):
        JointPlan.load(tmp_path / "order.npz")
    with pytest.raises(ConfigError, match="at least 2 knots"):
        JointPlan(knots=np.zeros((1, 17)), knot_period_s=0.1)
    with pytest.raises(ConfigError, match="finite"):
        JointPlan(knots=np.full((2, 17), np.nan), knot_period_s=0.1)


def test_source_restarts_the_plan_on_the_first_tick_after_a_reset(hand_model):
    from orca.core.types import Observation, OrcaJointPositions
    from orca.pipeline.component import Inputs, RunContext

    src = PlanSource(
        PlanSource.Config(), RunContext(hand=hand_model, rate_hz=30.0, task={"name": "cube", "side": "right"})
    )
    plan = src.plan
    pose = OrcaJointPositions.neutral(hand_model)

    def tick(t: float, obs_t: float):
        obs = Observation(state=pose, time=obs_t)
        return src.step(Inputs({"observation": obs}, {"observation": True}), t)

    np.testing.assert_allclose(
        tick(0.0, -1.0)["joints"].as_array(), np.clip(plan.at(0.0), hand_model.lower, hand_model.upper)
    )
    src.reset_episode(seed=3, t=1.0)
    assert tick(1.0, 1.0) is None  # the observation is from before the reset: the sink holds the reset pose
    out = tick(1.1, 1.05)["joints"].as_array()  # the first tick that sees the reset scene: the plan's start
    np.testing.assert_allclose(out, np.clip(plan.at(0.0), hand_model.lower, hand_model.upper))
    out = tick(1.1 + 1 / 3, 1.4)["joints"].as_array()
    np.testing.assert_allclose(out, np.clip(plan.at(1 / 3), hand_model.lower, hand_model.upper))


def test_source_needs_a_task_plan_or_a_file(hand_model):
    from orca.pipeline.component import RunContext

    with pytest.raises(ConfigError, match="needs a task"):
        PlanSource(PlanSource.Config(), RunContext(hand=hand_model))
    with pytest.raises(ConfigError, match="ships no plan"):
        PlanSource(PlanSource.Config(), RunContext(hand=hand_model, task={"name": "hand", "side": "right"}))


def test_the_shipped_cube_plan_is_smooth_and_knows_its_check():
    """The plan file says how it was made and what its open-loop check over held-out resets found."""
    import json

    p = JointPlan.load(shipped_plan_path("cube", "right"))
    summary = json.loads(p.meta["summary"])
    assert summary["open_loop_success"] >= 0.9 and summary["check_resets"] >= 100
    assert summary["mean_abs_jerk_rad_s3"] < summary["expert_mean_abs_jerk_rad_s3"]
    steps = np.abs(np.diff(p.sample(int(p.duration_s * 30) + 1, 30.0), axis=0)).max()
    assert steps < 0.3, f"largest target change per 30 Hz tick {steps:.3f} rad"


@pytest.mark.slow
def test_orca_record_with_the_plan_keeps_every_episode_of_fixed_seeds(tmp_path):
    """`orca record task=cube source=plan` through the real pipeline (sim sink, recorder, seeded resets):
    seeds 0-2 all end in success (no discarded attempt)."""
    from orca.learn.recording import record

    res = record([
        "task=cube", "source=plan", "task.camera_width=32", "task.camera_height=32", f"recorder.root={tmp_path / 'ds'}",
        "recorder.num_episodes=3", "recorder.episode_time_s=10", "recorder.keyboard=false", "recorder.raw_mcap=false",
        "seed=0",
    ], status=False, echo=lambda m: None)  # fmt: skip
    assert res.episodes_saved == 3 and res.discarded == 0, f"saved {res.episodes_saved}, discarded {res.discarded}"
    assert res.frames < 3 * 10 * 30  # every episode ended on success, before the time limit


def test_orca_record_defaults_to_the_plan_and_treats_every_demonstrator_alike():
    from orca.learn.recording import recording_overrides

    out, notes = recording_overrides(["task=cube"])
    assert "source=plan" in out and any("source=plan" in n for n in notes)
    for source in ("plan", "expert"):
        out, _ = recording_overrides(["task=cube", f"source={source}"])
        assert "pipeline.deterministic=true" in out and "recorder.discard_failures=true" in out
    out, _ = recording_overrides(["task=cube", "source=poses"])  # not a demonstrator: real time, keep everything
    assert "pipeline.deterministic=true" not in out and "recorder.discard_failures=true" not in out
