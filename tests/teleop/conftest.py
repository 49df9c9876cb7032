"""Fixtures of the teleop tests: the MediaPipe model, Chromium and IWER (skipped with the fix when absent)."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def model_path() -> Path:
    from orca.errors import OrcaError
    from orca.teleop.assets import BUILD_COMMAND, resolve_model

    try:
        return resolve_model()
    except OrcaError:
        pytest.skip(f"the MediaPipe hand model is not built here: run `{BUILD_COMMAND}` (CI's setup does)")


@pytest.fixture(scope="session")
def video_path(human_hand_data) -> Path:
    return human_hand_data / "human_hand_video.mp4"


@pytest.fixture(scope="session")
def chromium() -> str:
    exe = os.environ.get("ORCA_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        pytest.skip("Chromium is not installed: run scripts/install_test_deps.sh (CI's test setup does)")
    return exe


@pytest.fixture(scope="session")
def iwer_js() -> Path:
    from orca.teleop.assets import cache_dir

    p = Path(
        os.environ.get("ORCA_IWER_JS") or cache_dir() / "test-deps" / "node_modules" / "iwer" / "build" / "iwer.min.js"
    )
    if not p.is_file():
        pytest.skip(f"npm iwer is not installed ({p}): run scripts/install_test_deps.sh (CI's test setup does)")
    return p
