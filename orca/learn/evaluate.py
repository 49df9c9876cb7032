"""Closed-loop evaluation: N seeded rollouts of a policy through a sink, success rate with a confidence interval.

Each episode resets the sink's scene with its own seed (``seed + i``, so two policies evaluated with the same
seed face the same initial conditions), resets the policy, and runs until the task reports success
(``Observation.extras['success']``) or the time limit.  The report gives successes / episodes, the Wilson score
interval, per-episode time to success and final task metrics, and one MP4 per episode.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from orca.learn.rollout import Rollout
from orca.learn.stats import wilson_interval
from orca.pipeline.component import Component


@dataclass
class EpisodeResult:
    index: int
    seed: int
    success: bool
    steps: int
    seconds: float  # simulated time until success or the limit
    time_to_success_s: float | None
    final: dict[str, float] = field(default_factory=dict)  # last value of each scalar extra (alignment, ...)
    video: str | None = None
    curve: list[float] = field(default_factory=list)  # per-step value of `curve_key` (for plots)


@dataclass
class EvalReport:
    policy: str
    task: str
    episodes: list[EpisodeResult]
    confidence: float = 0.95
    wall_s: float = 0.0
    fps: int = 30
    device: str = "cpu"

    @property
    def n(self) -> int:
        return len(self.episodes)

    @property
    def successes(self) -> int:
        return sum(e.success for e in self.episodes)

    @property
    def rate(self) -> float:
        return self.successes / self.n if self.n else 0.0

    @property
    def interval(self) -> tuple[float, float]:
        return wilson_interval(self.successes, self.n, self.confidence)

    def summary(self) -> str:
        lo, hi = self.interval
        return (
            f"{self.successes}/{self.n} successful ({100 * self.rate:.0f} %, {100 * self.confidence:.0f} % Wilson "
            f"interval {100 * lo:.0f}-{100 * hi:.0f} %)"
        )

    def to_dict(self) -> dict[str, Any]:
        lo, hi = self.interval
        return {
            "policy": self.policy, "task": self.task, "episodes": self.n, "successes": self.successes,
            "success_rate": self.rate, "confidence": self.confidence, "interval": [lo, hi],
            "wall_s": self.wall_s, "fps": self.fps, "device": self.device,
            "per_episode": [asdict(e) for e in self.episodes],
        }  # fmt: skip

    def save(self, path: Path | str) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(json.dumps(self.to_dict(), indent=2))
        tmp.replace(path)
        return path


def extras_metrics(obs: Any) -> dict[str, float]:
    """The scalar extras of an observation (a sink that reports ``success`` itself)."""
    return {k: float(np.asarray(v).reshape(-1)[0]) for k, v in obs.extras.items() if np.asarray(v).size == 1}


def evaluate(
    policy: Any,
    sink: Component,
    *,
    episodes: int = 10,
    episode_s: float = 10.0,
    seed: int = 0,
    task: str | None = None,
    metrics: Callable[[Any], dict[str, float]] = extras_metrics,
    resetter: Callable[[int, float], None] | None = None,
    hold_s: float = 0.0,
    video_dir: Path | str | None = None,
    video_cameras: Sequence[str] | None = None,
    curve_key: str | None = "alignment",
    policy_name: str = "",
    task_name: str = "",
    on_episode: Callable[[EpisodeResult], None] | None = None,
    first: int = 0,
) -> EvalReport:
    """Roll ``policy`` out ``episodes`` times on ``sink`` (started).

    Episode ``i`` (from ``first``: a shard of a larger evaluation starts further on) has the seed ``seed + i``.
    ``metrics(obs)`` gives the task metrics of an observation, ``success`` among them (1 = success);
    ``resetter(seed, t)`` starts an episode (default: the sink's own ``reset_episode``).
    """
    from orca.learn.video import VideoWriter, compose_frame

    fps = int(round(sink.ctx.rate_hz))
    max_steps = max(1, int(round(episode_s * fps)))
    hold_steps = int(round(hold_s * fps))
    rollout = Rollout(sink, policy, task=task, resetter=resetter)
    results: list[EpisodeResult] = []
    started = time.perf_counter()
    for i in range(first, first + episodes):
        ep_seed = seed + i
        obs = rollout.reset(ep_seed)
        writer = None
        if video_dir is not None:
            writer = VideoWriter(Path(video_dir) / f"episode_{i:03d}_seed{ep_seed}.mp4", fps)
        success_step: int | None = None
        curve: list[float] = []
        steps = 0
        try:
            for steps in range(1, max_steps + 1):
                obs = rollout.step()
                m = metrics(obs)
                if curve_key and curve_key in m:
                    curve.append(float(m[curve_key]))
                if success_step is None and m.get("success", 0.0) > 0.5:
                    success_step = steps
                if writer is not None:
                    cams = list(video_cameras) if video_cameras else sorted(rollout.images)
                    imgs = [np.asarray(rollout.images[c].pixels) for c in cams if c in rollout.images]
                    if imgs:
                        label = f"ep {i} seed {ep_seed}  t={steps / fps:4.1f}s" + ("  SUCCESS" if success_step else "")
                        writer.add(compose_frame(imgs, label, success_step is not None))
                if success_step is not None and steps - success_step >= hold_steps:
                    break
        finally:
            if writer is not None:
                writer.close()
        res = EpisodeResult(
            index=i, seed=ep_seed, success=success_step is not None, steps=steps, seconds=steps / fps,
            time_to_success_s=success_step / fps if success_step is not None else None, final=metrics(obs),
            video=str(writer.path) if writer is not None and writer.frames else None, curve=curve,
        )  # fmt: skip
        results.append(res)
        if on_episode is not None:
            on_episode(res)
    return EvalReport(
        policy=policy_name, task=task_name, episodes=results, wall_s=time.perf_counter() - started, fps=fps,
        device=str(getattr(policy, "device", "cpu")),
    )  # fmt: skip


def _run_name(path: Path | None) -> str:
    """A checkpoint's short name: its training run folder (``.../<run>/checkpoints/<step>/pretrained_model``)."""
    if path is None:
        return ""
    p = Path(path)
    if p.name == "pretrained_model" and p.parent.parent.name == "checkpoints":
        return f"{p.parent.parent.parent.name}@{p.parent.name}"
    return p.name


def plot_report(report: EvalReport, path: Path | str, threshold: float | None = None) -> Path:
    """One picture of an evaluation: the task metric over time per episode, successes in green."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.6), dpi=110)
    for e in report.episodes:
        if e.curve:
            t = np.arange(1, len(e.curve) + 1) / report.fps
            ax.plot(t, e.curve, color="tab:green" if e.success else "tab:red", alpha=0.8, lw=1.2)
    if threshold is not None:
        ax.axhline(threshold, color="k", ls="--", lw=0.8, label="success threshold")
        ax.legend(loc="upper left", fontsize=8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("alignment of the red face with up")
    ax.set_title(f"{report.policy or 'policy'}: {report.summary()}", fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


@dataclass
class EvalSettings:
    """``orca eval`` options (``policy.*`` and ``eval.*`` overrides)."""

    path: str | None = None
    device: str = "auto"
    dataset_root: str | None = None
    episodes: int = 10
    episode_s: float = 10.0
    seed: int = 1_000_000  # far from the seeds demonstrations are recorded with (0, 1, 2, ...)
    hold_s: float = 0.0
    video: bool = True
    output_dir: str | None = None
    task_text: str | None = None
    first: int = 0  # index of the first episode (a shard of a sharded evaluation: seeds seed + first, ...)

    @classmethod
    def split(cls, overrides: Sequence[str]) -> tuple[EvalSettings, list[str]]:
        """This command's ``policy.*``/``eval.*`` overrides, and the rest (the pipeline's)."""
        from orca.errors import ConfigError

        s = cls()
        rest = []
        fields = {
            "policy.path": "path", "policy.device": "device", "policy.dataset_root": "dataset_root",
            "policy.task_text": "task_text",
        }  # fmt: skip
        fields.update({f"eval.{k}": k for k in ("episodes", "episode_s", "seed", "hold_s", "video", "output_dir",
                                                 "first")})  # fmt: skip
        for ov in overrides:
            key, _sep, value = ov.partition("=")
            if key.startswith(("policy.", "eval.")):
                if key not in fields:
                    import difflib

                    close = difflib.get_close_matches(key, list(fields), n=1)
                    hint = f" (did you mean '{close[0]}'?)" if close else ""
                    raise ConfigError(f"{key}: unknown eval option{hint}; valid: {', '.join(fields)}")
                name = fields[key]
                typ = type(getattr(s, name)) if getattr(s, name) is not None else str
                try:
                    v: Any = (value.lower() in ("1", "true", "yes")) if typ is bool else typ(value)
                except ValueError:
                    raise ConfigError(f"{key}={value}: expected a {typ.__name__}") from None
                setattr(s, name, None if value == "null" else v)
            else:
                rest.append(ov)
        if not s.path:
            raise ConfigError(
                "orca eval needs the policy: policy.path=<training output dir or pretrained_model folder>"
            )
        if s.episodes < 1 or s.episode_s <= 0 or s.first < 0:
            raise ConfigError("eval.episodes must be >= 1, eval.episode_s > 0 and eval.first >= 0")
        return s, rest


def run_eval(overrides: Sequence[str], *, echo: Callable[[str], None] = print) -> tuple[EvalReport, Path]:
    """``orca eval``: load the policy, build the sink of the composed config, roll out, write the report."""
    from orca.config import compose, load_hand, to_dict
    from orca.errors import OrcaError
    from orca.learn.policy import LeRobotPolicyAdapter
    from orca.learn.tasks import episode_resetter, task_metrics
    from orca.pipeline import make_component
    from orca.pipeline.component import RunContext
    from orca.pipeline.timing import SimClock
    from orca.schema.contract import ObservationContract

    settings, rest = EvalSettings.split(overrides)
    keys = [o.lstrip("+~").partition("=")[0] for o in rest]
    if "task" not in keys:
        raise OrcaError("orca eval needs a task: add task=<name> (e.g. task=cube)")
    assert settings.path is not None  # split() refuses a missing one
    from orca.learn.rl_policy import RLPolicyAdapter, policy_dir

    if policy_dir(settings.path) is not None:  # an `orca train-rl` run: NumPy MLP on the sim's privileged state
        policy: Any = RLPolicyAdapter.from_pretrained(settings.path)
    else:
        policy = LeRobotPolicyAdapter.from_pretrained(
            settings.path, device=settings.device, dataset_root=settings.dataset_root
        )
    contract: ObservationContract = policy.contract
    cfg_over = list(rest)
    if "sink" not in keys:
        cfg_over.insert(0, "sink=sim")
    if contract.cameras and not any(k == "sink.cameras" for k in keys):
        cfg_over.append(f"sink.cameras=[{','.join(contract.camera_names)}]")
        cam = contract.cameras[0]
        cfg_over += [f"sink.camera_height={cam.height}", f"sink.camera_width={cam.width}"]
        if not any(k == "sink.camera_rate_hz" for k in keys):
            cfg_over.append("sink.camera_rate_hz=null")  # an image every tick: the rollout ticks at the dataset fps
    cfg = compose(cfg_over)
    task = to_dict(cfg.get("task"))
    sink_cfg = to_dict(cfg.get("sink"))
    if contract.cameras and sink_cfg.get("type") == "sim":  # what the sink will render must be what it learnt on
        rendered = {
            **task, "cameras": list(sink_cfg.get("cameras") or []),
            "camera_width": sink_cfg.get("camera_width"), "camera_height": sink_cfg.get("camera_height"),
        }  # fmt: skip
        ObservationContract.from_task(rendered, fps=contract.fps).check_compatible(contract)
    rate = float(contract.fps)
    ctx = RunContext(
        hand=load_hand(cfg), rate_hz=rate, seed=int(cfg.get("seed", 0)), deterministic=True, clock=SimClock(),
        output_dir=Path(cfg.pipeline.get("output_dir") or "outputs"), task=task,
    )  # fmt: skip
    sink = make_component("sink", to_dict(cfg.sink), ctx)
    if sink is None:
        raise OrcaError("orca eval needs a sink to roll out on: sink=sim")
    stamp = time.strftime("%Y-%m-%d/%H-%M-%S")
    out = Path(settings.output_dir) if settings.output_dir else ctx.output_dir / "eval" / stamp
    out.mkdir(parents=True, exist_ok=True)
    text = settings.task_text if settings.task_text is not None else (task.get("text") or contract.task)
    echo(
        f"evaluating {policy.type} policy {policy.path} on task={task.get('name')} sink={sink.name}: "
        f"{settings.episodes} episodes of up to {settings.episode_s:g} s at {contract.fps} fps, "
        f"seeds from {settings.seed + settings.first}"
    )
    sink.start()
    try:
        bind = getattr(policy, "bind", None)
        if callable(bind):  # a policy that reads the simulator (RL on privileged state)
            bind(sink, task)
        report = evaluate(
            policy, sink, episodes=settings.episodes, episode_s=settings.episode_s, seed=settings.seed, task=text,
            metrics=lambda obs: task_metrics(obs, task), resetter=episode_resetter(sink), hold_s=settings.hold_s,
            video_dir=out if settings.video else None, video_cameras=contract.camera_names or None,
            policy_name=f"{policy.type} {_run_name(policy.path)}", task_name=str(task.get("name", "")),
            first=settings.first,
            on_episode=lambda e: echo(
                f"  episode {e.index} (seed {e.seed}): {'success' if e.success else 'failure'} after {e.seconds:.1f} s"
                + (f", final alignment {e.final['alignment']:+.2f}" if "alignment" in e.final else "")
            ),
        )  # fmt: skip
    finally:
        sink.safe_stop()
        sink.stop()
    report.save(out / "report.json")
    threshold = math.cos(math.radians(float(task["success_angle_deg"]))) if "success_angle_deg" in task else None
    if any(e.curve for e in report.episodes):
        plot_report(report, out / "alignment.png", threshold=threshold)
    echo(f"{report.summary()}; report, videos and plot in {out}")
    return report, out
