"""Shared fixtures.  Real human-hand data ships in tests/data (MIT, see its README), so every test runs in a fresh clone."""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture(scope="session")
def hand_model():
    from orca.core.hand_model import default_hand_model

    return default_hand_model()


@pytest.fixture(scope="session")
def human_hand_data():
    """``tests/data``: a real human-hand video and its MediaPipe landmarks (MIT, see tests/data/README.md)."""
    from pathlib import Path

    return Path(__file__).resolve().parent / "data"


@pytest.fixture
def ctx(hand_model):
    from orca.pipeline.component import RunContext

    return RunContext(hand=hand_model)
