"""Recording overhead: can orca record 30 fps with two 224x224 cameras on 2 cores without falling behind?

Three measurements, printed as tables (python benchmarks/bench_record.py [--quick]; full run: about 5 min on 2
cores, --quick about 1.5 min; --smoke: 15 frames and 0.5 s episodes, ~40 s, the figures mean nothing; the test
suite runs it):

1. **Per-frame cost, orca's recorder vs lerobot's own writer, interleaved.**  The same 90 rendered sim frames
   (top + wrist, 224x224, a hand moving over the cube) are written as one 3 s episode per round, A B A B:
   A = ``recorder=lerobot`` fed through its pipeline tap (``record()`` for the observation and both images:
   bundling, pairing, the contract's checks, ``add_frame``), B = ``LeRobotDataset.add_frame`` called directly with
   the same frames (what lerobot-record does per frame).  Both use 4 image-writer threads and AV1 (libsvtav1),
   lerobot's defaults.  Reported: per-frame p50/p99 in the loop, the save (encode + commit) time, and ratios.
2. **The whole pipeline in real time**: ``orca record task=cube source=poses sink=sim`` at 30 Hz, physics +
   rendering both cameras + recording, against the same pipeline with ``recorder=none``, interleaved.  Reported:
   achieved rate, overruns, frame slots the recorder had to fill (``late_frames``), tick p50/p99.
3. **Encoding at save**: seconds per episode-second for libsvtav1 (default) and h264.
"""

from __future__ import annotations

import argparse
import datetime
import logging
import os
import platform
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")
REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import cpu_model, smoke_banner  # noqa: E402 - benchmarks/ on sys.path


def render_frames(n: int) -> list[tuple]:
    """``n`` ticks of (Observation, top Image, wrist Image) from the sim sink with the hand moving."""
    from orca.config import compose, load_hand, to_dict
    from orca.core.types import OrcaJointPositions
    from orca.pipeline import make_component
    from orca.pipeline.component import Inputs, RunContext
    from orca.pipeline.timing import SimClock

    cfg = compose(["task=cube", "sink=sim", "sink.cameras=[top,wrist]"])
    ctx = RunContext(hand=load_hand(cfg), rate_hz=30, task=to_dict(cfg.task), clock=SimClock(), deterministic=True)
    sink = make_component("sink", to_dict(cfg.sink), ctx)
    sink.start()
    lo, hi = ctx.hand.lower, ctx.hand.upper
    base = sink.hand.get_joint_targets()
    out = []
    for k in range(n):
        q = np.clip(base + 0.3 * np.sin(2 * np.pi * k / 45) * (hi - lo) / 4, lo, hi)
        res = sink.step(
            Inputs({"command": OrcaJointPositions.from_array(q, model=ctx.hand)}, {"command": True}), k / 30
        )
        out.append((res["observation"], res["top"], res["wrist"]))
    sink.stop()
    return out, ctx


def bench_orca(frames, ctx, root: Path, vcodec: str = "libsvtav1") -> dict:
    from orca.pipeline.component import RunContext
    from orca.pipeline.timing import SimClock
    from orca.record.lerobot import LeRobotRecorder

    n = len(frames)
    c = RunContext(hand=ctx.hand, rate_hz=30, task=ctx.task, clock=SimClock(), deterministic=True)
    cfg = LeRobotRecorder.Config(root=str(root), raw_mcap=False, keyboard=False, num_episodes=1,
                                 episode_time_s=(n - 3) / 30, end_on_success=False, vcodec=vcodec)  # fmt: skip
    rec = LeRobotRecorder(cfg, c)
    rec.on_message = lambda m: None
    rec.start()
    lat = []
    cpu0 = time.process_time()
    for k, (obs, top, wrist) in enumerate(frames):
        t = k / 30
        c.clock.set(t)
        t0 = time.perf_counter()
        rec.record("sink.observation", obs, t)
        rec.record("sink.top", top, t)
        rec.record("sink.wrist", wrist, t)
        lat.append(time.perf_counter() - t0)
        if rec.finished():
            break
    rec.stop()
    cpu = time.process_time() - cpu0  # all threads of the process: the loop, image writers, encoders
    save = rec.save_s[-1] if rec.save_s else float("nan")
    lat = sorted(lat[:-1] if rec.save_s else lat)  # the last call ran the save
    return {"p50": np.percentile(lat, 50), "p99": np.percentile(lat, 99), "save": save, "frames": rec.frames_saved,
            "cpu_ms_per_frame": 1e3 * cpu / max(1, rec.frames_saved)}  # fmt: skip


