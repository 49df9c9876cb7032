"""``orca train`` (lerobot's training, a few steps on CPU) and ``orca eval`` (closed-loop rollouts in sim)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from .conftest import run_orca


def test_few_step_training_writes_a_lerobot_checkpoint(trained, recorded):
    cfg = json.loads((trained / "config.json").read_text())
    assert cfg["type"] == "act" and cfg["pretrained_backbone_weights"] is None  # offline: nothing downloaded
    assert set(cfg["input_features"]) == {"observation.state", "observation.images.top", "observation.images.wrist"}
    assert cfg["output_features"]["action"]["shape"] == [17]
    assert (trained / "model.safetensors").stat().st_size > 0
    assert (trained / "policy_preprocessor.json").is_file() and (trained / "policy_postprocessor.json").is_file()
    train_cfg = json.loads((trained / "train_config.json").read_text())
    assert train_cfg["dataset"]["root"] == str(recorded) and train_cfg["steps"] == 2
    run_dir = trained.parents[2]  # <output_dir>/checkpoints/last/pretrained_model
    rows = (run_dir / "loss.csv").read_text().splitlines()
    assert rows[0] == "step,loss" and [r.split(",")[0] for r in rows[1:]] == ["1", "2"]  # log_freq=1
    assert all(np.isfinite(float(r.split(",")[1])) for r in rows[1:])
    assert (run_dir / "loss.png").stat().st_size > 1000


def test_loss_log_reads_lerobots_lines_and_rounded_steps():
    from orca.learn.train import LossLog

    log = LossLog(log_freq=500)
    log.feed("step:500 smpl:4K ep:20 epch:2.81 loss:1.250 grdn:12.1 lr:1.0e-05 l1_loss:0.301 kld_loss:0.09")
    log.feed("Training:  50%|#####     | 1000/2000")  # not a metrics line
    log.feed("step:1K smpl:8K ep:40 epch:5.62 loss:0.731 grdn:9.0 lr:1.0e-05 l1_loss:0.2")
    log.feed("step:2K smpl:16K ep:80 epch:11.2 loss:0.402 l1_loss:0.1")  # not a plain integer: counted on
    assert log.points == [(500, 1.25), (1000, 0.731), (1500, 0.402)]
    resumed = LossLog(log_freq=500, start=2000)  # a run resumed at step 2000 counts on from there
    resumed.feed("step:2K smpl:20K ep:100 epch:14 loss:0.390")
    assert resumed.points == [(2500, 0.39)]


def test_loss_log_of_a_resumed_run_keeps_the_earlier_leg(tmp_path):
    from orca.learn.train import LossLog

    (tmp_path / "loss.csv").write_text("step,loss\n100,2.0\nedited by hand\n200,1.5\n300,1.0\n")
    log = LossLog(log_freq=100, start=200)  # resumed from the step-200 checkpoint: the step-300 point is replaced
    log.feed("step:300 loss:1.2")
    assert log.write(tmp_path, keep_earlier=True) == tmp_path / "loss.png"
    assert (tmp_path / "loss.csv").read_text() == "step,loss\n100,2\n200,1.5\n300,1.2\n"


def test_resume_continues_a_moved_run_and_keeps_its_loss_curve(trained, tmp_path):
    """resume=true on a copy of a run: training goes on from its last step, in the copy, with the whole curve."""
    import shutil

    from orca.learn.train import checkpoint_step

    src = trained.parents[2]
    run = tmp_path / "moved"
    shutil.copytree(src, run, symlinks=True)  # checkpoints/last is a link, as lerobot wrote it
    before = (src / "loss.csv").read_text()
    proc = run_orca("train", f"output_dir={run}", "resume=true", "steps=3", "batch_size=2", "num_workers=0",
                    "save_freq=3", "log_freq=1", timeout=400)  # fmt: skip
    assert Path(proc.stdout.strip().splitlines()[-1]) == run / "checkpoints" / "last" / "pretrained_model"
    assert checkpoint_step(run) == 3 and checkpoint_step(src) == 2  # the original run is untouched
    assert (run / "checkpoints" / "000003" / "pretrained_model" / "model.safetensors").is_file()
    rows = (run / "loss.csv").read_text().splitlines()
    assert [r.split(",")[0] for r in rows[1:]] == ["1", "2", "3"]  # steps 1-2 from the first leg, 3 from this one
    assert rows[1:3] == before.splitlines()[1:3]
    assert (src / "loss.csv").read_text() == before


@pytest.mark.parametrize(
    ("args", "message"),
    [(["steps=2"], "already at step 2; raise steps"), (["steps=5", "output_dir=EMPTY"], "holds no checkpoint")],
)
def test_resume_mistakes_are_one_line(trained, tmp_path, args, message):
    empty = tmp_path / "empty"
    empty.mkdir()
    args = [a.replace("EMPTY", str(empty)) for a in args]
    if not any(a.startswith("output_dir=") for a in args):
        args.append(f"output_dir={trained.parents[2]}")
    proc = run_orca("train", "resume=true", *args, check=False, timeout=120)
    assert proc.returncode != 0
    assert message in proc.stderr and "Traceback" not in proc.stderr


def test_eval_reports_success_rate_with_interval_and_videos(trained, tmp_path):
    out = tmp_path / "eval"
    proc = run_orca("eval", "task=cube", f"policy.path={trained.parent.parent.parent}", "eval.episodes=2",
                    "eval.episode_s=0.5", f"eval.output_dir={out}", "eval.seed=7", timeout=300)  # fmt: skip
    assert proc.stdout.strip().splitlines()[-1] == str(out / "report.json")
    rep = json.loads((out / "report.json").read_text())
    assert rep["episodes"] == 2 and 0 <= rep["successes"] <= 2
    lo, hi = rep["interval"]
    assert 0.0 <= lo <= rep["success_rate"] <= hi <= 1.0 and hi - lo > 0.3  # two episodes: a wide interval
    assert [e["seed"] for e in rep["per_episode"]] == [7, 8]
    assert all(e["steps"] == 15 or e["success"] for e in rep["per_episode"])  # 0.5 s at 30 fps
    assert all(-1.0 <= e["final"]["alignment"] <= 1.0 for e in rep["per_episode"])
    import av

    for e in rep["per_episode"]:
        with av.open(e["video"]) as c:
            frames = [f.to_ndarray(format="rgb24") for f in c.decode(video=0)]
        assert len(frames) == e["steps"] and frames[0].shape[1] >= 128  # both cameras side by side
        assert np.asarray(frames[-1]).std() > 5
    assert (out / "alignment.png").is_file()


def test_policy_is_a_pipeline_source(trained):
    proc = run_orca(
        "run", "task=cube", "sink=sim", "sink.cameras=[top,wrist]", "sink.camera_width=64", "sink.camera_height=64",
        "source=policy", f"source.path={trained}", "pipeline.rate_hz=30", "pipeline.max_ticks=8",
        "pipeline.deterministic=true", "pipeline.duration_s=null", timeout=300,
    )  # fmt: skip
    assert "actions=7" in proc.stderr.replace(" ", "") or "actions=7" in proc.stdout.replace(" ", "")


def test_public_api_step_policy(trained):
    """The documented API: LeRobotPolicyAdapter.from_pretrained(...) and stepping a sink with it."""
    from orca.config import compose, load_hand, to_dict
    from orca.learn import LeRobotPolicyAdapter
    from orca.learn.rollout import step_policy
    from orca.pipeline import make_component
    from orca.pipeline.component import RunContext
    from orca.pipeline.timing import SimClock

    policy = LeRobotPolicyAdapter.from_pretrained(trained, device="cpu")
    assert policy.type == "act" and policy.contract.camera_names == ("top", "wrist")
    cfg = compose(
        ["task=cube", "sink=sim", "sink.cameras=[top,wrist]", "sink.camera_width=64", "sink.camera_height=64"]
    )
    ctx = RunContext(hand=load_hand(cfg), rate_hz=30, task=to_dict(cfg.task), clock=SimClock(), deterministic=True)
    sink = make_component("sink", to_dict(cfg.sink), ctx)
    sink.start()
    try:
        start = sink.hand.get_joint_targets()
        for _ in range(3):
            obs = step_policy(sink, policy, task="rotate the cube")
        assert obs.state.is_complete and set(obs.images) == {"top", "wrist"}
        assert sink.commands == 3 and not np.allclose(sink.hand.get_joint_targets(), start)
    finally:
        sink.stop()


def test_bad_policy_path_is_one_line(tmp_path):
    proc = run_orca("eval", "task=cube", f"policy.path={tmp_path / 'nope'}", check=False, timeout=120)
    assert proc.returncode == 2 and "does not exist" in proc.stderr and "Traceback" not in proc.stderr
    proc = run_orca("train", f"dataset.root={tmp_path}", check=False, timeout=120)
    assert proc.returncode == 2 and "is not a LeRobot dataset" in proc.stderr


@pytest.mark.parametrize("bad", ["eval.episodez=3", "policy.pth=x"])
def test_unknown_eval_option_names_the_valid_ones(bad):
    proc = run_orca("eval", "task=cube", bad, check=False, timeout=120)
    assert proc.returncode == 2 and "unknown eval option" in proc.stderr and "did you mean" in proc.stderr
