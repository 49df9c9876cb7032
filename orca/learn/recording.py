"""``orca record``: a pipeline whose recorder is ``lerobot``, with the episode plumbing a session needs.

The command composes the usual pipeline config and fills in what recording implies unless the user set it:
``recorder=lerobot``; ``sink=sim`` for a simulation task; the sink's cameras and image size from the task; the
pipeline rate equal to the dataset fps (one tick per frame); no duration limit (the episode count ends the run);
and, for ``source=expert`` (the default for a sim task: demonstrations without a headset), deterministic simulated
time because the planner is slower than real time on small machines.  It then wires the recorder to the sink's
and sources' episode resets and to the scheduler's stop, and shows a progress line.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from orca.errors import OrcaError


def _given(overrides: Sequence[str], key: str) -> bool:
    return any(o.lstrip("+~").partition("=")[0] == key or o.lstrip("+~").startswith(key + ".") for o in overrides)


def _selected(overrides: Sequence[str], group: str) -> bool:
    """Whether the user chose an option of ``group`` (``sink=real``), not just set one of its keys."""
    return any(o.lstrip("+~").partition("=")[0] == group for o in overrides)


def _value(overrides: Sequence[str], key: str) -> str | None:
    for o in overrides:
        k, _, v = o.lstrip("+~").partition("=")
        if k == key:
            return v
    return None


def recording_overrides(overrides: Sequence[str]) -> tuple[list[str], list[str]]:
    """The user's overrides completed with recording's defaults, and one note per default applied."""
    from orca.config import compose
    from orca.schema.contract import task_fps

    out = list(overrides)
    notes: list[str] = []
    task_name = _value(out, "task")
    if not _selected(out, "recorder"):
        out.insert(0, "recorder=lerobot")
    # decide the group defaults from the group choices and the task alone (a key like source.samples only exists
    # once source=expert is chosen)
    key = lambda o: o.lstrip("+~").partition("=")[0]  # noqa: E731
    base = compose([o for o in out if "." not in key(o) or key(o).startswith(("task.", "pipeline."))])
    task = dict(base.get("task") or {})
    if not task:
        raise OrcaError("orca record needs a task: add task=<name> (e.g. task=cube); see conf/task/")
    sim_task = str(task.get("entry_point") or "").startswith("orca.sim.")
    if not _selected(out, "sink") and sim_task:
        out.insert(0, "sink=sim")
        notes.append("sink=sim (a simulation task)")
    sink_choice = _value(out, "sink")
    if not _selected(out, "source") and sim_task and sink_choice in (None, "sim"):
        from orca.sources.plan import shipped_plan_path

        side = str(task.get("side") or "right")
        if shipped_plan_path(str(task.get("name")), side).is_file():
            out.insert(0, "source=plan")
            notes.append(
                f"source=plan (the {task.get('name')} task's demonstrator plan; pass source=<teleop source> to teleoperate)"
            )
    composed = compose(out)
    sink_type = str((composed.get("sink") or {}).get("type", ""))
    source_type = str((composed.get("source") or {}).get("type", ""))
    rec = dict(composed.get("recorder") or {})
    fps = int(rec.get("fps") or task_fps(task))
    if not _given(out, "pipeline.rate_hz"):
        out.append(f"pipeline.rate_hz={fps}")
        notes.append(f"pipeline.rate_hz={fps} (one tick per dataset frame)")
    if not _given(out, "pipeline.duration_s"):
        out.append("pipeline.duration_s=null")
    if not _given(out, "pipeline.wake_on_input"):
        out.append("pipeline.wake_on_input=false")  # ticks on the frame grid only: one tick per stored frame
    from orca.schema.contract import ObservationContract

    ObservationContract.from_task(task, cameras=rec.get("cameras"))  # unknown cameras: one line naming the fix
    if sink_type == "sim":
        cams = rec.get("cameras") or list(task.get("cameras") or [])
        if cams and not _given(out, "sink.cameras"):
            out.append(f"sink.cameras=[{','.join(cams)}]")
            notes.append(f"sink.cameras=[{','.join(cams)}] (the task's cameras)")
        if not _given(out, "sink.camera_rate_hz"):
            out.append("sink.camera_rate_hz=null")  # a frame every tick: the pipeline ticks at the dataset fps
        for dim in ("camera_width", "camera_height"):  # the sink renders at the size the dataset stores
            if dim in task and not _given(out, f"sink.{dim}"):
                out.append(f"sink.{dim}={int(task[dim])}")
    if sink_type == "real":
        cams = list(rec.get("cameras") or task.get("cameras") or [])
        have = dict((composed.get("sink") or {}).get("cameras") or {})
        missing = [c for c in cams if c not in have]
        if missing:
            raise OrcaError(
                f"task '{task_name}' records camera '{missing[0]}' but sink=real has no camera by that name: give "
                f"every camera its OpenCV index or /dev/video path, e.g. "
                f"'sink.cameras={{{','.join(f'{c}:{i}' for i, c in enumerate(cams))}}}', or record fewer with "
                f"recorder.cameras=[{','.join(c for c in cams if c in have)}]"
            )
        for dim in ("camera_width", "camera_height"):  # the sink resizes to the size the dataset stores
            if dim in task and not _given(out, f"sink.{dim}"):
                out.append(f"sink.{dim}={int(task[dim])}")
    if _is_demonstrator(source_type) and not _given(out, "pipeline.deterministic"):
        out.append("pipeline.deterministic=true")
        notes.append(f"pipeline.deterministic=true (source={source_type} is a scripted demonstrator: simulated time)")
    if _is_demonstrator(source_type) and not _given(out, "recorder.discard_failures"):
        out.append("recorder.discard_failures=true")
    return out, notes


def _is_demonstrator(source_type: str) -> bool:
    """Whether ``source=<source_type>`` is a scripted demonstrator (class attribute ``demonstrator = True``)."""
    if not source_type:
        return False
    from orca.pipeline.registry import UnknownComponentError, get

    try:
        return bool(getattr(get("source", source_type), "demonstrator", False))
    except UnknownComponentError:
        return False


@dataclass
class RecordResult:
    root: Path
    repo_id: str
    episodes_saved: int
    episodes_total: int
    discarded: int
    frames: int
    late_frames: int
    report: Any


def record(
    overrides: Sequence[str],
    *,
    status: bool = True,
    echo: Callable[[str], None] | None = None,
) -> RecordResult:
    """Run one recording session (see the module docstring); returns what was recorded."""
    from orca.config import compose
    from orca.learn.tasks import episode_resetter, privileged_state_of, success_fn
    from orca.pipeline import Scheduler, build_pipeline
    from orca.pipeline.status import print_report, status_line
    from orca.record.lerobot import LeRobotRecorder

    say = echo or (lambda m: print(m, file=sys.stderr, flush=True))
    full, notes = recording_overrides(overrides)
    for n in notes:
        say(f"defaults: {n}")
    cfg = compose(full)
    pipeline = build_pipeline(cfg)
    nodes = pipeline.nodes
    recorder = nodes.get("recorder")
    if not isinstance(recorder, LeRobotRecorder):
        raise OrcaError("orca record writes LeRobot datasets: use recorder=lerobot (or `orca run recorder=mcap`)")
    sink = nodes.get("sink")
    resets: list[Callable[[int, float], object]] = []  # (seed, t) -> anything: each starts an episode
    if sink is not None:
        try:
            resets.append(episode_resetter(sink))
        except OrcaError:
            if recorder.config.reset_time_s <= 0 and recorder.config.start != "key":
                say(
                    f"note: sink '{sink.name}' cannot reset the scene; consider recorder.reset_time_s=5 or "
                    "recorder.start=key to reset it by hand between episodes"
                )
    from orca.learn.rollout import reset_component

    for node in nodes.values():
        if node is not sink and node is not recorder and callable(getattr(node, "reset_episode", None)):
            resets.append(functools.partial(reset_component, node))
        if hasattr(node, "state_provider") and sink is not None:  # a demonstrator that reads privileged state
            node.state_provider = privileged_state_of(sink)

    def reset_all(seed: int, t: float) -> None:
        for reset in resets:
            reset(seed, t)

    recorder.on_reset = reset_all if resets else None
    recorder.success_fn = success_fn(pipeline.context.task)

    sched = Scheduler(
        pipeline.graph,
        pipeline.rate_hz,
        deterministic=pipeline.deterministic,
        clock=pipeline.context.clock,
        realtime=pipeline.realtime,
        wake_on_input=pipeline.wake_on_input,
    )
    recorder.on_done = sched.request_stop
    live = _Progress(recorder, status and sys.stderr.isatty())
    recorder.on_message = live.message
    recorder.on_progress = live.tick
    report = sched.run(max_ticks=pipeline.max_ticks, duration_s=pipeline.duration_s)
    live.close()
    if status:
        print_report(report)
    elif echo is None:
        say(status_line(report))
    return RecordResult(
        root=recorder.root, repo_id=recorder.repo_id, episodes_saved=recorder.episodes_saved,
        episodes_total=recorder.episodes_before + recorder.episodes_saved, discarded=recorder.episodes_discarded,
        frames=recorder.frames_saved, late_frames=recorder.late_frames, report=report,
    )  # fmt: skip


class _Progress:
    """A live line: the recorder's episode status and the pipeline's rate; messages print above it."""

    def __init__(self, recorder: Any, tty: bool) -> None:
        self.recorder = recorder
        self.tty = tty
        self.stream = sys.stderr
        self._shown = False

    def tick(self) -> None:
        if not self.tty:
            return
        r = self.recorder
        line = (
            f"{r.status()} | saved {r.episodes_saved}/{r.config.num_episodes} discarded {r.episodes_discarded} "
            f"late frames {r.late_frames}"
        )
        self.stream.write("\r\x1b[2K" + line[:160])
        self.stream.flush()
        self._shown = True

    def message(self, msg: str) -> None:
        if self.tty and self._shown:
            self.stream.write("\r\x1b[2K")
        self.stream.write(msg + "\n")
        self.stream.flush()

    def close(self) -> None:
        if self.tty and self._shown:
            self.stream.write("\n")
            self.stream.flush()
