"""What an episode of a task is, for recording and evaluation: how it starts (a seeded reset) and when it succeeded.

Both come from the task's own definition, never from a second copy of it:

* **reset**: a sink that can start episodes itself (``reset_episode(seed)``) does; for the ``sim`` sink the task's
  Gymnasium env (``conf/task/<name>.yaml`` ``entry_point``) draws the initial state with its seeded reset
  distribution (hand cradle pose + noise, cube position jitter, random yaw, red face down, settling), and that
  state is copied into the sink's simulation, whose clock keeps running;
* **success**: ``Observation.extras['success']`` when the sink reports it, else the task's criterion computed from
  the published object pose (cube task: the red face within ``success_angle_deg`` of world up, and not dropped).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from orca.core.types import Observation, OrcaJointPositions
from orca.errors import OrcaError
from orca.pipeline.component import Component

ResetFn = Callable[[int, float], None]


def task_metrics(obs: Observation, task: Mapping[str, Any]) -> dict[str, float]:
    """Task metrics of one observation: ``success`` (0/1) always; cube: ``alignment``, ``angle_deg``, ``height``."""
    ex = obs.extras
    out: dict[str, float] = {}
    pose = ex.get("cube_pose")
    if pose is not None and np.asarray(pose).size >= 7:
        p = np.asarray(pose, dtype=np.float64).reshape(-1)
        _w, x, y, _z = p[3:7] / np.linalg.norm(p[3:7])
        alignment = 1.0 - 2.0 * (x * x + y * y)  # world z of the cube's local +z (the red face's normal)
        height = float(p[2])
        cos_ok = math.cos(math.radians(float(task.get("success_angle_deg", 15.0))))
        dropped = height < float(task.get("drop_height_m", 0.12))
        out.update(
            alignment=alignment,
            angle_deg=math.degrees(math.acos(max(-1.0, min(1.0, alignment)))),
            height=height,
            dropped=float(dropped),
            success=float(alignment >= cos_ok and not dropped),
        )
    if "success" in ex:
        out["success"] = float(np.asarray(ex["success"]).reshape(-1)[0] > 0.5)
    out.setdefault("success", 0.0)
    return out


def success_fn(task: Mapping[str, Any]) -> Callable[[Observation], bool]:
    """``obs -> bool``: the task's success criterion (see :func:`task_metrics`)."""
    task = dict(task or {})
    return lambda obs: task_metrics(obs, task)["success"] > 0.5


class SimTaskEpisodes:
    """Seeded resets of a started ``sim`` sink from its task's Gymnasium env (see the module docstring)."""

    def __init__(self, sink: Component) -> None:
        task = dict(sink.ctx.task or {})
        entry = str(task.get("entry_point") or "")
        if not entry.startswith("orca.sim.") or ":" not in entry:
            raise OrcaError(
                f"task={task.get('name') or 'none'} defines no simulation env to reset episodes from: run with a sim "
                "task (task=cube)"
            )
        import importlib

        from orca.sim.tasks import parse_task

        spec = parse_task(task, f"task={task.get('name')}")
        module, _, cls_name = entry.partition(":")
        env_cls = getattr(importlib.import_module(module), cls_name)
        self.env = env_cls(task=spec)
        self.sink = sink
        hand = sink.hand  # type: ignore[attr-defined]
        if hand.mj_model.nq != self.env.model.nq or hand.mj_model.nu != self.env.model.nu:
            raise OrcaError(
                f"the sink simulates scene '{hand.scene}' but task={spec.name} resets scene '{spec.scene}': leave "
                "sink.scene unset so the sink loads the task's scene"
            )
        self.resets = 0

    def reset_episode(self, seed: int, t: float = 0.0) -> None:
        import mujoco

        self.env.reset(seed=int(seed))
        src = self.env.data
        hand = self.sink.hand  # type: ignore[attr-defined]
        dst = hand.mj_data
        clock = float(dst.time)  # the sink maps pipeline time to sim time: keep its clock running
        dst.qpos[:] = src.qpos
        dst.qvel[:] = src.qvel
        dst.ctrl[:] = src.ctrl
        dst.qacc_warmstart[:] = src.qacc_warmstart
        if dst.act.size:
            dst.act[:] = src.act
        mujoco.mj_forward(hand.mj_model, dst)
        dst.time = clock
        start = hand.get_joint_targets()
        start_pose = OrcaJointPositions.from_array(start, model=self.sink.ctx.hand, rom="clamp")
        self.sink.last_command = start_pose  # type: ignore[attr-defined]
        if getattr(getattr(self.sink, "config", None), "episode_clock", False):
            self.sink.restart_clock()  # type: ignore[attr-defined]
        self.resets += 1

    def close(self) -> None:
        close = getattr(self.env, "close", None)
        if callable(close):
            close()


def episode_resetter(sink: Component) -> ResetFn:
    """``(seed, t) -> None`` starting a new episode on ``sink``; a clear error when the sink cannot."""
    fn = getattr(sink, "reset_episode", None)
    if callable(fn):
        from orca.learn.rollout import reset_component

        def reset(seed: int, t: float) -> None:
            reset_component(sink, seed, t)

        return reset
    if sink.name == "sim":
        holder: dict[str, SimTaskEpisodes] = {}

        def reset(seed: int, t: float) -> None:
            if "episodes" not in holder:  # the sink's simulation exists once it started
                holder["episodes"] = SimTaskEpisodes(sink)
            holder["episodes"].reset_episode(seed, t)

        return reset
    raise OrcaError(
        f"sink '{sink.name}' cannot start new episodes: evaluate in simulation (sink=sim task=cube), or record with "
        "recorder.reset_time_s>0 and reset the scene by hand"
    )


def privileged_state_of(sink: Component) -> Callable[[], tuple[np.ndarray, np.ndarray]] | None:
    """``() -> (qpos, qvel)`` of a simulated sink's whole scene (for the expert), or None for other sinks."""
    if sink.name != "sim":
        return None

    def state() -> tuple[np.ndarray, np.ndarray]:
        data = sink.hand.mj_data  # type: ignore[attr-defined]  # exists once the sink started
        return data.qpos.copy(), data.qvel.copy()

    return state
