"""``orca train gpus=N``: lerobot's multi-GPU launch (``accelerate launch --multi_gpu``) is formed correctly.

No GPU is needed: the command is checked against accelerate's own argument parser and lerobot's training
arguments; running it for real needs a machine with N CUDA GPUs.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from orca.config import compose
from orca.errors import ConfigError
from orca.learn.train import TrainSettings, command_line, launch_argv

from .conftest import orca_env


def _dataset(tmp_path: Path) -> Path:
    root = tmp_path / "orca-cube"
    (root / "meta").mkdir(parents=True)
    (root / "meta" / "info.json").write_text(json.dumps({"total_episodes": 3}))
    return root


def _settings(*overrides: str) -> TrainSettings:
    return TrainSettings.from_config(compose(list(overrides), config_name="train"))


def test_multi_gpu_launch_is_accelerates_documented_form(tmp_path):
    ds = _dataset(tmp_path)
    s = _settings(f"dataset.root={ds}", "gpus=4", "steps=10", 'accelerate_args=["--mixed_precision=bf16"]')
    s.check()
    argv = launch_argv(s)
    bindir = Path(sys.executable).parent
    assert argv[:5] == [
        str(bindir / "accelerate"),
        "launch",
        "--multi_gpu",
        "--num_processes=4",
        "--mixed_precision=bf16",
    ]
    assert argv[5] == str(bindir / "lerobot-train") and Path(argv[5]).exists() and Path(argv[0]).exists()
    train_args = argv[6:]
    assert train_args == s.lerobot_args("cuda")  # the same lerobot-train arguments a one-GPU run gets
    assert f"--dataset.root={ds}" in train_args and "--policy.device=cuda" in train_args and "--steps=10" in train_args

    from accelerate.commands.launch import launch_command_parser

    parsed = launch_command_parser().parse_args(argv[2:])  # accelerate itself reads it as meant
    assert parsed.multi_gpu and parsed.num_processes == 4 and parsed.mixed_precision == "bf16"
    assert parsed.training_script == str(bindir / "lerobot-train") and parsed.training_script_args == train_args

    line = command_line(s, "cuda")
    assert line.startswith("accelerate launch --multi_gpu --num_processes=4 --mixed_precision=bf16 lerobot-train ")


def test_one_gpu_runs_in_process_as_before(tmp_path):
    s = _settings(f"dataset.root={_dataset(tmp_path)}")
    assert s.gpus == 1 and command_line(s, "cpu").startswith("lerobot-train --dataset.repo_id=local/orca-cube ")
    with pytest.raises(ConfigError, match="needs no launcher"):
        launch_argv(s)


@pytest.mark.parametrize("bad, says", [("gpus=0", "needs at least 1"), ("device=cpu", "trains on CUDA GPUs")])
def test_bad_multi_gpu_settings_are_refused(tmp_path, bad, says):
    s = _settings(f"dataset.root={_dataset(tmp_path)}", "gpus=2", bad)
    with pytest.raises(ConfigError, match=says):
        s.check()


def test_dry_run_prints_the_launch_and_a_machine_without_gpus_says_so(tmp_path):
    ds = _dataset(tmp_path)
    run = [sys.executable, "-m", "orca.cli", "train", f"dataset.root={ds}", "gpus=2"]
    dry = subprocess.run([*run[:4], "--dry-run", *run[4:]], capture_output=True, text=True, env=orca_env(), timeout=120,
                         check=False)  # fmt: skip
    assert dry.returncode == 0, dry.stderr[-2000:]
    assert dry.stdout.startswith("accelerate launch --multi_gpu --num_processes=2 lerobot-train --dataset.repo_id=")
    import torch

    if torch.cuda.device_count() >= 2:
        pytest.skip("this machine has the GPUs: the launch would run")
    real = subprocess.run([*run, f"output_dir={tmp_path / 'out'}"], capture_output=True, text=True, env=orca_env(),
                          timeout=120, check=False)  # fmt: skip
    assert real.returncode == 2 and "gpus=2 but this machine has" in real.stderr and "Traceback" not in real.stderr
    assert not (tmp_path / "out").exists()
