"""The Gymnasium env every orca simulation task shares: load the task's scene, 17 joint targets in, physics out.

Actions are joint position targets in radians, canonical order, within the range of motion (clamped into it by
MuJoCo's actuator ctrlrange, never rejected; NaN or inf raise).  One env step is ``frame_skip`` physics steps of 2 ms (100 Hz control by default).  Rendering is headless
(``rgb_array``, EGL on Linux, shadows and reflections off) from the task's cameras, or a passive viewer window
(``human``).  Subclasses add observations, reward and termination (:mod:`orca.sim.envs.cube`).

``tactile=True`` (off by default) adds the fingertip touch sensors (:mod:`orca.sim.sensors`) and appends their five
normal forces (N, thumb..pinky) to the end of the observation (``observation.tactile``); off, the model and the
observation are exactly the plain task's.
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from orca.errors import OrcaError
from orca.sim.tasks import TaskSpec, load_task


class OrcaSimEnv(gym.Env[np.ndarray, np.ndarray]):
    """Base env: the hand in a task scene.  Observation: hand qpos (17) + hand qvel (17)."""

    metadata: dict[str, Any] = {"render_modes": ["human", "rgb_array"], "render_fps": 30}  # render_fps: the task's
    #: the ``conf/task`` entry this class runs (overridable with ``task=``)
    default_task: ClassVar[str] = "hand"
    #: reset options this env understands (others raise)
    reset_keys: ClassVar[frozenset[str]] = frozenset({"hand_qpos", "hand_noise_rad"})

    def __init__(
        self,
        render_mode: str | None = None,
        *,
        task: str | TaskSpec | None = None,
        camera: str | None = None,
        width: int | None = None,
        height: int | None = None,
        frame_skip: int | None = None,
        max_episode_steps: int | None = None,
        tactile: bool = False,
        collision: str | None = None,
        randomize: bool | dict[str, Any] | None = None,
    ) -> None:
        super().__init__()
        from orca.sim._gl import ensure_gl_backend

        ensure_gl_backend()
        import mujoco

        from orca.core.hand_model import default_hand_model
        from orca.sim.physics import HandIndex, load_model
        from orca.sim.viewer import has_display

        self.task: TaskSpec = task if isinstance(task, TaskSpec) else load_task(task or self.default_task)
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise OrcaError(f"render_mode must be one of None, 'rgb_array', 'human', not {render_mode!r}")
        # `human` opens a window: where there is no display this instance offers rgb_array only (what Gymnasium's
        # env checker and vectorised envs read), and asking for `human` says why it cannot be
        modes = list(self.metadata["render_modes"]) if has_display() else ["rgb_array"]
        if render_mode == "human" and "human" not in modes:
            raise OrcaError(
                "render_mode='human' needs a display and none is set (DISPLAY/WAYLAND_DISPLAY): use "
                "render_mode='rgb_array' headless, or run from a desktop session"
            )
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_modes": modes, "render_fps": self.task.render_fps}
        self._mj = mujoco
        self._mj_step = mujoco.mj_step
        self.scene = self.task.scene or f"hand_{self.task.side}"
        #: the hand's collision set (None: the scene's default; the cube task's is the one its plan was tuned on)
        self.collision = collision if collision is not None else self.task.collision
        # physics; renders use the full scene (RenderMirror)
        self.tactile = bool(tactile)
        self.model = load_model(self.scene, visuals=False, collision=self.collision, tactile=self.tactile)
        self.data = mujoco.MjData(self.model)
        self.index = HandIndex.of(self.model)
        self.frame_skip = int(frame_skip or self.task.frame_skip)
        self.dt = self.model.opt.timestep * self.frame_skip
        self.max_episode_steps = max_episode_steps if max_episode_steps is not None else self.task.max_episode_steps
        self.camera = camera or self.task.cameras[0]
        self.width = int(width or self.task.camera_width)
        self.height = int(height or self.task.camera_height)
        self.hand_model = default_hand_model(self.task.side)
        self._lo = self.index.lower.astype(np.float32)
        self._hi = self.index.upper.astype(np.float32)
        self._lo64, self._hi64 = self.index.lower.copy(), self.index.upper.copy()
        self.action_space = spaces.Box(low=self._lo, high=self._hi, dtype=np.float32)
        self._mirror: Any = None
        self._renderers: dict[tuple[int, int], Any] = {}
        self._viewer: Any = None
        self._steps = 0
        self._badctrl = int(mujoco.mjtWarning.mjWARN_BADCTRL)
        self._badctrl_seen = 0
        self._hand_q = self.index.qpos if not self.index.contiguous else slice(0, len(self._lo))
        self._hand_v = self.index.qvel if not self.index.contiguous else slice(0, len(self._lo))
        self._hand_c = self.index.ctrl if not self.index.contiguous else slice(0, len(self._lo))
        self._touch: Any = None
        if self.tactile:
            from orca.sim.sensors import TouchIndex

            self._touch = TouchIndex(self.model)
        self._setup()
        self.randomize_spec = self._randomize_spec(randomize)
        self._randomizer: Any = None
        if self.randomize_spec.enabled:
            from orca.sim.randomize import Randomizer

            self._randomizer = Randomizer(
                self.randomize_spec, self.model, self.index.ctrl, self.index.qvel, self._randomized_object()
            )
        self._reset_state({})
        obs = self._observation()
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=obs.shape, dtype=np.float64)

    def _randomize_spec(self, randomize: bool | dict[str, Any] | None):
        from pydantic import ValidationError

        from orca.sim.tasks import RandomizeSpec

        spec = self.task.randomize
        if randomize is None:
            return spec
        if isinstance(randomize, bool):
            return spec.model_copy(update={"enabled": randomize})
        try:
            return RandomizeSpec.model_validate({**spec.model_dump(), "enabled": True, **dict(randomize)})
        except ValidationError as e:
            err = e.errors()[0]
            where = ".".join(str(p) for p in err["loc"])
            raise OrcaError(
                f"randomize{'.' + where if where else ''}: {err['msg']} (keys: {', '.join(RandomizeSpec.model_fields)})"
            ) from None

    @property
    def randomization(self) -> Any:
        """What the last reset drew (:class:`orca.sim.randomize.Draw`), None with randomisation off."""
        return None if self._randomizer is None else self._randomizer.draw

    def _randomized_object(self) -> int | None:
        """Body id of the task object whose mass and size are randomised (none in the hand envs)."""
        return None

    # --- what subclasses specialise ----------------------------------------------------------------------------
    def _setup(self) -> None:
        """Look up task objects in the model (called once, before the first reset)."""

    def _reset_state(self, options: dict[str, Any]) -> None:
        """Put the hand (and task objects) in their start state; ``self.data`` has just been reset."""
        q = self._hand_start(options)
        self.data.qpos[self._hand_q] = q
        self.data.ctrl[self._hand_c] = q
        self._mj.mj_forward(self.model, self.data)

    def _obs(self) -> np.ndarray:
        d = self.data
        return np.concatenate((d.qpos[self._hand_q], d.qvel[self._hand_v]))

    def _observation(self) -> np.ndarray:
        """The task's observation, plus the fingertip forces at its end when ``tactile`` is on."""
        obs = self._obs()
        return obs if self._touch is None else np.concatenate((obs, self._touch.normal(self.data)))

    def tactile_forces(self) -> np.ndarray:
        """(5,) fingertip normal forces (N, thumb..pinky); needs ``tactile=True``."""
        if self._touch is None:
            raise OrcaError("this env has no touch sensors: make it with tactile=True")
        return self._touch.normal(self.data)

    def _reward_done(self) -> tuple[float, bool, dict[str, Any]]:
        """(reward, terminated, info) after a step."""
        return 0.0, False, {}

    # --- shared pieces -----------------------------------------------------------------------------------------
    def nominal_hand_pose(self) -> np.ndarray:
        """The hand pose a reset starts from (17, rad): the hand model's neutral."""
        return np.asarray(self.hand_model.neutral, dtype=np.float64).copy()

    def _hand_start(self, options: dict[str, Any]) -> np.ndarray:
        if options.get("hand_qpos") is not None:
            q: np.ndarray = np.asarray(options["hand_qpos"], dtype=np.float64).reshape(-1)
            if q.shape != self._lo.shape or not np.all(np.isfinite(q)):
                raise OrcaError(
                    f"reset option hand_qpos needs {len(self._lo)} finite joint angles (rad, canonical order)"
                )
        else:
            q = self.nominal_hand_pose()
        noise = float(options.get("hand_noise_rad", self._default_hand_noise()))
        if noise > 0:
            q = q + self.np_random.normal(0.0, noise, size=q.shape)
        return np.clip(q, self._lo64, self._hi64)

    def _default_hand_noise(self) -> float:
        return 0.0

    def _check_options(self, options: dict[str, Any] | None) -> dict[str, Any]:
        opts = dict(options or {})
        bad = sorted(set(opts) - self.reset_keys)
        if bad:
            raise OrcaError(
                f"unknown reset option {', '.join(map(repr, bad))} for {type(self).__name__}: "
                f"valid options are {', '.join(sorted(self.reset_keys))}"
            )
        return opts

    # --- the Gymnasium API -------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        opts = self._check_options(options)
        self._mj.mj_resetData(self.model, self.data)
        self._badctrl_seen = 0
        r = self._randomizer
        if r is not None:  # drawn before the state, so the object's size and the servos are this episode's
            r.apply(r.sample(self.np_random, list(self.task.cameras)))
        self._reset_state(opts)
        if r is not None:
            r.reset_latency(self.data.ctrl[self._hand_c])
            if self._mirror is not None:
                r.apply_render(self._mirror.model, self._object_name())
        self._steps = 0
        if self.render_mode == "human":
            self.render()
        return self._observation(), {}

    def step(self, action):
        d = self.data
        a = np.asarray(action, dtype=np.float64)
        if a.shape != self._lo.shape:
            raise OrcaError(
                f"the action must be {len(self._lo)} joint targets (rad, canonical order), got shape {a.shape}"
            )
        # rejected before anything is stepped (the state is untouched): a NaN would otherwise reach the servos
        if not np.isfinite(a.sum()):
            raise OrcaError(
                f"the action holds NaN or inf ({a.tolist()}): give {len(self._lo)} finite joint targets "
                "(rad); nothing was stepped"
            )
        if self._randomizer is not None:
            a = self._randomizer.delay(a)
        # MuJoCo clamps each target into its actuator's ctrlrange (the ROM) inside the step, exactly like a clip
        d.ctrl[self._hand_c] = a
        self._mj_step(self.model, d, self.frame_skip)
        self._steps += 1
        reward, terminated, info = self._reward_done()
        truncated = self.max_episode_steps is not None and self._steps >= self.max_episode_steps and not terminated
        if self.render_mode == "human":
            self.render()
        return self._observation(), reward, terminated, truncated, info

    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() was called without a render_mode: pass render_mode='rgb_array' or 'human'")
            return None
        if self.render_mode == "human":
            self._sync_viewer()
            return None
        return self.render_camera(self.camera)

    @property
    def render_model(self) -> Any:
        """The full scene (with its visual geoms) that images are drawn from."""
        return self._render_mirror().model

    def _render_mirror(self):
        if self._mirror is None:
            from orca.sim.physics import RenderMirror

            self._mirror = RenderMirror(self.scene, self.collision)
            if self._randomizer is not None:
                self._randomizer.apply_render(self._mirror.model, self._object_name())
        return self._mirror

    def _object_name(self) -> str | None:
        b = self._randomized_object()
        return None if b is None else self.model.body(b).name

    def _renderer_for(self, width: int, height: int):
        from orca.sim.render import CameraRenderer

        key = (int(width), int(height))
        if key not in self._renderers:
            self._renderers[key] = CameraRenderer(self._render_mirror().model, *key)
        return self._renderers[key]

    def render_camera(self, camera: str, width: int | None = None, height: int | None = None) -> np.ndarray:
        """One camera's RGB image (H, W, 3 uint8), headless, whatever the render mode."""
        r = self._renderer_for(width or self.width, height or self.height)
        return r.render(self._mirror.sync(self.data), camera)

    def render_cameras(
        self, cameras: tuple[str, ...] | list[str] | None = None, width: int | None = None, height: int | None = None
    ) -> dict[str, np.ndarray]:
        """Images of several cameras (default: the task's ``cameras``) at the same size."""
        r = self._renderer_for(width or self.width, height or self.height)
        return r.render_many(self._mirror.sync(self.data), tuple(cameras or self.task.cameras))

    def _sync_viewer(self) -> None:
        mirror = self._render_mirror()
        if self._viewer is None:
            from orca.sim.viewer import open_passive_viewer

            self._viewer = open_passive_viewer(mirror.model, mirror.data)
        mirror.sync(self.data)
        self._viewer.sync()

    def close(self) -> None:
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None

    # --- conveniences --------------------------------------------------------------------------------------------
    @property
    def hand_qpos(self) -> np.ndarray:
        return self.data.qpos[self._hand_q].copy()

    @property
    def elapsed_steps(self) -> int:
        return self._steps