def bench_lerobot(frames, ctx, root: Path) -> dict:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from orca.schema.contract import ObservationContract

    contract = ObservationContract.from_task(ctx.task)
    ds = LeRobotDataset.create("local/bench", fps=30, features=contract.features(), root=root, robot_type="orca_hand",
                               use_videos=True, image_writer_threads=4, video_backend="pyav")  # fmt: skip
    lat = []
    n = len(frames) - 3
    cpu0 = time.process_time()
    for k in range(n):
        obs, top, wrist = frames[k]
        nxt = frames[k + 1][0]
        frame = {"observation.state": obs.state.as_array().astype(np.float32),
                 "action": nxt.action.as_array().astype(np.float32),
                 "observation.images.top": top.pixels, "observation.images.wrist": wrist.pixels,
                 "task": "rotate the cube so the red face points up"}  # fmt: skip
        t0 = time.perf_counter()
        ds.add_frame(frame)
        lat.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    ds.save_episode()
    ds.finalize()
    save = time.perf_counter() - t0
    cpu = time.process_time() - cpu0
    lat.sort()
    return {"p50": np.percentile(lat, 50), "p99": np.percentile(lat, 99), "save": save, "frames": n,
            "cpu_ms_per_frame": 1e3 * cpu / n}  # fmt: skip


def bench_realtime_feed(frames, ctx, root: Path, seconds: float) -> dict:
    """orca's recorder fed pre-rendered frames on a real 30 Hz clock: does recording alone keep up?"""
    from orca.pipeline.component import RunContext
    from orca.pipeline.timing import RealClock, sleep_until
    from orca.record.lerobot import LeRobotRecorder

    clock = RealClock()
    c = RunContext(hand=ctx.hand, rate_hz=30, task=ctx.task, clock=clock)
    cfg = LeRobotRecorder.Config(root=str(root), raw_mcap=False, keyboard=False, num_episodes=1,
                                 episode_time_s=seconds, end_on_success=False)  # fmt: skip
    rec = LeRobotRecorder(cfg, c)
    rec.on_message = lambda m: None
    rec.start()
    t0 = clock.time() + 0.05
    k, overruns, work = 0, 0, []
    cpu0 = time.process_time()
    while not rec.finished():
        due = t0 + k / 30
        now = sleep_until(due, 0.001, clock.time) if clock.time() < due else clock.time()
        obs, top, wrist = frames[k % len(frames)]
        cpu_last, t_last = time.process_time(), now
        s0 = time.perf_counter()
        rec.record("sink.observation", obs, now)
        rec.record("sink.top", top, now)
        rec.record("sink.wrist", wrist, now)
        took = time.perf_counter() - s0
        if not rec.finished():
            work.append(took)
        if clock.time() - due > 1 / 30:
            overruns += 1
        k += 1
    rec.stop()
    # CPU of every thread of this process (loop + image writers) while recording, up to the tick that saved
    cpu_pct = 100 * (cpu_last - cpu0) / max(t_last - t0, 1e-9)
    return {"frames": rec.frames_saved, "late": rec.late_frames, "overruns": overruns,
            "p99": np.percentile(work, 99), "cpu_pct": cpu_pct,
            "save": rec.save_s[-1] if rec.save_s else float("nan")}  # fmt: skip


