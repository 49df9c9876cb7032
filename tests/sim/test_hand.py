"""SimOrcaHand: the MockOrcaHand interface, moved by physics."""

from __future__ import annotations

import inspect

import numpy as np
import pytest

from orca.core.hand import BaseHand, HandNotConnectedError
from orca.core.types import OrcaJointPositions
from orca.sim import SimOrcaHand


@pytest.fixture
def hand():
    h = SimOrcaHand()
    h.connect()
    yield h
    h.disconnect()


def test_same_interface_as_the_mock():
    from orca.hands.mock import MockOrcaHand

    assert issubclass(SimOrcaHand, BaseHand)
    base_api = {n for n, _ in inspect.getmembers(BaseHand, callable) if not n.startswith("_")}
    for name in base_api:
        assert callable(getattr(SimOrcaHand, name))
    for name in (
        "connect",
        "disconnect",
        "enable_torque",
        "disable_torque",
        "get_joint_position",
        "set_joint_positions",
        "set_neutral_position",
        "set_named_position",
        "init_joints",
    ):
        assert hasattr(MockOrcaHand, name) and hasattr(SimOrcaHand, name)


def test_not_connected_is_an_error():
    with pytest.raises(HandNotConnectedError):
        SimOrcaHand().get_joint_position()


def test_connect_starts_at_neutral(hand):
    q = hand.get_joint_position()
    assert isinstance(q, OrcaJointPositions) and q.is_complete
    np.testing.assert_allclose(q.as_array(), hand.model.neutral, atol=1e-9)
    assert hand.torque_enabled


def test_a_command_moves_the_joint_through_physics(hand):
    start = hand.get_joint_positions_array()
    hand.set_joint_positions({"pinky_mcp": 1.2})  # (the index would meet the neutral thumb on the way)
    np.testing.assert_allclose(hand.get_joint_positions_array(), start)  # no time has passed
    hand.advance(0.5)
    q = hand.get_joint_position()
    assert q["pinky_mcp"] == pytest.approx(1.2, abs=0.05)
    assert q["middle_mcp"] == pytest.approx(start[9], abs=0.05)  # other joints keep their targets
    assert hand.sim_time == pytest.approx(0.5, abs=0.002)


def test_interpolated_moves_advance_the_simulation(hand):
    hand.set_named_position("fist", num_steps=40, step_size=0.01)
    hand.step(20)
    fist = hand.model.named_pose("fist")
    q = hand.get_joint_positions_array()
    # ring and pinky close fully; index and middle meet the thumb, which folds over them (collisions are on)
    outer = [i for i, j in enumerate(hand.model.joints) if j.split("_")[0] in ("ring", "pinky") and j[-3:] != "abd"]
    np.testing.assert_allclose(q[outer], fist[outer], atol=0.1)
    flexors = [
        i for i, j in enumerate(hand.model.joints) if j.endswith(("_mcp", "_pip")) and j.split("_")[0] != "thumb"
    ]
    hand.set_neutral_position(num_steps=30, step_size=0.01)
    hand.step(30)
    np.testing.assert_allclose(hand.get_joint_positions_array()[flexors], hand.model.neutral[flexors], atol=0.08)


def test_commands_are_clamped_into_the_rom(hand):
    hand.set_joint_positions(np.full(17, 5.0))
    np.testing.assert_allclose(hand.get_joint_targets(), hand.model.upper)


def test_torque_off_goes_limp(hand):
    hand.set_joint_positions({"index_mcp": 1.0})
    hand.step(40)
    assert np.abs(hand.get_joint_torques()).max() > 0
    hand.disable_torque()
    hand.step(5)
    np.testing.assert_array_equal(hand.get_joint_torques(), 0.0)
    hand.enable_torque()
    held = hand.get_joint_positions_array()
    np.testing.assert_allclose(hand.get_joint_targets(), np.clip(held, hand.model.lower, hand.model.upper))


def test_teleport_sets_joints_directly():
    h = SimOrcaHand(teleport=True)
    h.connect()
    h.set_joint_positions({"thumb_mcp": 0.9})
    assert h.get_joint_position()["thumb_mcp"] == pytest.approx(0.9)
    h.disconnect()


def test_reset_named_poses_and_readings(hand):
    hand.register_position("pinch", {"thumb_mcp": 0.8, "index_mcp": 0.9})
    assert "pinch" in hand.named_positions
    hand.set_named_position("pinch", num_steps=10, step_size=0.02)
    hand.reset()
    np.testing.assert_allclose(hand.get_joint_positions_array(), hand.model.neutral)
    assert hand.sim_time == 0.0
    obs = hand.observe()
    assert obs.extras["qvel"].shape == (17,)
    sites = hand.site_positions()
    assert set(sites) == {"palm", "thumb_tip", "index_tip", "middle_tip", "ring_tip", "pinky_tip"}
    img = hand.render("top", 64, 48)
    assert img.shape == (48, 64, 3) and img.std() > 10


def test_left_hand_and_api_example():
    left = SimOrcaHand(side="left")
    left.reset()  # connects on first use, as in the API example
    left.set_joint_positions(OrcaJointPositions.from_dict({"index_mcp": 0.35}))
    left.step(30)
    assert left.get_joint_position()["index_mcp"] == pytest.approx(0.35, abs=0.05)
    assert left.scene == "hand_left"
    left.disconnect()


def test_context_manager_and_repr():
    with SimOrcaHand() as h:
        assert h.is_connected()
        assert "connected" in repr(h)
    assert not h.is_connected()
