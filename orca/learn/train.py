"""``orca train``: LeRobot's own training loop (``lerobot-train``) on an orca dataset, offline by default.

orca does not reimplement training.  It turns its settings (``conf/train.yaml`` + ``conf/policy/<name>.yaml``)
into the exact ``lerobot-train`` arguments, prints that command (so the same run can be repeated with lerobot
alone, on any machine), and runs lerobot's ``train()`` in-process through lerobot's own argument parser, with its
plugin discovery, checkpointing, logging and resume.  Offline-friendly means: no pretrained weights are fetched
unless the policy config asks for them (``pretrained_backbone_weights`` is ``null`` in the shipped ACT and
Diffusion configs), no Hub push, no Weights & Biases.
"""

from __future__ import annotations

import contextlib
import json
import logging
import re
import sys
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from orca.errors import ConfigError, OrcaError


@dataclass
class TrainSettings:
    """One training run.  Field names follow ``lerobot-train`` where they have an equivalent."""

    dataset_root: Path | None = None
    dataset_repo_id: str | None = None
    policy: Mapping[str, Any] = field(default_factory=lambda: {"type": "act", "pretrained_backbone_weights": None})
    steps: int = 100_000
    batch_size: int = 8
    num_workers: int = 4
    seed: int = 1000
    device: str = "auto"
    output_dir: Path | None = None
    job_name: str | None = None
    save_freq: int = 20_000
    log_freq: int = 200
    resume: bool = False
    wandb: bool = False
    push_to_hub: bool = False
    policy_repo_id: str | None = None
    episodes: Sequence[int] | None = None
    extra_args: Sequence[str] = ()
    gpus: int = 1  # > 1: lerobot's multi-GPU training, one process per GPU through `accelerate launch`
    accelerate_args: Sequence[str] = ()  # more `accelerate launch` options, e.g. ["--mixed_precision=bf16"]

    @classmethod
    def from_config(cls, cfg: Any) -> TrainSettings:
        """From the composed ``conf/train.yaml`` (an OmegaConf node or a plain mapping)."""
        from orca.config import to_dict

        d = to_dict(cfg)
        ds = dict(d.pop("dataset", {}) or {})
        policy = dict(d.pop("policy", {}) or {})
        extra = list(d.pop("lerobot_args", []) or [])
        accel = list(d.pop("accelerate_args", []) or [])
        known = set(cls.__dataclass_fields__)
        bad = [k for k in d if k not in known]
        if bad:
            import difflib

            close = difflib.get_close_matches(bad[0], sorted(known), n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise ConfigError(f"{bad[0]}: unknown training setting{hint}; valid: {', '.join(sorted(known))}")
        out = cls(**{k: v for k, v in d.items() if k in known})
        out.policy = policy or out.policy
        out.dataset_root = Path(ds["root"]) if ds.get("root") else None
        out.dataset_repo_id = ds.get("repo_id")
        out.episodes = ds.get("episodes")
        out.output_dir = Path(out.output_dir) if out.output_dir else None
        out.extra_args = extra
        out.accelerate_args = accel
        return out

    # --- derived -------------------------------------------------------------------------------------------
    def resume_step(self) -> int:
        """The step a resumed run continues from (its last checkpoint's); 0 for a fresh run."""
        if not (self.resume and self.output_dir is not None):
            return 0
        return checkpoint_step(self.output_dir)

    @property
    def policy_type(self) -> str:
        t = self.policy.get("type")
        if not t:
            raise ConfigError("policy.type is not set: choose a policy, e.g. policy=act (see conf/policy/)")
        return str(t)

    def repo_id(self) -> str:
        if self.dataset_repo_id:
            return self.dataset_repo_id
        if self.dataset_root is None:
            raise ConfigError("no dataset: set dataset.root=<folder of a LeRobot dataset> (or dataset.repo_id)")
        return f"local/{self.dataset_root.name}"

    def check(self) -> None:
        """Fail early, with the fix, on the mistakes lerobot reports late or obscurely."""
        if self.resume:  # the dataset, policy and output folder come from the run being continued
            self._check_resume()
        elif self.dataset_root is not None:
            info = self.dataset_root / "meta" / "info.json"
            if not info.is_file():
                raise ConfigError(
                    f"dataset.root: {self.dataset_root} is not a LeRobot dataset (no meta/info.json): record one with "
                    "`orca record task=cube` or point at an existing dataset folder"
                )
            total = json.loads(info.read_text()).get("total_episodes", 0)
            if not total:
                raise ConfigError(f"dataset.root: {self.dataset_root} has no episode yet: record some first")
        elif not self.dataset_repo_id:
            raise ConfigError("no dataset: set dataset.root=<folder of a LeRobot dataset> (or dataset.repo_id)")
        if self.steps < 1 or self.batch_size < 1:
            raise ConfigError("steps and batch_size must be at least 1")
        if self.output_dir is not None and self.output_dir.exists() and not self.resume:
            raise ConfigError(
                f"output_dir: {self.output_dir} already exists: choose a new output_dir, or pass resume=true to "
                "continue that run"
            )
        if self.push_to_hub and not self.policy_repo_id:
            raise ConfigError("push_to_hub=true needs policy_repo_id=<hf user>/<model name>")
        if self.gpus < 1:
            raise ConfigError(f"gpus={self.gpus}: needs at least 1 (gpus=4 trains on 4 GPUs of this machine)")
        if self.gpus > 1 and self.device not in ("auto", "cuda"):
            raise ConfigError(
                f"gpus={self.gpus} trains on CUDA GPUs: leave device=auto (or device=cuda), not device={self.device}"
            )

    def _check_resume(self) -> None:
        if self.output_dir is None:
            raise ConfigError("resume=true needs output_dir=<the folder of the run to continue>")
        done = checkpoint_step(self.output_dir)
        if not done:
            raise ConfigError(
                f"resume=true: {self.output_dir} holds no checkpoint to continue from (checkpoints/last): set "
                "output_dir to an earlier run's folder, or drop resume=true to start a new run"
            )
        if self.steps <= done:
            raise ConfigError(
                f"steps={self.steps}: the run in {self.output_dir} is already at step {done}; raise steps to "
                "train it further"
            )

    def lerobot_args(self, device: str | None = None) -> list[str]:
        """The ``lerobot-train`` arguments of this run."""
        from orca.learn.policy import resolve_device

        if self.resume and self.output_dir is not None:
            last = self.output_dir / "checkpoints" / "last" / "pretrained_model" / "train_config.json"
            args = [f"--config_path={last}", "--resume=true"]
        else:
            args = [f"--dataset.repo_id={self.repo_id()}"]
            if self.dataset_root is not None:
                args.append(f"--dataset.root={self.dataset_root}")
            args.append("--dataset.video_backend=pyav")
            if self.episodes:
                args.append(f"--dataset.episodes=[{','.join(str(int(e)) for e in self.episodes)}]")
            base = self.policy.get("path")
            # a pretrained base (pi0, smolvla) is loaded by lerobot from --policy.path; others start from a type
            args.append(f"--policy.path={base}" if base else f"--policy.type={self.policy_type}")
            for key, value in self.policy.items():
                if key in ("type", "path"):
                    continue
                args.append(f"--policy.{key}={_arg(value)}")
            args.append(f"--policy.device={device or resolve_device(self.device)}")
            args.append(f"--policy.push_to_hub={_arg(self.push_to_hub)}")
            if self.policy_repo_id:
                args.append(f"--policy.repo_id={self.policy_repo_id}")
        args += [
            f"--steps={self.steps}",
            f"--batch_size={self.batch_size}",
            f"--num_workers={self.num_workers}",
            f"--seed={self.seed}",
            f"--save_freq={self.save_freq}",
            f"--log_freq={self.log_freq}",
            f"--wandb.enable={_arg(self.wandb)}",
        ]
        if self.output_dir is not None:
            # on resume too: the checkpoint's config names the folder the run was first written to, so a run that
            # was moved or copied (from a cluster, say) would otherwise go on writing into the old place
            args.append(f"--output_dir={self.output_dir}")
        if self.job_name:
            args.append(f"--job_name={self.job_name}")
        return args + list(self.extra_args)


def _arg(value: Any) -> str:
    """A value as lerobot's (draccus) command line spells it."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(_arg(v) for v in value) + "]"
    if isinstance(value, Mapping):
        return json.dumps(dict(value))
    return str(value)


def launch_argv(settings: TrainSettings, device: str | None = None) -> list[str]:
    """The ``accelerate launch`` command line of a multi-GPU run (``gpus > 1``): lerobot's documented way,
    ``accelerate launch --multi_gpu --num_processes=N lerobot-train ...``, with this environment's executables
    (lerobot's training loop is written against accelerate: each process takes one GPU and its share of a batch)."""
    if settings.gpus <= 1:
        raise ConfigError("a single-GPU run needs no launcher: set gpus=2 or more for accelerate's multi-GPU launch")
    bindir = Path(sys.executable).parent
    return [
        str(bindir / "accelerate"), "launch", "--multi_gpu", f"--num_processes={settings.gpus}",
        *settings.accelerate_args, str(bindir / "lerobot-train"), *settings.lerobot_args(device or "cuda"),
    ]  # fmt: skip


def command_line(settings: TrainSettings, device: str | None = None) -> str:
    """The equivalent shell command, for the log and for running without orca."""
    import shlex

    if settings.gpus > 1:
        argv = launch_argv(settings, device)
        bindir = str(Path(sys.executable).parent) + "/"
        return " ".join(shlex.quote(a.removeprefix(bindir)) for a in argv)
    return "lerobot-train " + " ".join(shlex.quote(a) for a in settings.lerobot_args(device))


@contextlib.contextmanager
def _argv(args: list[str]) -> Iterator[None]:
    saved = sys.argv
    sys.argv = ["lerobot-train", *args]
    try:
        yield
    finally:
        sys.argv = saved


@dataclass
class TrainResult:
    output_dir: Path
    checkpoint: Path  # the last pretrained_model folder (what `orca eval policy.path=` takes)
    steps: int
    seconds: float
    command: str
    losses: list[tuple[int, float]] = field(default_factory=list)  # (step, training loss) at each log line


class LossLog(logging.Filter):
    """Collects (step, loss) from lerobot's training log lines (``step:200 smpl:1K ... loss:1.234 ...``).

    A filter on the root logger, not a handler: lerobot's ``init_logging`` clears the root logger's handlers at the
    start of training but keeps its filters.  lerobot prints big step numbers rounded (``step:2K``), so a step
    that is not a plain integer is counted on from the previous one by ``log_freq`` (from ``start``, the step a
    resumed run continues from)."""

    _STEP = re.compile(r"\bstep:(\S+)")
    _LOSS = re.compile(r"\bloss:([-+0-9.eE]+|nan|inf)")

    def __init__(self, log_freq: int, start: int = 0) -> None:
        super().__init__()
        self.log_freq = int(log_freq)
        self.start = int(start)
        self.points: list[tuple[int, float]] = []

    def filter(self, record: logging.LogRecord) -> bool:
        try:
            self.feed(record.getMessage())
        except Exception:  # noqa: BLE001 - a log line we cannot read is not a training failure
            pass
        return True  # observe only: every record goes on to lerobot's handlers

    def feed(self, line: str) -> None:
        step, loss = self._STEP.search(line), self._LOSS.search(line)
        if not (step and loss):
            return
        token = step.group(1)
        if token.isdigit():
            n = int(token)
        else:
            n = (self.points[-1][0] if self.points else self.start) + self.log_freq
        self.points.append((n, float(loss.group(1))))

    def write(self, out_dir: Path, *, keep_earlier: bool = False) -> Path | None:
        """``loss.csv`` and a ``loss.png`` picture of the curve in ``out_dir``; the picture's path.

        ``keep_earlier`` (a resumed run) keeps the points an earlier run wrote before this run's first step, so
        the file and the picture show the whole run, not only its last leg."""
        if not self.points:
            return None
        out_dir.mkdir(parents=True, exist_ok=True)
        csv = out_dir / "loss.csv"
        if keep_earlier and csv.is_file():
            first = self.points[0][0]
            self.points = [p for p in _read_loss_csv(csv) if p[0] < first] + self.points
        tmp = csv.with_suffix(".csv.tmp")
        tmp.write_text("step,loss\n" + "".join(f"{n},{v:.6g}\n" for n, v in self.points))
        tmp.replace(csv)  # a crash while writing never loses the earlier run's curve
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.4, 3.2), dpi=110)
        steps, values = zip(*self.points, strict=True)
        ax.plot(steps, values, color="tab:blue", lw=1.3)
        ax.set_yscale("log")
        ax.set_xlabel("training step")
        ax.set_ylabel("loss (log scale)")
        ax.set_title("lerobot-train loss")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        path = out_dir / "loss.png"
        fig.savefig(path)
        plt.close(fig)
        return path


