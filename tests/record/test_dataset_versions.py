"""The dataset folder is a symlink to one complete version: a kill at any point of an episode's save leaves it
loadable by LeRobotDataset with every finished episode (before any repair), and leaves no encoder running."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from orca.record import versions as versions_mod
from orca.record.versions import DatasetVersions

REPO = Path(__file__).resolve().parents[2]


def _dataset(root: Path, episodes: int = 1) -> None:
    """A stand-in for a LeRobot folder (the layout is what matters here)."""
    (root / "meta" / "episodes" / "chunk-000").mkdir(parents=True)
    (root / "data" / "chunk-000").mkdir(parents=True)
    (root / "meta" / "info.json").write_text(json.dumps({"total_episodes": episodes}))
    (root / "meta" / "episodes" / "chunk-000" / "file-000.parquet").write_bytes(b"ep0")
    (root / "data" / "chunk-000" / "file-000.parquet").write_bytes(b"data0")


def _tree(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_a_save_goes_to_a_new_version_and_commits_by_swapping_the_link(tmp_path):
    root = tmp_path / "ds"
    v = DatasetVersions(root)
    first = v.next()
    assert not first.exists() and not os.path.lexists(root)  # no dataset yet: LeRobotDataset.create makes it
    _dataset(first)
    v.commit(first)
    assert root.is_symlink() and os.readlink(root) == "ds.versions/v000001" and v.current() == first
    before = _tree(root)

    work = v.next()  # the next episode is recorded into a clone
    data = "data/chunk-000/file-000.parquet"
    assert os.stat(work / data).st_ino == os.stat(first / data).st_ino  # data and videos: hard links
    assert os.stat(work / "meta/info.json").st_ino != os.stat(first / "meta/info.json").st_ino  # meta: a copy
    (work / "meta" / "info.json").write_text(json.dumps({"total_episodes": 2}))  # rewritten in place, as LeRobot does
    (work / "data" / "chunk-000" / "file-001.parquet").write_bytes(b"partial")
    (work / "images").mkdir()
    assert _tree(root) == before  # nothing of the unfinished save is visible at root
    v.commit(work)
    assert json.loads((root / "meta/info.json").read_text())["total_episodes"] == 2
    assert not (root / "images").exists()  # LeRobot's staging of the saved episode is not part of the version
    assert not first.exists() and sorted(p.name for p in v.store.iterdir()) == ["v000002"]


def test_recover_drops_what_a_kill_left_and_keeps_the_committed_version(tmp_path):
    root = tmp_path / "ds"
    v = DatasetVersions(root)
    first = v.next()
    _dataset(first)
    v.commit(first)
    work = v.next()
    (work / "data" / "chunk-000" / "file-001.parquet").write_bytes(b"partial")
    (tmp_path / ".ds.link.tmp").symlink_to("ds.versions/v000002")  # a kill between making the link and the swap
    assert v.recover()
    assert v.current() == first and not work.exists() and not os.path.lexists(tmp_path / ".ds.link.tmp")
    assert not v.recover()  # nothing more to undo

    fresh = DatasetVersions(tmp_path / "new")  # killed before its first episode was committed: nothing remains
    _dataset(fresh.next())
    assert fresh.recover() and not fresh.store.exists() and not os.path.lexists(fresh.root)


@pytest.mark.parametrize("exchange", [True, False], ids=["renameat2", "two-renames"])
def test_a_plain_dataset_folder_is_adopted(tmp_path, monkeypatch, exchange):
    root = tmp_path / "ds"
    _dataset(root)
    before = _tree(root)
    if not exchange:
        monkeypatch.setattr(versions_mod, "_exchange", lambda a, b: False)
    v = DatasetVersions(root)
    v.adopt()
    assert root.is_symlink() and v.current() == v.store / "v000000" and _tree(root) == before
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []

    # the fallback cut between its two renames: the name is missing for an instant; recover links it again
    os.unlink(root)
    assert not v.recover() and v.current() == v.store / "v000000" and _tree(root) == before


def test_a_link_of_the_users_own_is_adopted_and_its_target_left_alone(tmp_path):
    elsewhere = tmp_path / "mine"
    _dataset(elsewhere)
    before = _tree(elsewhere)
    (tmp_path / "ds").symlink_to(elsewhere)
    v = DatasetVersions(tmp_path / "ds")
    v.adopt()
    assert v.current() == v.store / "v000000" and _tree(v.root) == before and _tree(elsewhere) == before


#: Runs in its own process: records one episode, then for each kill point forks a recorder that appends a second
#: episode and SIGKILLs itself at that point of the save (the n-th file operation it makes, seen by an audit hook,
#: or a time into the save, while the two cameras' encoders run), then loads every dataset as it was left.
DRIVER = textwrap.dedent("""
    import json, os, signal, shutil, sys, threading, time
    from pathlib import Path
    import numpy as np
    tmp = Path(sys.argv[1])
    pids = tmp / "forked.txt"
    os.register_at_fork(after_in_child=lambda: pids.open("a").write(f"{os.getpid()} {os.getppid()}\\n"))
    from orca.core.hand_model import default_hand_model
    from orca.core.types import Image, Observation, OrcaJointPositions
    from orca.pipeline.component import RunContext
    from orca.pipeline.timing import SimClock
    from orca.record.lerobot import LeRobotRecorder
    model = default_hand_model()
    TASK = {"name": "cube", "text": "t", "render_fps": 30, "cameras": ["top", "wrist"], "camera_width": 32,
            "camera_height": 32}
    FS = ("open", "os.", "shutil.")
    state = {"armed": False, "n": 0, "kill_at": None, "pid": -1}

    def hook(event, args):
        if state["armed"] and event.startswith(FS) and os.getpid() == state["pid"]:
            state["n"] += 1
            if state["n"] == state["kill_at"]:
                os.kill(os.getpid(), signal.SIGKILL)
    sys.addaudithook(hook)
    save = LeRobotRecorder._save
    def armed_save(self, t, why):
        state["armed"], state["t0"] = True, time.perf_counter()
        if state.get("kill_after_s") is not None:
            threading.Timer(state["kill_after_s"], lambda: os.kill(os.getpid(), signal.SIGKILL)).start()
        save(self, t, why)
        state["armed"] = False
        state["save_s"] = time.perf_counter() - state["t0"]
        if "out" in state:
            os.write(state["out"], b"saved\\n")
    LeRobotRecorder._save = armed_save
    from orca.record.versions import DatasetVersions
    commit = DatasetVersions.commit
    def counted_commit(self, version):
        commit(self, version)
        state.setdefault("commit_at", state["n"])
    DatasetVersions.commit = counted_commit

    def record(root, episodes):
        ctx = RunContext(hand=model, rate_hz=30.0, task=TASK, clock=SimClock())
        rec = LeRobotRecorder(LeRobotRecorder.Config(root=str(root), raw_mcap=False, keyboard=False, vcodec="h264",
                              num_episodes=episodes, episode_time_s=0.5), ctx)
        rec.on_message = lambda m: None
        rec.start()
        lo, hi = model.lower, model.upper
        for k in range(30):
            if rec.finished():
                break
            t = k / 30.0
            ctx.clock.set(t)
            q = lo + (hi - lo) * (0.5 + 0.4 * np.sin(0.3 * k))
            obs = Observation(state=OrcaJointPositions.from_array(q, model=model),
                              action=OrcaJointPositions.from_array(q, model=model), time=t)
            rec.record("sink.observation", obs, t)
            for cam in ("top", "wrist"):
                rec.record(f"sink.{cam}", Image(cam, np.full((32, 32, 3), k % 256, np.uint8), t), t)
        return rec

    def child(root, out, kill_at=None, kill_after_s=None):
        r, w = out
        os.close(r)
        state.update(pid=os.getpid(), kill_at=kill_at, kill_after_s=kill_after_s, out=w)
        state.pop("commit_at", None)  # the base recording's, in the parent
        rec = record(root, episodes=3)  # the second episode of the dataset is saved, then the third begins
        info = {"events": state["n"], "save_s": state["save_s"], "commit_at": state["commit_at"]}
        os.write(w, json.dumps(info).encode() + b"\\n")
        os._exit(0)

    def run(name, **kill):
        dst = tmp / name
        shutil.copytree(tmp / "base", dst, symlinks=True)
        r, w = os.pipe()
        pid = os.fork()
        if pid == 0:
            try:
                child(dst / "ds", (r, w), **kill)
            finally:
                os._exit(3)
        os.close(w)
        with os.fdopen(r) as f:
            lines = f.read().splitlines()
        _, status = os.waitpid(pid, 0)
        return {"root": str(dst / "ds"), "lines": lines, "killed": os.WIFSIGNALED(status)}

    rec = record(tmp / "base" / "ds", episodes=1)
    rec.stop()
    dry = run("dry")
    info = json.loads(dry["lines"][-1])
    # six kills up to the commit point (encoding, parquet, metadata, fsync, the link swap), two after it (dropping
    # the old version, cloning the next one), two at times into the save (while the encoders run)
    c = info["commit_at"]
    points = sorted({int(x) for x in [*np.linspace(1, c, 6), *np.linspace(c + 1, info["events"], 3)[1:]]})
    runs = [run(f"k{n}", kill_at=n) for n in points]
    runs += [run(f"t{int(f * 100)}", kill_after_s=f * info["save_s"]) for f in (0.2, 0.5)]
    import logging
    logging.getLogger("lerobot.utils.import_utils").setLevel(logging.ERROR)
    from lerobot.datasets.lerobot_dataset import LeRobotDataset
    for x in [dry, *runs]:
        try:
            ds = LeRobotDataset("local/t", root=x["root"], video_backend="pyav")
            last = ds[ds.num_frames - 1]
            x["episodes"] = ds.num_episodes
            x["lengths"] = [int(v) for v in ds.meta.episodes["length"]]
            x["pixel"] = [float(last[f"observation.images.{c}"].mean()) for c in ("top", "wrist")]
        except Exception as e:
            x["error"] = f"{type(e).__name__}: {e}"
    time.sleep(0.5)
    forked = [tuple(map(int, ln.split())) for ln in pids.read_text().splitlines()] if pids.exists() else []
    print(json.dumps({**info, "runs": [dry, *runs], "forked": forked}))
