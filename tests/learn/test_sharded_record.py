"""``orca record ... workers=K``: shards recorded in parallel merge into the dataset a serial session records.

The sharded session runs with ``sink.episode_clock=true`` (an episode's physics depends on its seed alone), so
the serial session it must equal frame for frame is the same command with that key and no ``workers=``.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from orca.learn.sharded_record import Plan

from .conftest import orca_env

#: 32x32 cameras, half-second episodes kept whatever their outcome: the cheapest plan demonstrations
TINY = [
    "task=cube", "task.camera_width=32", "task.camera_height=32", "recorder.episode_time_s=0.5",
    "recorder.discard_failures=false", "-q",
]  # fmt: skip


def test_the_plan_gives_each_shard_the_serial_seeds():
    plan = Plan.make(seed=7, before=4, episodes=5, workers=2, repo_id="local/x")
    assert [(s.start, s.episodes, s.seed) for s in plan.shards] == [(0, 3, 11), (3, 2, 14)]
    seeds = [s.seed + j for s in plan.shards for j in range(s.episodes)]
    assert seeds == [7 + 4 + i for i in range(5)]  # serial: seed + episodes already there + index


def _episodes(root: Path) -> int:
    try:
        return int(json.loads((root / "meta" / "info.json").read_text())["total_episodes"])
    except (OSError, ValueError, KeyError):
        return 0


def _child_recording(parent: int, shard_root: Path) -> int | None:
    """The pid of ``parent``'s child process recording into ``shard_root``."""
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            cmd = (d / "cmdline").read_bytes().split(b"\0")
            ppid = int((d / "stat").read_text().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        if ppid == parent and f"recorder.root={shard_root}".encode() in cmd:
            return int(d.name)
    return None


def _frames(root: Path) -> dict[str, np.ndarray]:
    import logging

    logging.getLogger("lerobot").setLevel(logging.ERROR)
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("local/test", root=root, video_backend="pyav")
    keys = ("observation.state", "action", "observation.images.top", "observation.images.wrist", "frame_index",
            "episode_index")  # fmt: skip
    rows = [ds[i] for i in range(ds.num_frames)]
    out = {k: np.stack([r[k].numpy() for r in rows]) for k in keys}
    out["lengths"] = np.asarray(ds.meta.episodes["length"])
    return out


@pytest.mark.slow
@pytest.mark.timeout(900)  # five recording processes, three at once: 8 min on a 2-core machine at load ~10
def test_sharded_recording_equals_the_serial_one_and_a_killed_shard_loses_only_its_unfinished_episode(tmp_path):
    serial_root, root = tmp_path / "serial", tmp_path / "sharded"
    cmd = [sys.executable, "-m", "orca.cli", "record", *TINY, "-n", "3"]
    serial = subprocess.Popen([*cmd, "sink.episode_clock=true", "--root", str(serial_root)], env=orca_env(),
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)  # fmt: skip
    sharded = [*cmd, "workers=2", "--root", str(root)]
    proc = subprocess.Popen(sharded, env=orca_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    shard0 = tmp_path / "sharded.shards" / "shard-000"  # episodes 0 and 1; shard 1 records episode 2
    try:
        deadline = time.monotonic() + 240
        while _episodes(shard0) < 1 or (shard0 / ".orca-journal.json").exists():
            assert proc.poll() is None, proc.communicate()[1][-3000:]
            assert time.monotonic() < deadline, "shard 0 committed no episode in time"
            time.sleep(0.05)
        pid = _child_recording(proc.pid, shard0)
        assert pid is not None, "shard 0's process is gone before its second episode"
        os.kill(pid, signal.SIGKILL)  # mid-way through its second episode
        _, err = proc.communicate(timeout=240)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 2, err[-3000:]
    assert "1 of 2 shard(s) failed" in err and "run the same command again" in err and "Traceback" not in err
    assert "shard 0 (episodes 0-1, seeds 0-1): failed (killed by signal 9)" in err
    assert _episodes(shard0) == 1 and not root.exists()  # the finished episode kept, nothing merged yet

    again = subprocess.run(sharded, env=orca_env(), capture_output=True, text=True, timeout=300, check=False)
    assert again.returncode == 0, again.stderr[-3000:]
    assert "continuing the sharded recording" in again.stderr and "(1 already complete)" in again.stderr
    assert again.stdout.strip().splitlines()[-1] == str(root)
    assert not (tmp_path / "sharded.shards").exists()
    assert len(list((tmp_path / "sharded.raw").glob("shard-*.mcap"))) == 3  # one raw session per shard process

    _, serr = serial.communicate(timeout=300)
    assert serial.returncode == 0, serr[-3000:]
    a, b = _frames(serial_root), _frames(root)
    assert list(a["lengths"]) == list(b["lengths"]) == [15, 15, 15]
    for key in a:  # the same frames, actions and pictures, episode for episode, in the same order
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)


def test_a_different_plan_over_an_unfinished_one_is_refused(tmp_path):
    from orca.errors import ConfigError
    from orca.learn.sharded_record import record_sharded, shards_dir
    from orca.learn.workers import WorkerSettings

    root = tmp_path / "ds"
    Plan.make(seed=0, before=0, episodes=4, workers=2, repo_id="local/orca-cube").save(shards_dir(root) / "plan.json")
    with pytest.raises(ConfigError, match=r"unfinished sharded recording of 4 episodes with workers=2"):
        record_sharded([*TINY[:-1], "recorder.num_episodes=6", f"recorder.root={root}"],
                       WorkerSettings(workers=3), echo=lambda m: None)  # fmt: skip