def _read_loss_csv(path: Path) -> list[tuple[int, float]]:
    """The (step, loss) rows of a ``loss.csv``; a row that does not parse (an edited file) is left out."""
    points = []
    for row in path.read_text().splitlines()[1:]:
        try:
            step, loss = row.split(",")
            points.append((int(step), float(loss)))
        except ValueError:
            continue
    return points


def checkpoint_step(output_dir: Path) -> int:
    """The training step of a run's last checkpoint (lerobot's ``training_step.json``); 0 when it has none."""
    f = Path(output_dir) / "checkpoints" / "last" / "training_state" / "training_step.json"
    try:
        return int(json.loads(f.read_text())["step"])
    except (OSError, ValueError, KeyError, TypeError):
        return 0


def train(settings: TrainSettings, *, echo: Any = print) -> TrainResult:
    """Run lerobot's training for ``settings``; returns where the final checkpoint is."""
    import time

    settings.check()
    from orca.learn.policy import quiet_lerobot, resolve_device

    quiet_lerobot()
    if settings.gpus > 1:
        _check_gpus(settings.gpus)
    device = "cuda" if settings.gpus > 1 else resolve_device(settings.device)
    if settings.output_dir is None:
        stamp = time.strftime("%Y-%m-%d/%H-%M-%S")
        settings.output_dir = Path("outputs/train") / f"{stamp}_{settings.policy_type}"
    args = settings.lerobot_args(device)
    cmd = command_line(settings, device)
    echo(f"running: {cmd}")
    started = time.perf_counter()
    losses = LossLog(settings.log_freq, start=settings.resume_step())
    if settings.gpus > 1:
        _run_launched(launch_argv(settings, device), losses)
    else:
        _train_in_process(args, losses)
    seconds = time.perf_counter() - started
    ckpt = settings.output_dir / "checkpoints" / "last" / "pretrained_model"
    if not (ckpt / "config.json").is_file():
        raise OrcaError(f"training ended without a checkpoint in {ckpt.parent}: see lerobot's log above")
    picture = losses.write(settings.output_dir, keep_earlier=settings.resume)
    if picture is not None:
        echo(f"loss curve: {picture}")
    echo(f"checkpoint: {ckpt}  (evaluate: orca eval task=cube policy.path={ckpt})")
    return TrainResult(settings.output_dir, ckpt, settings.steps, seconds, cmd, losses.points)


