"""The LeRobot recorder on a synthetic stream: frame pairing and timing, episode control, a full disk."""

from __future__ import annotations

import errno

import numpy as np
import pytest

from orca.core.types import Image, Observation, OrcaJointPositions
from orca.errors import ConfigError, OrcaError
from orca.pipeline.component import RunContext
from orca.pipeline.timing import SimClock

from .conftest import load_dataset

TASK = {"name": "cube", "text": "rotate the cube", "render_fps": 30, "cameras": ["top"], "camera_width": 32,
        "camera_height": 32}  # fmt: skip


def _recorder(hand_model, root, rate_hz=30.0, **cfg):
    from orca.record.lerobot import LeRobotRecorder

    ctx = RunContext(hand=hand_model, rate_hz=rate_hz, task=TASK, clock=SimClock())
    params = {"root": str(root), "raw_mcap": False, "keyboard": False, "num_episodes": 2, "episode_time_s": 0.5}
    params.update(cfg)
    rec = LeRobotRecorder(LeRobotRecorder.Config(**params), ctx)
    rec.on_message = lambda m: None
    return rec, ctx


def _feed(rec, ctx, hand_model, ticks, k0=0, jitter=None, skip=()):
    """Ticks of a fake sink: state q_k, action a_k = the command sent at tick k, one image per tick (its pixels
    hold k).  ``jitter(k)``: seconds tick k comes late (a real-time scheduler); ``skip``: ticks that never come."""
    lo, hi = hand_model.lower, hand_model.upper
    for k in range(k0, k0 + ticks):
        if rec.finished():
            return k
        if k in skip:
            continue
        t = k / ctx.rate_hz + (jitter(k) if jitter else 0.0)
        ctx.clock.set(t)
        q = lo + (hi - lo) * (0.5 + 0.4 * np.sin(0.3 * k))
        a = lo + (hi - lo) * (0.5 + 0.4 * np.sin(0.3 * k + 0.1))
        px = np.full((32, 32, 3), k % 256, np.uint8)
        obs = Observation(state=OrcaJointPositions.from_array(q, model=hand_model),
                          action=OrcaJointPositions.from_array(a, model=hand_model), time=t)  # fmt: skip
        rec.record("sink.observation", obs, t)
        rec.record("sink.top", Image("top", px, t), t)
    return k0 + ticks


def test_frames_pair_the_previous_observation_with_the_next_action(hand_model, tmp_path):
    rec, ctx = _recorder(hand_model, tmp_path / "ds", num_episodes=1)
    frames = []
    rec.start()
    orig = rec._ds.add_frame
    rec._ds.add_frame = lambda f: (frames.append({k: np.array(v) for k, v in f.items()}), orig(f))[1]
    _feed(rec, ctx, hand_model, 60)
    rec.stop()
    assert rec.episodes_saved == 1 and len(frames) == 15  # 0.5 s at 30 fps
    lo, hi = hand_model.lower, hand_model.upper
    for f in frames[:3]:
        k = int(f["observation.images.top"][0, 0, 0])  # the tick the observation (and its image) came from
        np.testing.assert_allclose(f["observation.state"], lo + (hi - lo) * (0.5 + 0.4 * np.sin(0.3 * k)), atol=1e-6)
        # the action is the command sent one tick later, after seeing that observation
        np.testing.assert_allclose(f["action"], lo + (hi - lo) * (0.5 + 0.4 * np.sin(0.3 * (k + 1) + 0.1)), atol=1e-6)


def test_frames_are_sampled_at_the_dataset_fps_from_a_faster_pipeline(hand_model, tmp_path):
    rec, ctx = _recorder(hand_model, tmp_path / "ds", rate_hz=90.0, num_episodes=1)
    rec.start()
    _feed(rec, ctx, hand_model, 200)
    rec.stop()
    assert rec.frames_saved == 15 and rec.late_frames == 0
    with pytest.raises(ConfigError, match="not a whole multiple of the dataset fps 30"):
        _recorder(hand_model, tmp_path / "ds2", rate_hz=100.0)[0].start()


def _stored_ticks(rec):
    """Capture the tick index of every stored frame (from its image)."""
    ticks = []
    orig = rec._ds.add_frame
    rec._ds.add_frame = lambda f: (ticks.append(int(np.asarray(f["observation.images.top"])[0, 0, 0])), orig(f))[1]
    return ticks


def test_scheduling_jitter_neither_repeats_nor_drops_frames(hand_model, tmp_path):
    """A real-time loop ticks a little late, by a different amount each tick: every tick is still one frame."""
    rng = np.random.default_rng(0)
    lateness = rng.uniform(0.0, 0.012, size=400)  # up to 12 ms late at 30 Hz (a period is 33 ms)
    rec, ctx = _recorder(hand_model, tmp_path / "ds", num_episodes=1, episode_time_s=3.0)
    rec.start()
    ticks = _stored_ticks(rec)
    _feed(rec, ctx, hand_model, 400, jitter=lambda k: float(lateness[k]))
    rec.stop()
    assert rec.late_frames == 0
    assert rec.frames_saved == 90 and len(ticks) == 90
    assert np.all(np.diff(ticks) == 1)  # consecutive ticks: none stored twice, none skipped