def bench_pipeline(seconds: float, with_recorder: bool, root: Path) -> dict:
    from orca.config import compose
    from orca.learn.recording import record, recording_overrides
    from orca.pipeline import Scheduler, build_pipeline

    over = ["task=cube", "source=poses", "source.rate_hz=30", "recorder.episode_time_s=" + str(seconds),
            "recorder.end_on_success=false", "recorder.keyboard=false", "recorder.num_episodes=1",
            f"recorder.root={root}", "recorder.raw_mcap=false"]  # fmt: skip
    if with_recorder:
        r = record(over, status=False, echo=lambda m: None)
        rep = r.report
        late = r.late_frames
        frames = r.frames
    else:
        full, _ = recording_overrides(over)
        full = [o for o in full if not o.startswith("recorder")] + [
            "recorder=none",
            f"pipeline.duration_s={seconds + 0.2}",
        ]
        p = build_pipeline(compose(full))
        rep = Scheduler(p.graph, p.rate_hz, clock=p.context.clock).run(duration_s=seconds + 0.2)
        late, frames = 0, 0
    sink = rep.node("sink")
    return {"rate": rep.rate_hz, "overruns": rep.overruns, "late": late, "frames": frames,
            "tick_p50": rep.tick_p50_ms, "tick_p99": rep.tick_p99_ms, "sink_p99": sink.p99_ms,
            "rec_p99": rep.node("recorder").p99_ms if with_recorder else float("nan")}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=5.0, help="episode length of the real-time runs")
    ap.add_argument("--quick", action="store_true", help="1 round, 2 s episodes")
    ap.add_argument("--smoke", action="store_true", help="1 round, 15 frames, 0.5 s episodes; figures mean nothing")
    args = ap.parse_args()
    n_frames, n_warm = 93, 12
    if args.quick:
        args.rounds, args.seconds = 1, 2.0
    if args.smoke:
        smoke_banner()
        args.rounds, args.seconds, n_frames, n_warm = 1, 0.5, 15, 0  # no warm-up: nothing is timed for real
    logging.getLogger("lerobot.utils.import_utils").setLevel(logging.ERROR)
    logging.getLogger().setLevel(logging.WARNING)
    import lerobot
    import mujoco

    print(f"# bench_record  {datetime.date.today()}  {cpu_model()}  {os.cpu_count()} cores  python "
          f"{platform.python_version()}  lerobot {lerobot.__version__}  mujoco {mujoco.__version__}")  # fmt: skip
    tmp = Path(tempfile.mkdtemp(prefix="bench_record_"))
    try:
        frames, ctx = render_frames(n_frames)
        if n_warm:  # warm-up (imports, encoder start)
            bench_orca(frames[:n_warm], ctx, tmp / "warm_a")
            bench_lerobot(frames[:n_warm], ctx, tmp / "warm_b")
        a, b = [], []
        for r in range(args.rounds):
            a.append(bench_orca(frames, ctx, tmp / f"a{r}"))
            b.append(bench_lerobot(frames, ctx, tmp / f"b{r}"))
        med = lambda rows, k: statistics.median(x[k] for x in rows)  # noqa: E731
        ratio = lambda k: statistics.median(x[k] / y[k] for x, y in zip(a, b, strict=True))  # noqa: E731
        print(f"\n## 1. per frame, 2 cameras 224x224 ({n_frames - 3}-frame episodes, median of", args.rounds, "rounds)")
        print(f"| writer | loop p50 ms | loop p99 ms | save s ({n_frames - 3} frames) | frames |")
        print("|---|---|---|---|---|")
        print(f"| orca recorder=lerobot (3 taps/tick) | {1e3 * med(a, 'p50'):.2f} | {1e3 * med(a, 'p99'):.2f} | "
              f"{med(a, 'save'):.2f} | {a[0]['frames']} |")  # fmt: skip
        print(f"| lerobot LeRobotDataset.add_frame | {1e3 * med(b, 'p50'):.2f} | {1e3 * med(b, 'p99'):.2f} | "
              f"{med(b, 'save'):.2f} | {b[0]['frames']} |")  # fmt: skip
        print(
            f"| ratio orca/lerobot (median per round) | {ratio('p50'):.2f} | {ratio('p99'):.2f} | {ratio('save'):.2f} | |"
        )
        print(f"| CPU per frame, all threads (ms): orca {med(a, 'cpu_ms_per_frame'):.1f}, lerobot "
              f"{med(b, 'cpu_ms_per_frame'):.1f} (loop + image writers + encoding at save) | | | | |")  # fmt: skip
        print(f"budget at 30 fps: 33.3 ms per tick; orca's recorder uses {100 * med(a, 'p50') * 30:.1f} % of it (p50)")

        print(
            f"\n## 1b. orca's recorder alone on a real 30 Hz clock (pre-rendered frames), {args.seconds:g} s episodes"
        )
        print(
            "| round | frames | filled frame slots | overruns | record() p99 ms | CPU % of one core while recording |"
        )
        print("|---|---|---|---|---|---|")
        for r in range(args.rounds):
            x = bench_realtime_feed(frames, ctx, tmp / f"rt{r}", args.seconds)
            print(
                f"| {r} | {x['frames']} | {x['late']} | {x['overruns']} | {1e3 * x['p99']:.2f} | {x['cpu_pct']:.0f} |"
            )

        print(
            f"\n## 2. real-time pipeline at 30 Hz: sim physics + 2 cameras 224x224 + recording, {args.seconds:g} s episodes"
        )
        print(
            "| pipeline | achieved Hz | overruns | filled frame slots | frames | tick p50 ms | tick p99 ms | sink p99 ms | recorder p99 ms |"
        )
        print("|---|---|---|---|---|---|---|---|---|")
        rows = {"recorder=lerobot": [], "recorder=none": []}
        for r in range(args.rounds):
            rows["recorder=lerobot"].append(bench_pipeline(args.seconds, True, tmp / f"p{r}"))
            rows["recorder=none"].append(bench_pipeline(args.seconds, False, tmp / f"q{r}"))
        for name, rs in rows.items():
            m = lambda k: statistics.median(x[k] for x in rs)  # noqa: E731, B023 - used at once, in this iteration
            print(f"| {name} | {m('rate'):.1f} | {m('overruns'):g} | {m('late'):g} | {m('frames'):g} | {m('tick_p50'):.1f} | "
                  f"{m('tick_p99'):.1f} | {m('sink_p99'):.1f} | {m('rec_p99'):.1f} |")  # fmt: skip
        print("(the recorder's p99 includes the one tick that encodes and commits the episode)")

        print(f"\n## 3. encoding at save ({n_frames - 3} frames = {(n_frames - 3) / 30:g} s, 2 cameras)")
        print("| codec | save s | s per episode-second |")
        print("|---|---|---|")
        for codec in ("libsvtav1", "h264"):
            s = statistics.median(
                bench_orca(frames, ctx, tmp / f"c{codec}{r}", vcodec=codec)["save"] for r in range(args.rounds)
            )
            print(f"| {codec} | {s:.2f} | {s / ((n_frames - 3) / 30):.2f} |")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(
        "\nreproduce: PYTHONPATH=. python benchmarks/bench_record.py "
        + ("--smoke" if args.smoke else f"--rounds {args.rounds} --seconds {args.seconds:g}")
    )


if __name__ == "__main__":
    main()
