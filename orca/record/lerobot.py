"""Recorder ``lerobot``: episodes of (observation, action, camera video, task text) into a LeRobotDataset v3.

Everything on disk is written by lerobot's own API (``LeRobotDataset.create`` / ``resume`` / ``add_frame`` /
``save_episode`` / ``finalize``), so the result trains unchanged with ``lerobot-train`` and opens in lerobot's
dataset tools.  What this module adds is what a recording session needs around it:

* **one observation contract** (:mod:`orca.learn.contract`): 17 canonical joints in radians, one video per
  camera at the declared size, the task text; the same contract feeds policies at rollout;
* **frames at the task's fps**: the recorder samples the pipeline's ticks on a fixed 1/fps grid and counts any
  slot it had to skip (``late_frames``), so stored timestamps and real time agree;
* **episodes**: count and duration from options, start / save / discard-and-redo / stop from the keyboard
  (:mod:`orca.record.episodes`), an optional end on task success, environment resets between episodes;
* **nothing lost**: the dataset folder is a symlink to a complete version; each episode is recorded and saved
  into the next version and committed by swapping the link (:mod:`orca.record.versions`), so at every instant,
  kills included, the folder loads with every finished episode (in LeRobot, ``lerobot-train``, orca); the next
  run removes what an interrupted episode or save left and appends (resume);
* **raw streams**: an MCAP of every stream of the session beside the dataset (the ``mcap`` recorder).
"""

from __future__ import annotations

import enum
import logging
import math
import shutil
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, Literal

from pydantic import Field

from orca.core.types import Image, Observation
from orca.errors import ConfigError, OrcaError
from orca.pipeline.component import ComponentConfig, Recorder, RunContext
from orca.pipeline.registry import register

log = logging.getLogger(__name__)


class LeRobotRecorderConfig(ComponentConfig):
    repo_id: str | None = Field(
        None, description="dataset id '<user>/<name>'; None = 'local/orca-<task name>' (local unless pushed)"
    )
    root: str | None = Field(None, description="dataset folder; None = <pipeline.output_dir>/datasets/<name>")
    fps: int | None = Field(None, gt=0, description="frames per second; None = the task's fps (30)")
    cameras: list[str] | None = Field(None, description="cameras to store; None = every camera of the task")
    task_text: str | None = Field(None, description="task text stored with every frame; None = task.text")
    tactile: bool | None = Field(
        None, description="store fingertip forces as observation.tactile (15 N values); None = the task's 'tactile'"
    )
    num_episodes: int = Field(10, ge=1, description="stop after this many saved episodes")
    episode_time_s: float = Field(30.0, gt=0, description="longest episode (s); saved when reached")
    reset_time_s: float = Field(0.0, ge=0, description="pause between episodes (s) while the scene resets")
    start: Literal["auto", "key"] = Field("auto", description="'key': wait for space/enter before each episode")
    end_on_success: bool = Field(True, description="save the episode once the task reports success")
    success_hold_s: float = Field(0.5, ge=0, description="keep recording this long after success (s)")
    success_key: str = Field("success", description="Observation.extras key that is 1 on task success")
    discard_failures: bool = Field(False, description="discard and redo episodes that end without success")
    keyboard: bool = Field(True, description="listen for episode keys when stdin is a terminal")
    resume: bool = Field(True, description="append to an existing dataset at root; False = refuse to")
    video: bool = Field(True, description="store cameras as video (False: PNG images in parquet)")
    vcodec: str = Field("libsvtav1", description="video codec (libsvtav1, h264); hevc does not decode back")
    crf: int | None = Field(None, ge=0, le=63, description="video quality (lower = better); None = lerobot's")
    image_writer_threads: int = Field(4, ge=0, description="threads writing frames while recording")
    streaming_encoding: bool = Field(False, description="encode video while recording instead of at save")
    raw_mcap: bool = Field(True, description="also write every raw stream to an MCAP beside the dataset")
    min_free_mb: float = Field(100.0, ge=0, description="refuse to start an episode with less free disk (MB)")
    push_to_hub: bool = Field(False, description="upload the dataset to the Hugging Face Hub at the end")
    private: bool = Field(False, description="create the Hub repository as private")


class Phase(str, enum.Enum):
    WAITING = "waiting"  # for the start key
    RESETTING = "resetting"  # the scene resets; nothing recorded
    RECORDING = "recording"
    DONE = "done"