def test_a_late_tick_fills_its_slot_and_is_counted(hand_model, tmp_path):
    rec, ctx = _recorder(hand_model, tmp_path / "ds", num_episodes=1, episode_time_s=1.0)
    rec.start()
    ticks = _stored_ticks(rec)
    _feed(rec, ctx, hand_model, 100, skip={20, 21})  # the loop stalled for two frame periods
    rec.stop()
    assert rec.late_frames == 2 and rec.frames_saved == 30  # the stored timeline stays real time
    steps = list(np.diff(ticks))  # tick 19's frame fills the two empty slots, then tick 22's follows
    assert steps.count(0) == 2 and steps.count(3) == 1 and steps.count(1) == len(steps) - 3

    rec, ctx = _recorder(hand_model, tmp_path / "ds2", num_episodes=1, episode_time_s=1.0)
    rec.start()
    _feed(rec, ctx, hand_model, 100, skip={32, 33})  # late at the very end: the episode still holds 1 s
    rec.stop()
    assert rec.frames_saved == 30


def test_keys_save_discard_and_stop(hand_model, tmp_path):
    from orca.record.episodes import Event

    rec, ctx = _recorder(hand_model, tmp_path / "ds", num_episodes=5, episode_time_s=5.0)
    rec.start()
    k = _feed(rec, ctx, hand_model, 10)
    rec.control.post(Event.DISCARD)  # discard and redo
    k = _feed(rec, ctx, hand_model, 10, k)
    assert rec.episodes_discarded == 1 and rec.episodes_saved == 0
    k = _feed(rec, ctx, hand_model, 10, k)
    rec.control.post(Event.SAVE)  # save now
    k = _feed(rec, ctx, hand_model, 3, k)
    assert rec.episodes_saved == 1
    k = _feed(rec, ctx, hand_model, 10, k)
    rec.control.post(Event.STOP)  # the episode in progress is dropped
    _feed(rec, ctx, hand_model, 3, k)
    assert rec.finished() and rec.episodes_discarded == 2
    rec.stop()
    info = load_dataset(tmp_path / "ds")
    assert info["episodes"] == 1


def test_low_free_space_refuses_to_start_an_episode(hand_model, tmp_path, monkeypatch):
    import shutil
    from collections import namedtuple

    import orca.record.lerobot as mod

    usage = namedtuple("usage", "total used free")
    monkeypatch.setattr(mod.shutil, "disk_usage", lambda p: usage(10**9, 10**9 - 10**6, 10**6))
    rec, ctx = _recorder(hand_model, tmp_path / "ds")
    rec.start()
    with pytest.raises(OrcaError, match=r"only 1 MB free .* free some space; the 0 saved episode"):
        _feed(rec, ctx, hand_model, 10)
    rec.stop()
    assert not (tmp_path / "ds").exists()  # the session saved nothing: no half-made dataset left
    assert shutil.disk_usage is not None


def test_disk_full_during_a_save_rolls_back_that_episode_only(hand_model, tmp_path, monkeypatch):
    import pyarrow.parquet as pq

    rec, ctx = _recorder(hand_model, tmp_path / "ds", num_episodes=3)
    rec.start()
    k = _feed(rec, ctx, hand_model, 20)
    assert rec.episodes_saved == 1
    real = pq.ParquetWriter.write_table

    def full(self, *a, **kw):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(pq.ParquetWriter, "write_table", full)
    with pytest.raises(OrcaError, match=r"No space left on device.*free disk space.*1 saved episode"):
        _feed(rec, ctx, hand_model, 40, k)
    rec.stop()
    monkeypatch.setattr(pq.ParquetWriter, "write_table", real)
    root = tmp_path / "ds"
    assert not (root / ".orca-journal.json").exists()
    assert sorted(p.name for p in (root / "data" / "chunk-000").iterdir()) == ["file-000.parquet"]
    info = load_dataset(root)
    assert info["episodes"] == 1 and info["lengths"] == [15]


def test_resume_refuses_a_dataset_recorded_differently(hand_model, tmp_path):
    rec, ctx = _recorder(hand_model, tmp_path / "ds", num_episodes=1)
    rec.start()
    _feed(rec, ctx, hand_model, 30)
    rec.stop()
    from orca.record.lerobot import LeRobotRecorder

    other = dict(TASK, camera_width=48)
    ctx2 = RunContext(hand=hand_model, rate_hz=30.0, task=other, clock=SimClock())
    cfg = LeRobotRecorder.Config(root=str(tmp_path / "ds"), raw_mcap=False, keyboard=False)
    with pytest.raises(ConfigError, match=r"stores 'observation.images.top' as video \(32, 32, 3\)"):
        LeRobotRecorder(cfg, ctx2).start()
    cfg = LeRobotRecorder.Config(root=str(tmp_path / "ds"), raw_mcap=False, keyboard=False, resume=False)
    with pytest.raises(ConfigError, match="already exists"):
        LeRobotRecorder(cfg, RunContext(hand=hand_model, rate_hz=30.0, task=TASK, clock=SimClock())).start()


def test_a_plain_dataset_folder_from_an_older_release_is_adopted_and_appended_to(hand_model, tmp_path):
    import shutil

    root = tmp_path / "ds"
    rec, ctx = _recorder(hand_model, root, num_episodes=1)
    rec.start()
    _feed(rec, ctx, hand_model, 20)
    rec.stop()
    assert root.is_symlink() and load_dataset(root)["episodes"] == 1
    # what an older orca left: the dataset itself at root, no versions
    plain = tmp_path / "plain"
    shutil.copytree(root.resolve(), plain)
    root.unlink()
    shutil.rmtree(tmp_path / "ds.versions")
    plain.rename(root)
    rec, ctx = _recorder(hand_model, root, num_episodes=1)
    rec.start()
    assert root.is_symlink()  # adopted before the first episode
    _feed(rec, ctx, hand_model, 20)
    rec.stop()
    info = load_dataset(root)
    assert info["episodes"] == 2 and info["lengths"] == [15, 15]
    assert sorted(p.name for p in (tmp_path / "ds.versions").iterdir()) == ["v000001"]
