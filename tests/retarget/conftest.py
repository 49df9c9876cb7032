"""Fixtures of the retargeting tests: kinematics and retargeters built once per session (URDF parsing is not free)."""

from __future__ import annotations

import numpy as np
import pytest


@pytest.fixture(scope="session")
def kin_right():
    from orca.retarget.kinematics import load_kinematics

    return load_kinematics("right")


@pytest.fixture(scope="session")
def kin_left():
    from orca.retarget.kinematics import load_kinematics

    return load_kinematics("left")


@pytest.fixture(scope="session")
def real_landmarks(human_hand_data) -> np.ndarray:
    return np.load(human_hand_data / "human_hand_right_landmarks.npz")["landmarks"]


@pytest.fixture(scope="session")
def real_run(real_landmarks):
    """The default right-hand retargeter over the 621 real frames: (retargeter, outputs, local landmarks)."""
    from orca.retarget import Retargeter
    from orca.retarget.normalise import normalise_landmarks

    rt = Retargeter.from_config("right")
    outs = [rt.retarget(lm, t=i / 30.0) for i, lm in enumerate(real_landmarks)]
    local = np.array([normalise_landmarks(lm, "right")[0] for lm in real_landmarks])
    return rt, outs, local


@pytest.fixture(scope="session")
def synthetic_frames():
    """One pass of the synthetic source's programme at 30 Hz: (HandFrames, labels)."""
    from orca.core.hand_model import default_hand_model
    from orca.pipeline.component import RunContext
    from orca.sources.synthetic import SyntheticConfig, SyntheticSource

    src = SyntheticSource(
        SyntheticConfig(noise_m=0.0005, wrist_motion=False, cycles=1), RunContext(hand=default_hand_model())
    )
    src.start()
    frames, t = [], 0.0
    while True:
        fr = src.frame_at(t, t)
        if src.finished():
            break
        frames.append(fr)
        t += 1.0 / 30.0
    return frames, [f.source.split(":", 1)[1] for f in frames]


def random_q(rt, rng: np.random.Generator, n: int) -> np.ndarray:
    """``n`` random configurations inside the retargeter's box (wrist at neutral)."""
    q = rng.uniform(rt.lower, rt.upper, size=(n, 17))
    q[:, 0] = rt.neutral[0]
    return q