#: ``on_reset(seed, t)``: put the scene in a new initial state for the next episode
ResetHook = Callable[[int, float], None]


@register("recorder", "lerobot")
class LeRobotRecorder(Recorder):
    """Records episodes into a LeRobotDataset v3 (see the module docstring)."""

    Config = LeRobotRecorderConfig
    config: LeRobotRecorderConfig

    def __init__(self, config: LeRobotRecorderConfig, context: RunContext) -> None:
        super().__init__(config, context)
        from orca.record.episodes import EpisodeControl
        from orca.schema.contract import ObservationContract

        self.contract = ObservationContract.from_task(
            context.task, fps=config.fps, cameras=config.cameras, text=config.task_text, tactile=config.tactile
        )
        name = str(context.task.get("name") or "demo")
        self.repo_id = config.repo_id or f"local/orca-{name}"
        if self.repo_id.count("/") != 1 or not all(self.repo_id.split("/")):
            raise ConfigError(f"recorder.repo_id must look like '<user>/<name>', got {self.repo_id!r}")
        self.root = Path(config.root) if config.root else context.output_dir / "datasets" / self.repo_id.split("/")[1]
        self.control = EpisodeControl()
        #: called between episodes with (seed, time); the record command wires the sink's and sources' resets
        self.on_reset: ResetHook | None = None
        #: called once when the session is over (the record command stops the pipeline)
        self.on_done: Callable[[str], None] | None = None
        #: ``obs -> bool``: the task's success (default: ``Observation.extras[success_key]``)
        self.success_fn: Callable[[Observation], bool] = lambda obs: _success(obs, self.config.success_key)
        #: called with each one-line progress message (episode saved, discarded, ...)
        self.on_message: Callable[[str], None] = lambda msg: log.info(msg)
        #: called about once per recorded second (a progress display; works in deterministic runs too)
        self.on_progress: Callable[[], None] | None = None
        self.phase = Phase.RESETTING
        self.done_reason = ""
        self._ds: Any = None
        self._versions: Any = None
        self._work: Path | None = None  # the uncommitted version the writer records into
        self._keyboard: Any = None
        self._raw: Recorder | None = None
        self._bundle_t: float | None = None
        self._bundle_obs: Observation | None = None
        self._images: dict[str, Image] = {}
        self._bundle_images: dict[str, Image] = {}
        self._prev: tuple[Observation, dict[str, Image]] | None = None
        self._last_slot = 0
        self._episode_start_t = 0.0
        self._phase_t = 0.0
        self._bundles_in_phase = 0
        self._success_t: float | None = None
        self._frames = 0  # frames of the current episode
        self.episodes_saved = 0  # this session
        self.episodes_discarded = 0
        self.frames_saved = 0
        self.late_frames = 0
        self.episodes_before = 0  # already in the dataset when the session began
        self.save_s: list[float] = []
        self._pending_reset = False
        self._ticks = 0
        self._created = False  # this session created the dataset folder

    # --- lifecycle -----------------------------------------------------------------------------------------
    def start(self) -> None:
        from orca.record.children import die_with_parent

        die_with_parent()  # LeRobot's per-camera encoder processes must not outlive a killed recorder
        from orca.verbosity import quiet_native_logs

        quiet_native_logs()  # SVT-AV1 prints ~20 info lines per encoded video otherwise (orca -v shows them)
        if self.config.push_to_hub and self.repo_id.startswith("local/"):
            raise ConfigError("recorder.push_to_hub needs a Hub repo id: set recorder.repo_id=<your-hf-user>/<name>")
        fps = self.contract.fps
        ratio = self.ctx.rate_hz / fps
        if ratio < 1 - 1e-9 or abs(ratio - round(ratio)) > 1e-6:
            raise ConfigError(
                f"pipeline.rate_hz={self.ctx.rate_hz:g} is not a whole multiple of the dataset fps {fps}: frames "
                f"would be unevenly spaced; set pipeline.rate_hz={fps} (or {2 * fps}, {3 * fps})"
            )
        self._open_dataset()
        if self.config.raw_mcap:
            self._raw = self._open_raw()
            if self._raw is not None:
                self._raw.start()
        if self.config.keyboard:
            from orca.record.episodes import KEY_HELP, KeyboardEvents

            self._keyboard = KeyboardEvents(self.control)
            if self._keyboard.start():
                self.on_message(f"keys: {KEY_HELP}")
        self._enter(Phase.RESETTING, self.ctx.now())
        self._pending_reset = True  # the first tick resets the scene for this episode's seed (sinks start later)
        self.on_message(
            f"recording into {self.root} ({self.repo_id}): {self.episodes_before} episode(s) already there, "
            f"{self.config.num_episodes} to record at {fps} fps, cameras "
            f"{', '.join(self.contract.camera_names) or 'none'}"
        )

    def _open_dataset(self) -> None:
        from orca.record.journal import recover as recover_journal
        from orca.record.versions import DatasetVersions

        self._versions = versions = DatasetVersions(self.root)
        undone = versions.recover()  # an episode or save a kill interrupted: its unfinished version goes
        if versions.is_dataset():
            if not self.config.resume:
                raise ConfigError(
                    f"a dataset already exists at {self.root}: pass recorder.resume=true to append to it, or choose "
                    "another recorder.repo_id / recorder.root"
                )
            if versions.current() is None:  # written before versions (or a link of the user's): adopt it
                if not self.root.is_symlink() and recover_journal(self.root):  # an older orca's interrupted save
                    undone = True
                versions.adopt()
            if undone:
                self.on_message(f"rolled back an unfinished episode left in {self.root} by an interrupted run")
            self._ds = self._resume()
            self._check_existing(self._ds.meta)
        else:
            if self.root.is_symlink() or (
                self.root.exists() and any(p for p in self.root.iterdir() if p.name != "images")
            ):
                raise ConfigError(
                    f"{self.root} exists and is not a LeRobot dataset: choose another recorder.root or empty it"
                )
            if self.root.exists():
                shutil.rmtree(self.root)
            self._ds = self._create()
            self._created = True
        self.episodes_before = int(self._ds.meta.total_episodes)

    def _writer_kwargs(self) -> dict[str, Any]:
        from lerobot.configs.video import RGBEncoderConfig

        enc: dict[str, Any] = {"vcodec": self.config.vcodec}
        if self.config.crf is not None:
            enc["crf"] = self.config.crf
        try:
            rgb = RGBEncoderConfig(**enc)
        except Exception as e:  # noqa: BLE001 - lerobot validates codec names
            raise ConfigError(f"recorder.vcodec={self.config.vcodec!r}: {e}") from None
        return {
            "video_backend": "pyav",
            "rgb_encoder": rgb,
            "image_writer_threads": self.config.image_writer_threads,
            "streaming_encoding": self.config.streaming_encoding,
        }

    def _create(self) -> Any:
        from lerobot.datasets.lerobot_dataset import LeRobotDataset

        self.root.parent.mkdir(parents=True, exist_ok=True)
        self._work = self._versions.next()  # the dataset appears at root when its first episode is committed
        return LeRobotDataset.create(
            repo_id=self.repo_id,
            fps=self.contract.fps,
            features=self.contract.features(video=self.config.video),
            root=self._work,
            robot_type=self.contract.robot_type,
            use_videos=self.config.video,
            **self._writer_kwargs(),
        )

    def _resume(self) -> Any:
        from lerobot.datasets.lerobot_dataset import LeRobotDataset

        self._work = self._versions.next()  # a clone of the committed version: the episode is recorded into it
        return LeRobotDataset.resume(repo_id=self.repo_id, root=self._work, **self._writer_kwargs())

    def _check_existing(self, meta: Any) -> None:
        """An existing dataset must have been recorded with the same contract (fps, joints, cameras)."""
        if int(meta.fps) != self.contract.fps:
            raise ConfigError(
                f"the dataset at {self.root} is {meta.fps} fps but this session records at {self.contract.fps}: "
                "record into another recorder.repo_id, or set recorder.fps to match"
            )
        want = self.contract.features(video=self.config.video)
        for key, ft in want.items():
            if key not in meta.features:
                raise ConfigError(
                    f"the dataset at {self.root} has no '{key}' but this session records it: record into another "
                    "recorder.repo_id, or select the dataset's cameras with recorder.cameras"
                )
            old = meta.features[key]
            if (
                tuple(old["shape"]) != tuple(ft["shape"])
                or old["dtype"] != ft["dtype"]
                or (key in ("observation.state", "action") and list(old.get("names") or []) != ft["names"])
            ):
                raise ConfigError(
                    f"the dataset at {self.root} stores '{key}' as {old['dtype']} {tuple(old['shape'])} but this "
                    f"session gives {ft['dtype']} {tuple(ft['shape'])}: record into another recorder.repo_id"
                )
        extra = [k for k in meta.features if k.startswith("observation.") and k not in want]
        if extra:
            raise ConfigError(
                f"the dataset at {self.root} also stores {', '.join(extra)}, which this session does not provide: "
                "enable those cameras, or record into another recorder.repo_id"
            )

    def _open_raw(self) -> Recorder | None:
        """The ``mcap`` recorder, writing this session's raw streams beside the dataset."""
        from orca.pipeline import registry

        try:
            cls = registry.get("recorder", "mcap")
        except registry.UnknownComponentError:
            self.on_message(
                "raw MCAP not written: no 'mcap' recorder is installed (recorder.raw_mcap=false hides this)"
            )
            return None
        stamp = time.strftime("%Y%m%d-%H%M%S")
        path = self.root.parent / f"{self.root.name}.raw" / f"session-{stamp}-ep{self.episodes_before:04d}.mcap"
        path.parent.mkdir(parents=True, exist_ok=True)
        fields = getattr(cls.Config, "model_fields", {})
        key = next((k for k in ("path", "file", "output") if k in fields), None)
        params = {key: str(path)} if key else {}
        raw = cls(cls.Config.model_validate(params), self.ctx)
        raw.node_name = f"{self.node_name}.raw"
        self.raw_path = path
        return raw  # type: ignore[return-value]  # registry kind 'recorder' holds Recorder classes

    def stop(self) -> None:
        try:
            self._flush_bundle()
        except Exception as e:  # noqa: BLE001 - the run already failed on this frame; finish cleaning up
            log.debug("last frame dropped at stop: %s", e)
        try:
            if self._ds is not None and self.phase is Phase.RECORDING and self._frames:
                self._discard("stopped mid-episode")
            if self._ds is not None:
                if self._ds.has_pending_frames():
                    self._ds.clear_episode_buffer()
                self._ds.finalize()
                self._ds = None
        finally:
            if self._versions is not None:
                self._versions.discard(self._work)  # the unsaved episode's version (the committed one stays)
                self._work = None
            if self._keyboard is not None:
                self._keyboard.stop()
            if self._raw is not None:
                self._raw.stop()
        total = self.episodes_before + self.episodes_saved
        if total == 0:
            self.on_message(f"no episode was saved; nothing written to {self.root}")
            return
        if self.late_frames:
            self.on_message(
                f"warning: the loop fell behind {self.contract.fps} fps; {self.late_frames} frame slot(s) were filled "
                "by repeating the previous frame (lower the camera size or the pipeline load)"
            )
        self.on_message(
            f"dataset {self.root}: {total} episode(s) ({self.episodes_saved} new, {self.episodes_discarded} "
            f"discarded); train it with: orca train dataset.root={self.root}"
        )
        if self.config.push_to_hub and self.episodes_saved:
            self._push()

    def _push(self) -> None:
        from lerobot.datasets.lerobot_dataset import LeRobotDataset

        try:
            LeRobotDataset(self.repo_id, root=self.root, video_backend="pyav").push_to_hub(private=self.config.private)
        except Exception as e:  # noqa: BLE001 - network/auth problems become one line; the local copy is intact
            raise OrcaError(
                f"pushing {self.repo_id} to the Hub failed ({type(e).__name__}: {e}); the dataset is safe in "
                f"{self.root}: log in with `hf auth login` and push again"
            ) from None
        self.on_message(f"pushed {self.repo_id} to the Hugging Face Hub")

    def finished(self) -> bool:
        return self.phase is Phase.DONE

    def stats(self) -> dict[str, float]:
        return {
            "episodes": float(self.episodes_saved),
            "discarded": float(self.episodes_discarded),
            "frames": float(self.frames_saved),
            "late_frames": float(self.late_frames),
        }

    def status(self) -> str:
        """One line for a progress display."""
        n = self.episodes_saved + 1
        total = self.config.num_episodes
        if self.phase is Phase.RECORDING:
            el = max(0.0, self._bundle_t - self._episode_start_t) if self._bundle_t is not None else 0.0
            return (
                f"episode {min(n, total)}/{total} recording {el:5.1f}/{self.config.episode_time_s:g} s "
                f"{self._frames} frames"
            )
        if self.phase is Phase.WAITING:
            return f"episode {n}/{total}: press space to start"
        if self.phase is Phase.DONE:
            return f"done: {self.episodes_saved} episode(s) saved"
        return f"episode {n}/{total}: resetting"

    # --- the tap -------------------------------------------------------------------------------------------
    def record(self, stream: str, value: Any, t: float) -> None:
        if self._raw is not None:
            self._raw.record(stream, value, t)
        if self._bundle_t is not None and t > self._bundle_t + 1e-9:
            self._flush_bundle()
        if self._bundle_t is None:
            self._bundle_t = t
        if isinstance(value, Observation):
            self._bundle_obs = value
        elif isinstance(value, Image):
            self._bundle_images[value.camera] = value

    def _flush_bundle(self) -> None:
        """Everything written in one tick has been seen: act on that tick."""
        if self._bundle_t is None:
            return
        t, obs = self._bundle_t, self._bundle_obs
        self._images.update(self._bundle_images)
        self._bundle_t, self._bundle_obs, self._bundle_images = None, None, {}
        if obs is not None and self.phase is not Phase.DONE:
            self._on_tick(obs, dict(self._images), t)

    def _on_tick(self, obs: Observation, images: dict[str, Image], t: float) -> None:
        from orca.record.episodes import Event

        events = self.control.poll()
        if Event.STOP in events:
            if self.phase is Phase.RECORDING and self._frames:
                self._discard("stopped")
            self._finish("stop requested")
            return
        if self._pending_reset:
            self._pending_reset = False
            self._reset_scene(t, redo=False)
            return
        self._bundles_in_phase += 1
        self._ticks += 1
        if self.on_progress is not None and self._ticks % self.contract.fps == 0:
            self.on_progress()
        if self.phase is Phase.WAITING:
            if Event.START in events:
                self._enter(Phase.RESETTING, t)
            return
        if self.phase is Phase.RESETTING:
            # at least two ticks after a reset, so the first frame pairs two post-reset observations
            if t - self._phase_t >= self.config.reset_time_s - 1e-9 and self._bundles_in_phase >= 2:
                self._begin_episode(t)
                self._prev = (obs, images)
            return
        # recording
        if Event.DISCARD in events:
            self._discard("discarded by key")
            self._reset_scene(t, redo=True)
            return
        # the tick's frame slot on the episode's 1/fps grid, to the nearest slot: scheduling jitter (anything under
        # half a frame period) neither skips nor repeats a frame; ticks faster than the fps share a slot
        slot = int(math.floor((t - self._episode_start_t) * self.contract.fps + 0.5))
        slot = min(slot, int(round(self.config.episode_time_s * self.contract.fps)))  # a late last tick: no extra
        if slot > self._last_slot:
            # a loop that fell behind skipped frame slots: repeat the newest frame into them, so the stored
            # timeline (frame_index / fps) stays real time; counted as late_frames and reported
            behind = slot - self._last_slot - 1
            self.late_frames += behind
            for _ in range(behind + 1):
                self._add_frame(obs, t)
            self._last_slot = slot
        self._prev = (obs, images)
        if self.config.end_on_success and self._success_t is None and self.success_fn(obs):
            self._success_t = t
        elapsed = self._last_slot / self.contract.fps  # on the frame grid: an episode of T s holds T x fps frames
        done_success = self._success_t is not None and t - self._success_t >= self.config.success_hold_s - 1e-9
        if Event.SAVE in events or done_success:
            self._save(t, "success" if done_success else "key")
        elif elapsed >= self.config.episode_time_s - 1e-9:
            if self.config.discard_failures and self._success_t is None:
                self._discard(f"ended after {self.config.episode_time_s:g} s without success")
                self._reset_scene(t, redo=True)
            else:
                self._save(t, "time limit")

    def _add_frame(self, obs: Observation, t: float) -> None:
        if self._prev is None:
            return
        prev_obs, prev_images = self._prev
        frame = self.contract.frame(prev_obs, obs.action, prev_images)
        self._ds.add_frame(frame)
        self._frames += 1

    # --- episodes ------------------------------------------------------------------------------------------
    def _enter(self, phase: Phase, t: float) -> None:
        self.phase = phase
        self._phase_t = t
        self._bundles_in_phase = 0

    def _begin_episode(self, t: float) -> None:
        free_mb = shutil.disk_usage(self._work if self._work is not None else self.root.parent).free / 1e6
        if free_mb < self.config.min_free_mb:
            raise OrcaError(
                f"only {free_mb:.0f} MB free on the disk of {self.root} (recorder.min_free_mb="
                f"{self.config.min_free_mb:g}): free some space; the {self.episodes_before + self.episodes_saved} "
                "saved episode(s) are intact"
            )
        self._enter(Phase.RECORDING, t)
        self._episode_start_t = t
        self._last_slot = 0  # this tick is slot 0; the first frame pairs it with the next tick's (slot 1)
        self._frames = 0
        self._success_t = None
        self._prev = None

    def _discard(self, why: str) -> None:
        if self._ds.has_pending_frames():
            self._ds.clear_episode_buffer()
        self.episodes_discarded += 1
        self.on_message(f"episode {self.episodes_before + self.episodes_saved} {why}: {self._frames} frames discarded")
        self._frames = 0

    def _save(self, t: float, why: str) -> None:
        index = self.episodes_before + self.episodes_saved
        if self._frames < 2:
            self._discard("too short to keep")
            self._reset_scene(t, redo=True)
            return
        started = time.perf_counter()
        try:
            self._ds.save_episode()
            self._ds.finalize()
            self._versions.commit(self._work)  # the commit point: root now links the version with this episode
            self._work = None
        except OSError as e:
            self._abort_save()
            raise OrcaError(
                f"saving episode {index} into {self.root} failed ({e.strerror or e}): "
                f"{'free disk space' if e.errno in (28, 27, 122) else 'check the disk'}; the episode was rolled back "
                f"and the {index} saved episode(s) before it are intact"
            ) from None
        except BaseException:
            self._abort_save()
            raise
        self.save_s.append(time.perf_counter() - started)
        self.episodes_saved += 1
        self.frames_saved += self._frames
        self.on_message(
            f"episode {index} saved ({self._frames} frames, {self._frames / self.contract.fps:.1f} s, ended by {why}; "
            f"{self.save_s[-1]:.1f} s to encode and commit)"
        )
        self._frames = 0
        if self.episodes_saved >= self.config.num_episodes:
            self._ds = None
            self._finish(f"{self.episodes_saved} episode(s) recorded")
            return
        try:
            self._ds = self._resume()
        except OSError as e:  # the next episode's version could not be made (a full disk): this one is safe
            self._versions.discard(self._work)
            self._work = None
            self.phase = Phase.DONE
            raise OrcaError(
                f"preparing episode {index + 1} in {self.root} failed ({e.strerror or e}): free disk space; the "
                f"{index + 1} saved episode(s) are intact"
            ) from None
        self._reset_scene(t, redo=False)

    def _abort_save(self) -> None:
        """Drop the failed save's version: root still links the last committed episode."""
        ds, self._ds = self._ds, None
        try:
            if ds is not None and ds.writer is not None:
                ds.writer.cancel_pending_videos()
                ds.writer.close_writer()
                ds.meta._close_writer()
        except Exception:  # noqa: BLE001 - we are already failing; dropping the version below is what matters
            pass
        self._versions.discard(self._work)
        self._work = None
        self.phase = Phase.DONE

    def _reset_scene(self, t: float, *, redo: bool) -> None:
        seed = self.episode_seed(redo=redo)
        if self.on_reset is not None:
            # ``now``: the tick being tapped (this bundle is one tick old), so a source can drop older observations
            self.on_reset(seed, max(t, self.ctx.now()))
        self._prev = None
        self._enter(Phase.WAITING if self.config.start == "key" else Phase.RESETTING, t)

    def episode_seed(self, *, redo: bool = False) -> int:
        """The reset seed of the next episode: run seed + episode index (+ a redo offset, so a failed start is not
        repeated exactly); a resumed dataset continues the sequence instead of repeating its first scenes."""
        base = int(self.ctx.seed) + self.episodes_before + self.episodes_saved
        return base + (100_003 * self.episodes_discarded if redo else 0)

    def _finish(self, reason: str) -> None:
        self.phase = Phase.DONE
        self.done_reason = reason
        if self.on_done is not None:
            self.on_done(reason)


def _success(obs: Observation, key: str) -> bool:
    v = obs.extras.get(key)
    return v is not None and float(v.reshape(-1)[0]) > 0.5
