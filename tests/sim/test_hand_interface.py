"""One interface: a script written for the real ``OrcaHand`` runs on ``SimOrcaHand`` and ``MockOrcaHand``."""

from __future__ import annotations

import inspect
import logging

import numpy as np
import pytest

from orca.hands.mock import MockOrcaHand
from orca.hardware.hand import OrcaHand
from orca.hardware.touch_hand import OrcaHandTouch
from orca.sim.hand import SimOrcaHand


def _public(cls: type) -> dict[str, inspect.Signature]:
    out = {}
    for name in dir(cls):
        if name.startswith("_"):
            continue
        attr = inspect.getattr_static(cls, name)
        if isinstance(attr, (property, staticmethod, classmethod)) or not callable(attr):
            continue
        out[name] = inspect.signature(getattr(cls, name))
    return out


def _params(sig: inspect.Signature) -> list[tuple[str, object, object]]:
    return [(p.name, p.kind, p.default) for p in sig.parameters.values()]


@pytest.mark.parametrize("other", [SimOrcaHand, MockOrcaHand, OrcaHandTouch])
def test_every_public_method_of_orcahand_exists_with_the_same_signature(other):
    real, theirs = _public(OrcaHand), _public(other)
    missing = sorted(set(real) - set(theirs))
    assert not missing, f"{other.__name__} lacks {missing}"
    differ = {n: (str(real[n]), str(theirs[n])) for n in real if _params(real[n]) != _params(theirs[n])}
    assert not differ, f"{other.__name__} signatures differ from OrcaHand's: {differ}"


def test_sim_and_mock_share_the_calls_beyond_the_real_hand_they_both_have():
    sim, mock = _public(SimOrcaHand), _public(MockOrcaHand)
    for name in set(sim) & set(mock):
        assert _params(sim[name]) == _params(mock[name]), name


def test_sim_motor_readings_follow_the_physics(caplog):
    hand = SimOrcaHand()
    hand.connect()
    try:
        assert hand.is_calibrated()
        with caplog.at_level(logging.INFO, logger="orca.sim.hand"):
            hand.calibrate()
        assert "no calibration" in caplog.text
        ids = list(hand.model.motor_ids)
        pos = hand.get_motor_pos(as_dict=True)
        assert list(pos) == ids
        np.testing.assert_allclose(hand.get_motor_pos(), hand.get_joint_positions_array())
        idle = hand.get_motor_current()
        t0 = hand.get_motor_temp()
        # a fist against the thumb and the palm: the servos push, currents rise and the motors warm up
        hand.set_named_position("fist", num_steps=10, step_size=0.02)
        hand.advance(2.0)
        busy = hand.get_motor_current()
        finite = ~np.isnan(busy)
        assert np.nanmax(busy) > np.nanmax(idle) and np.nanmax(busy) > 10.0
        assert np.isnan(busy).sum() == np.isnan(idle).sum()  # load-reporting motors (XC430 wrist) stay NaN
        assert np.all(hand.get_motor_temp()[finite] >= t0[finite]) and hand.get_motor_temp().max() > t0.max()
        load = hand.get_motor_load()
        assert np.all(np.abs(load) <= 1.0 + 1e-9)
        # an effort cap lowers what a servo can push with; per-motor torque off makes only those joints limp
        hand.set_max_current(100.0)
        hand.advance(0.2)
        assert np.nanmax(np.abs(hand.get_motor_current())) <= 100.0 + 1e-6
        assert hand.disable_torque([ids[5]]) == [] and hand.enable_torque([ids[5]]) == []
        hand.write_motor_pos([ids[5]], [0.3])
        assert hand.get_joint_targets()[5] == pytest.approx(0.3)
        out = hand.command(hand.model.neutral)
        assert out.as_array().shape == (17,)
        hand.set_control_mode("position")
        with pytest.raises(Exception, match="control mode"):
            hand.set_control_mode("pwm")
        assert hand.read_state().position.shape == (17,)
        assert "sim_time_s" in hand.stats()
    finally:
        hand.disconnect()
