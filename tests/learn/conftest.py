"""Fixtures of the learning tests: a small dataset recorded once per session by the real CLI, headless.

Everything runs the commands a user runs (``orca record``, ``orca train``, ``orca eval``) in subprocesses, so
the dataset is loaded by a fresh process exactly as lerobot tools would load it.  Cameras are 64x64 and the
demonstrator is the task's default (source=plan); the recording path is the same.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

#: a short, light recording session (64x64 cameras, 1 s episodes kept whatever their outcome)
RECORD_FAST = [
    "task=cube", "task.camera_width=64", "task.camera_height=64", "recorder.episode_time_s=1.0",
    "recorder.discard_failures=false", "-q",
]  # fmt: skip


def orca_env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO) + os.pathsep + env.get("PYTHONPATH", "")
    env.setdefault("MUJOCO_GL", "egl")
    env["HF_HUB_OFFLINE"] = "1"
    env.setdefault("OMP_NUM_THREADS", "2")
    return env


def run_orca(*args: str, timeout: float = 300, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run(
        [sys.executable, "-m", "orca.cli", *args], capture_output=True, text=True, env=orca_env(), timeout=timeout
    )
    if check and proc.returncode != 0:
        raise AssertionError(f"orca {' '.join(args)} exited {proc.returncode}:\n{proc.stderr[-4000:]}")
    return proc


#: the cheapest session: scripted poses in real time on the simulated hand (for recorder behaviour, not demos)
RECORD_POSES = [
    "task=cube", "source=poses", "source.rate_hz=30", "task.camera_width=32", "task.camera_height=32",
    "recorder.episode_time_s=1.0", "recorder.end_on_success=false", "-q",
]  # fmt: skip


def load_dataset(root) -> dict:
    """What a LeRobotDataset at ``root`` holds (in this process; the fresh-process check is LOAD_DATASET)."""
    import logging

    logging.getLogger("lerobot.utils.import_utils").setLevel(logging.ERROR)
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("local/test", root=root, video_backend="pyav")
    last = ds[ds.num_frames - 1]
    cams = [k for k in ds.meta.features if k.startswith("observation.images.")]
    return {
        "episodes": ds.num_episodes, "frames": ds.num_frames, "fps": ds.fps,
        "lengths": [int(x) for x in ds.meta.episodes["length"]],
        "image_std": float(last[cams[0]].std()) if cams else None,
    }  # fmt: skip


def run_python(code: str, timeout: float = 300) -> dict:
    """Run ``code`` in a fresh interpreter; it prints one JSON object as its last line."""
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=orca_env(), timeout=timeout)
    if proc.returncode != 0:
        raise AssertionError(f"fresh process failed ({proc.returncode}):\n{proc.stderr[-4000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


LOAD_DATASET = """
import json, logging, sys
logging.getLogger("lerobot.utils.import_utils").setLevel(logging.ERROR)
from lerobot.datasets.lerobot_dataset import LeRobotDataset
root = sys.argv[1] if len(sys.argv) > 1 else {root!r}
ds = LeRobotDataset("local/test", root=root, video_backend="pyav")
last = ds[ds.num_frames - 1]
first = ds[0]
out = {{
    "episodes": ds.num_episodes, "frames": ds.num_frames, "fps": ds.fps, "robot_type": ds.meta.robot_type,
    "lengths": [int(x) for x in ds.meta.episodes["length"]],
    "features": {{k: [v["dtype"], list(v["shape"])] for k, v in ds.meta.features.items()}},
    "names": ds.meta.features["observation.state"]["names"],
    "task": first["task"], "tasks": list(ds.meta.tasks.index),
    "top": list(last["observation.images.top"].shape), "top_std": float(last["observation.images.top"].std()),
    "wrist_mean": float(first["observation.images.wrist"].mean()),
    "timestamps": [float(ds[i]["timestamp"]) for i in range(3)],
    "state0": first["observation.state"].tolist(),
}}
print(json.dumps(out))
"""


@pytest.fixture(scope="session")
def recorded(tmp_path_factory) -> Path:
    """Two short expert episodes recorded headless by ``orca record`` (task=cube, sink=sim by default)."""
    root = tmp_path_factory.mktemp("record") / "orca-cube"
    run_orca("record", *RECORD_FAST, "-n", "2", "--root", str(root), timeout=400)
    return root


@pytest.fixture(scope="session")
def trained(recorded, tmp_path_factory) -> Path:
    """A few-step ACT trained on the recorded dataset by ``orca train`` (lerobot's training)."""
    out = tmp_path_factory.mktemp("train") / "run"
    proc = run_orca(
        "train", f"dataset.root={recorded}", "policy=act_cpu", "policy.dim_model=32", "policy.n_heads=2",
        "policy.dim_feedforward=64", "policy.chunk_size=5", "policy.n_action_steps=5", "steps=2", "batch_size=2",
        "num_workers=0", "save_freq=2", "log_freq=1", f"output_dir={out}", timeout=400,
    )  # fmt: skip
    ckpt = Path(proc.stdout.strip().splitlines()[-1])
    assert ckpt == out / "checkpoints" / "last" / "pretrained_model"
    return ckpt
