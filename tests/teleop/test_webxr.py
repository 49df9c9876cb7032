"""The WebXR telemetry decoder on its own (no server): what a good message gives, and why each bad one is dropped."""

from __future__ import annotations

import json

import numpy as np
import pytest

from orca.teleop._runtime import Counters
from orca.teleop.landmarks import hand_frame, is_rigid_column_major, pose_from_column_major, webxr_to_mediapipe
from orca.teleop.simulate import OperatorHand, webxr_message
from orca.teleop.webxr import EpochCounter, TelemetryDecoder


def _decoder() -> tuple[TelemetryDecoder, Counters]:
    c = Counters()
    return TelemetryDecoder(c, EpochCounter(), max_rate_hz=1e6, max_age_s=1e6), c


def test_a_good_message_gives_the_reference_hand_frame_and_the_head_pose():
    dec, c = _decoder()
    text = webxr_message(0.25, sides=("right", "left"), client_wall_ms=1e12)
    frames = dec.feed(text, 1e9, 5.0)
    assert [f.handedness for f in frames] == ["right", "left"] and c.get("frames") == 2
    msg = json.loads(text)
    _joints, _ = OperatorHand("right").world_25(0.25)
    ref = hand_frame(webxr_to_mediapipe(np.array(msg["hands"]["right"]["joints"])), "right", source="quest",
                     source_time=0.0, receive_time=5.0, world=True)  # fmt: skip
    np.testing.assert_allclose(frames[0].landmarks, ref.landmarks, atol=1e-12)
    np.testing.assert_allclose(frames[0].wrist_pose.quaternion, ref.wrist_pose.quaternion, atol=1e-12)
    assert dec.head_pose is not None
    np.testing.assert_allclose(dec.head_pose.position, pose_from_column_major(msg["head"]).position)
    assert dec.feed(text.encode(), 1e9, 5.1) == []  # bytes decode too (here: a duplicate, so out of order)
    assert c.get("dropped_out_of_order") == 1


def _bad(mutate) -> dict:
    msg = json.loads(webxr_message(0.25, client_wall_ms=1e12))
    mutate(msg)
    return msg


@pytest.mark.parametrize(
    ("mutate", "reason"),
    [
        (lambda m: m["hands"]["right"]["wrist"].__setitem__(3, True), "malformed"),  # a boolean is not a number
        (lambda m: m["hands"]["right"]["joints"][4].__setitem__(0, "0.1"), "malformed"),
        (lambda m: m["head"].__setitem__(0, None), "malformed"),
        (lambda m: m["hands"]["right"]["joints"][4].append(0.0), "shape"),
        (lambda m: m["head"].pop(), "shape"),
        (lambda m: m["hands"]["right"]["joints"][2].__setitem__(1, 10**400), "nan"),  # an int beyond float range
        (lambda m: m["head"].__setitem__(0, 2.0), "bad_pose"),  # the head matrix is not a rotation
        (lambda m: m["hands"]["right"]["wrist"].__setitem__(0, -1.0), "degenerate"),  # a reflection, not a pose
    ],
)
def test_bad_values_are_dropped_under_their_reason(mutate, reason):
    dec, c = _decoder()
    assert dec.feed(json.dumps(_bad(mutate)), 1e9, 0.0) == []
    assert c.get(f"dropped_{reason}") == 1 and c.get("frames") == 0


def test_non_finite_literals_are_dropped_as_nan():
    dec, c = _decoder()
    text = webxr_message(0.25, client_wall_ms=1e12)
    first = json.loads(text)["head"][0]
    for bad in ("Infinity", "NaN", "1e999"):
        assert dec.feed(text.replace(f'"head": [{first}', f'"head": [{bad}', 1), 1e9, 0.0) == []
    assert c.get("dropped_nan") == 3


def test_scalar_rigidity_check_agrees_with_numpy():
    rng = np.random.default_rng(0)
    for k in range(300):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        w, x, y, z = q
        r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])  # fmt: skip
        r = r + rng.normal(scale=(1e-5, 3e-4, 2e-3)[k % 3], size=(3, 3))  # within, near and past the tolerance
        if k % 7 == 0:
            r[:, 0] *= -1  # a reflection
        m = np.eye(4)
        m[:3, :3] = r
        expected = bool(np.allclose(r.T @ r, np.eye(3), atol=1e-3) and np.linalg.det(r) >= 0)
        assert is_rigid_column_major(m.flatten(order="F").tolist()) is expected