def _train_in_process(args: list[str], losses: LossLog) -> None:
    """lerobot's ``train()`` in this process, through its own argument parser."""
    from lerobot.scripts import lerobot_train
    from lerobot.utils.import_utils import register_third_party_plugins

    register_third_party_plugins()
    root_log = logging.getLogger()
    root_log.addFilter(losses)
    with _argv(args):
        try:
            lerobot_train.train()
        except SystemExit as e:  # lerobot's parser exits on a bad argument after printing why
            if e.code not in (0, None):
                raise OrcaError(
                    "lerobot rejected the training arguments (see its message above): fix the policy.* or training "
                    "keys it names"
                ) from None
        except FileNotFoundError as e:
            raise OrcaError(f"training could not find {e.filename or e}: check dataset.root / policy.path") from None
        finally:
            root_log.removeFilter(losses)


def _check_gpus(gpus: int) -> None:
    import torch

    have = torch.cuda.device_count() if torch.cuda.is_available() else 0
    if have < gpus:
        raise ConfigError(
            f"gpus={gpus} but this machine has {have} CUDA GPU(s): lower gpus, or take the command that "
            f"`orca train --dry-run gpus={gpus} ...` prints to a machine that has them"
        )


def _run_launched(argv: list[str], losses: LossLog) -> None:
    """Run the ``accelerate launch`` command, its output passed through and its loss lines collected."""
    import subprocess

    try:
        proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1)
    except FileNotFoundError as e:
        raise OrcaError(
            f"{e.filename}: not found; multi-GPU training needs accelerate and lerobot installed in this environment"
        ) from None
    assert proc.stdout is not None
    for line in proc.stdout:
        sys.stderr.write(line)
        losses.feed(line)
    if proc.wait() != 0:
        raise OrcaError(
            f"the multi-GPU training exited with status {proc.returncode}: see accelerate's and lerobot's messages above"
        )
