"""The simulated fingertip touch sensors: off by default (the model and the 51-d cube observation unchanged),
on they read contact forces in N with the real pads' names and layout, in SimOrcaHand, the cube env and sink=sim."""

from __future__ import annotations

import numpy as np
import pytest

from orca.core.joints import JOINT_INDEX


def test_sensors_are_added_only_when_asked_and_change_no_dynamics():
    import mujoco

    from orca.sim.physics import load_model

    plain = load_model("cube_right", visuals=False)
    touch = load_model("cube_right", visuals=False, tactile=True)
    assert plain.nsensor == 0 and touch.nsensor == 5
    names = [mujoco.mj_id2name(touch, mujoco.mjtObj.mjOBJ_SENSOR, i) for i in range(5)]
    assert names == ["thumb_touch", "index_touch", "middle_touch", "ring_touch", "pinky_touch"]
    assert (plain.nbody, plain.ngeom, plain.njnt) == (touch.nbody, touch.ngeom, touch.njnt)
    d0, d1 = mujoco.MjData(plain), mujoco.MjData(touch)
    d0.ctrl[:] = d1.ctrl[:] = 0.4
    mujoco.mj_step(plain, d0, 200)
    mujoco.mj_step(touch, d1, 200)
    assert np.array_equal(d0.qpos, d1.qpos)  # sites carry no mass or contacts: bit-identical physics


def test_sim_hand_reads_a_pinch_on_the_thumb_pad():
    from orca.errors import OrcaError
    from orca.sim.hand import SimOrcaHand

    plain = SimOrcaHand()
    plain.connect()
    with pytest.raises(OrcaError, match="tactile=True"):
        plain.get_tactile_forces()
    assert plain.observe().tactile is None
    h = SimOrcaHand(tactile=True)
    h.connect()
    assert h.get_tactile_forces().normal.tolist() == [0.0] * 5  # open hand: nothing touches
    q = h.get_joint_positions_array()
    for j, v in dict(thumb_cmc=0.3, thumb_abd=0.9, thumb_mcp=0.9, thumb_dip=0.9, index_mcp=1.2, index_pip=1.2).items():
        q[JOINT_INDEX[j]] = v
    h.set_joint_positions(q, num_steps=25, step_size=0.02)
    h.advance(0.3)
    t = h.observe().tactile
    assert t.source == "sim" and t.forces.shape == (5, 3)
    assert t.normal[0] > 1.0  # the thumb tip presses on the index finger
    assert t.normal[2:].max() == 0.0 and np.all(t.forces[:, :2] == 0.0)  # no shear in simulation


def test_cube_env_observation_is_unchanged_unless_tactile_is_on():
    from orca.sim import OrcaHandRightCubeOrientation

    plain = OrcaHandRightCubeOrientation()
    touch = OrcaHandRightCubeOrientation(tactile=True)
    assert plain.observation_space.shape == (51,) and touch.observation_space.shape == (56,)
    o0, _ = plain.reset(seed=7)
    o1, _ = touch.reset(seed=7)
    rng = np.random.default_rng(0)
    pressed = 0.0
    for _ in range(40):
        a = rng.uniform(plain.action_space.low, plain.action_space.high)
        o0, r0, *_ = plain.step(a.astype(np.float32))
        o1, r1, *_ = touch.step(a.astype(np.float32))
        assert np.array_equal(o0, o1[:51]) and r0 == r1  # the same task, the forces appended
        pressed = max(pressed, float(o1[51:].max()))
        np.testing.assert_array_equal(o1[51:], touch.tactile_forces())
    assert pressed > 0.0  # random flexing against the cube and palm touches something
    plain.close()
    touch.close()


def test_sim_sink_publishes_tactile_and_mcap_records_it(tmp_path):
    from orca.config import compose
    from orca.pipeline import build_pipeline
    from orca.schema.codec import BY_SCHEMA
    from orca.sources.replay import read_messages

    path = tmp_path / "touch.mcap"
    cfg = compose(["source=poses", "retargeter=none", "sink=sim", "sink.tactile=true", "recorder=mcap",
                   f"recorder.path={path}", "pipeline.deterministic=true", "pipeline.duration_s=1"])  # fmt: skip
    build_pipeline(cfg).run()
    topics, msgs = read_messages(path, "sink.tactile")
    assert topics["sink.tactile"] == "orca.Tactile" and len(msgs) == 100  # one reading per 100 Hz tick
    first = BY_SCHEMA["orca.Tactile"].decode_bytes(msgs[0][2])
    assert first.forces.shape == (5, 3) and first.present.all() and first.source == "sim"
    _, obs = read_messages(path, "sink.observation")
    assert BY_SCHEMA["orca.Observation"].decode_bytes(obs[-1][2]).tactile is not None  # replayable with the forces
