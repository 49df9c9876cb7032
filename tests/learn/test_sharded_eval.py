"""``orca eval ... workers=K``: one report over all seeds, the one a serial evaluation of the same seeds writes."""

from __future__ import annotations

import json

import pytest

from orca.errors import OrcaError
from orca.learn.evaluate import EpisodeResult, EvalReport
from orca.learn.sharded_eval import join_reports

from .conftest import run_orca


def _shard(tmp_path, name, indices, seed=7):
    d = tmp_path / "shards" / name
    d.mkdir(parents=True)
    eps = []
    for i in indices:
        video = d / f"episode_{i:03d}_seed{seed + i}.mp4"
        video.write_bytes(b"mp4 %d" % i)
        eps.append(EpisodeResult(index=i, seed=seed + i, success=i % 2 == 0, steps=10, seconds=0.1,
                                 time_to_success_s=0.1 if i % 2 == 0 else None, video=str(video)))  # fmt: skip
    EvalReport(policy="act run@last", task="cube", episodes=eps, fps=30).save(d / "report.json")
    return d


def test_join_reports_orders_episodes_moves_videos_and_counts_over_all(tmp_path):
    out = tmp_path / "out"
    b = _shard(tmp_path, "shard-001", [3, 4])
    a = _shard(tmp_path, "shard-000", [0, 1, 2])
    rep = join_reports([b, a], out)
    assert [e.index for e in rep.episodes] == [0, 1, 2, 3, 4] and [e.seed for e in rep.episodes] == [7, 8, 9, 10, 11]
    assert rep.successes == 3 and rep.n == 5 and rep.policy == "act run@last" and rep.fps == 30
    for e in rep.episodes:
        assert e.video == str(out / f"episode_{e.index:03d}_seed{e.seed}.mp4")
        assert (out / f"episode_{e.index:03d}_seed{e.seed}.mp4").read_bytes() == b"mp4 %d" % e.index
    assert not list(a.glob("*.mp4"))


def test_join_reports_refuses_a_gap(tmp_path):
    with pytest.raises(OrcaError, match=r"not one contiguous range"):
        join_reports([_shard(tmp_path, "s0", [0]), _shard(tmp_path, "s1", [2])], tmp_path / "out")
    with pytest.raises(OrcaError, match=r"missing or unreadable"):
        join_reports([tmp_path / "nowhere"], tmp_path / "out")


def _comparable(report: dict) -> dict:
    rep = {k: v for k, v in report.items() if k != "wall_s"}
    rep["per_episode"] = [{**e, "video": e["video"] and e["video"].rsplit("/", 1)[1]} for e in report["per_episode"]]
    return rep


@pytest.mark.slow
@pytest.mark.timeout(900)  # with the record + train fixtures: 10 min on a 2-core machine at load ~10
def test_sharded_eval_writes_the_serial_report(trained, tmp_path):
    args = ["eval", "task=cube", f"policy.path={trained.parent.parent.parent}", "eval.episodes=3", "eval.episode_s=0.5",
            "eval.seed=7"]  # fmt: skip
    run_orca(*args, "sink.episode_clock=true", f"eval.output_dir={tmp_path / 'serial'}", timeout=300)
    sharded = run_orca(*args, "workers=2", f"eval.output_dir={tmp_path / 'sharded'}", timeout=300)
    assert sharded.stdout.strip().splitlines()[-1] == str(tmp_path / "sharded" / "report.json")
    assert "shard 1 (episodes 2-2, seeds 9-9): done" in sharded.stderr
    a = json.loads((tmp_path / "serial" / "report.json").read_text())
    b = json.loads((tmp_path / "sharded" / "report.json").read_text())
    assert _comparable(a) == _comparable(b)  # success rate, interval, every episode's outcome, metrics and curve
    assert [e["seed"] for e in b["per_episode"]] == [7, 8, 9] and b["episodes"] == 3
    for e in b["per_episode"]:  # each video beside the report, the same pictures as the serial run's
        name = e["video"].rsplit("/", 1)[1]
        assert (tmp_path / "sharded" / name).read_bytes() == (tmp_path / "serial" / name).read_bytes()
    assert (tmp_path / "sharded" / "alignment.png").is_file() and not (tmp_path / "sharded" / "shards").exists()
