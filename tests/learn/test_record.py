"""``orca record``: a valid LeRobot v3 dataset, headless, that survives kills and appends on the next run."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from orca.core.joints import JOINT_NAMES

from .conftest import LOAD_DATASET, RECORD_POSES, load_dataset, orca_env, run_orca, run_python


def test_two_expert_episodes_load_in_a_fresh_process(recorded):
    info = run_python(LOAD_DATASET.format(root=str(recorded)))
    assert info["episodes"] == 2
    assert info["fps"] == 30
    assert info["lengths"] == [30, 30]  # 1 s episodes at 30 fps: stored frames match the declared fps
    assert info["frames"] == 60
    assert info["timestamps"] == pytest.approx([0.0, 1 / 30, 2 / 30], abs=1e-6)
    assert info["robot_type"] == "orca_hand"
    f = info["features"]
    assert f["observation.state"] == ["float32", [17]] and f["action"] == ["float32", [17]]
    assert f["observation.images.top"] == ["video", [64, 64, 3]] and f["observation.images.wrist"][0] == "video"
    assert info["names"] == list(JOINT_NAMES)
    assert info["task"] == "rotate the cube so the red face points up" and len(info["tasks"]) == 1
    assert info["top"] == [3, 64, 64]
    assert info["top_std"] > 0.02 and 0.02 < info["wrist_mean"] < 0.98  # decoded pictures, not black frames
    # radians, inside the hand's range of motion
    assert all(-2.0 < v < 2.0 for v in info["state0"])


def test_raw_mcap_beside_the_dataset(recorded):
    from mcap.reader import make_reader

    raws = sorted((recorded.parent / f"{recorded.name}.raw").glob("session-*.mcap"))
    assert raws, "no raw MCAP beside the dataset"
    with open(raws[0], "rb") as fh:
        topics = {c.topic for c in make_reader(fh).get_summary().channels.values()}
    # the pipeline's streams for replay, each camera once as a compressed image (the Foxglove layout)
    assert {"sink.observation", "source.joints", "/camera/top", "/camera/wrist"} <= topics


def test_no_staging_or_journal_left(recorded):
    assert not (recorded / "images").exists()
    assert not (recorded / ".orca-journal.json").exists()


def test_lerobot_dataset_tools_edit_it(recorded, tmp_path):
    """lerobot's own dataset tool reads and rewrites an orca dataset (delete an episode into a new folder)."""
    new = tmp_path / "one"
    tool = os.path.join(os.path.dirname(sys.executable), "lerobot-edit-dataset")
    proc = subprocess.run(
        [tool, "--repo_id", "local/orca-cube", "--root", str(recorded), "--new_repo_id", "local/one",
         "--new_root", str(new), "--operation.type", "delete_episodes", "--operation.episode_indices", "[0]"],
        capture_output=True, text=True, env=orca_env(), timeout=300,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-3000:]
    info = load_dataset(new)
    assert info["episodes"] == 1 and info["lengths"] == [30]


def _episodes(root) -> int:
    try:
        return int(json.loads((root / "meta" / "info.json").read_text())["total_episodes"])
    except (OSError, ValueError, KeyError):
        return 0


def test_kill_keeps_finished_episodes_and_the_next_run_appends(tmp_path):
    root = tmp_path / "ds"
    args = [sys.executable, "-m", "orca.cli", "record", *RECORD_POSES, "-n", "20", "--root", str(root)]
    proc = subprocess.Popen(args, env=orca_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 300
        while _episodes(root) < 1 or (root / ".orca-journal.json").exists():
            assert proc.poll() is None, proc.stderr.read()[-3000:]
            assert time.monotonic() < deadline, "no episode committed in time"
            time.sleep(0.05)
        time.sleep(0.5)  # well into the next episode
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    saved = _episodes(root)
    assert saved >= 1
    if not (root / ".orca-journal.json").exists():  # killed mid-episode: loadable as it is, nothing to repair
        info = load_dataset(root)
        assert info["episodes"] == saved and info["lengths"] == [30] * saved
    # running again rolls back any interrupted save, drops the partial episode and appends
    out = run_orca("record", *RECORD_POSES, "-n", "1", "--root", str(root), timeout=300)
    assert out.returncode == 0
    info = load_dataset(root)
    assert info["episodes"] == saved + 1 and info["lengths"] == [30] * (saved + 1)
    assert not (root / "images").exists() and not (root / ".orca-journal.json").exists()


def test_sigint_discards_the_partial_episode_cleanly(tmp_path):
    root = tmp_path / "ds"
    args = [sys.executable, "-m", "orca.cli", "record", *RECORD_POSES, "-n", "20", "--root", str(root)]
    proc = subprocess.Popen(args, env=orca_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 300
    while _episodes(root) < 1:
        assert proc.poll() is None, proc.stderr.read()[-3000:]
        assert time.monotonic() < deadline
        time.sleep(0.05)
    time.sleep(0.3)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err[-3000:]
    saved = _episodes(root)
    info = load_dataset(root)
    assert info["episodes"] == saved >= 1 and set(info["lengths"]) == {30}
    assert not (root / "images").exists()


def test_unknown_task_is_one_line_and_writes_nothing(tmp_path):
    proc = run_orca("record", "task=cubee", "--root", str(tmp_path / "ds"), check=False, timeout=120)
    assert proc.returncode == 2
    lines = [ln for ln in proc.stderr.strip().splitlines() if ln]
    assert len(lines) == 1 and "task=cubee" in lines[0] and "cube" in lines[0] and "Traceback" not in proc.stderr
    assert not (tmp_path / "ds").exists()


def test_missing_camera_is_a_clear_error_and_leaves_no_dataset(tmp_path):
    root = tmp_path / "ds"
    # the recorder stores the task's two cameras but the sink is told to render only one
    proc = run_orca("record", *RECORD_POSES, "sink.cameras=[top]", "-n", "1", "--root", str(root), check=False)
    assert proc.returncode == 2, proc.stderr[-2000:]
    assert "camera 'wrist' is declared but no stream provides it" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not root.exists()  # nothing half-made: no dataset folder at all
    proc = run_orca("record", *RECORD_POSES, "recorder.cameras=[side]", "--root", str(root), check=False)
    assert proc.returncode == 2 and "camera 'side' is not a camera of the task" in proc.stderr


def test_push_to_hub_without_a_hub_id_is_refused_before_recording(tmp_path):
    proc = run_orca("record", *RECORD_POSES, "--push-to-hub", "--root", str(tmp_path / "ds"), check=False)
    assert proc.returncode == 2 and "needs a Hub repo id" in proc.stderr
    assert not (tmp_path / "ds").exists()