""")


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
    except OSError:
        return False


@pytest.mark.slow
@pytest.mark.timeout(450)  # ten recordings and eleven loads: 3 min on a 2-core machine at load average 10
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="fork, PR_SET_PDEATHSIG")
def test_a_kill_anywhere_in_a_save_leaves_every_finished_episode_loadable(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(REPO), HF_HUB_OFFLINE="1", HF_DATASETS_CACHE=str(tmp_path / "hf"),
               OMP_NUM_THREADS="1")  # fmt: skip
    proc = subprocess.run([sys.executable, "-c", DRIVER, str(tmp_path)], check=False, capture_output=True, text=True,
                          env=env, timeout=400)  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-4000:]
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    dry, runs = out["runs"][0], out["runs"][1:]
    assert not dry["killed"] and dry["episodes"] == 2 and out["events"] > 20, dry
    killed = [r for r in runs if r["killed"]]
    assert len(killed) >= 8, runs  # the kill points fell inside the save (the last may follow it)
    for r in runs:
        assert "error" not in r, r  # loadable as the kill left it: no repair ran
        saved = "saved" in r["lines"]
        assert r["episodes"] == (2 if saved else r["episodes"]) and r["episodes"] in (1, 2), r
        assert r["lengths"] == [15] * r["episodes"], r
    assert {r["episodes"] for r in runs} == {1, 2}  # kills before and after the commit point were both hit
    # the forked encoder workers of the killed recorders died with them
    children = {pid for pid, _ in out["forked"]}
    grandchildren = [pid for pid, parent in out["forked"] if parent in children]
    assert grandchildren, "the two cameras were expected to be encoded in worker processes"
    assert [pid for pid in grandchildren if _alive(pid)] == []
