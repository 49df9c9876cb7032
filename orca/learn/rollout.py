"""Closed-loop rollout of a policy through a sink: the same sink component teleoperation drives.

One :meth:`Rollout.step` is one pipeline tick: the policy sees the newest observation (state, camera images, task
text), its joint targets go to ``sink.step`` as the ``command`` input, and the sink's outputs become the next
observation, which is exactly the pairing the recorder stores (:mod:`orca.schema.contract`).

:func:`step_policy` is the one-call form of the public API (``sink.step_policy(policy, task=...)``).
"""

from __future__ import annotations

import inspect
import weakref
from collections.abc import Mapping
from typing import Any

from orca.core.types import Image, Observation, OrcaJointPositions
from orca.errors import OrcaError
from orca.pipeline.component import Component, Inputs


def reset_component(node: Component, seed: int, t: float = 0.0) -> bool:
    """Start a new episode on ``node`` (a sink's scene, a source's plan) if it can; True if it did."""
    fn = getattr(node, "reset_episode", None)
    if not callable(fn):
        return False
    params = inspect.signature(fn).parameters
    kwargs: dict[str, Any] = {}
    if "seed" in params:
        kwargs["seed"] = seed
    if "t" in params:
        kwargs["t"] = t
    fn(**kwargs)
    return True


class Rollout:
    """Drives ``sink`` with ``policy`` one tick at a time (the sink must be started)."""

    def __init__(
        self,
        sink: Component,
        policy: Any,
        *,
        task: str | None = None,
        t0: float = 0.0,
        resetter: Any = None,
    ) -> None:
        self.sink = sink
        #: ``(seed, t) -> None`` starting an episode; default: the sink's own ``reset_episode``
        self.resetter = resetter
        self.policy = policy
        self.task = task
        self.period = 1.0 / float(sink.ctx.rate_hz)
        self.t = t0
        self.last: Observation | None = None
        self.images: dict[str, Image] = {}
        self.last_command: OrcaJointPositions | None = None
        self.steps = 0

    def reset(self, seed: int) -> Observation:
        """A new episode: reset the sink's scene (seeded) and the policy's memory; returns the first observation."""
        if self.resetter is not None:
            self.resetter(seed, self.t)
        elif not reset_component(self.sink, seed, self.t):
            raise OrcaError(
                f"sink '{self.sink.name}' cannot start new episodes (no reset_episode): evaluate in simulation "
                "(sink=sim), or reset the scene by hand and call step() only"
            )
        reset = getattr(self.policy, "reset", None)
        if callable(reset):
            reset()
        self.last = None
        self.images = {}
        self.steps = 0
        return self.observe()

    def observe(self) -> Observation:
        """Tick the sink without a new command (it holds the last one) and take its observation."""
        self._absorb(self.sink.step(Inputs({"command": None}, {"command": False}), self.t))
        self.t += self.period
        assert self.last is not None
        return self.last

    def step(self) -> Observation:
        """The policy acts on the newest observation; the sink executes; returns the next observation."""
        if self.last is None:
            self.observe()
        assert self.last is not None
        cmd = self.policy.select_action(self.last, task=self.task, images=self.images, model=self.sink.ctx.hand)
        if not isinstance(cmd, OrcaJointPositions):
            raise OrcaError(f"the policy returned {type(cmd).__name__}, not OrcaJointPositions")
        self.last_command = cmd
        self._absorb(self.sink.step(Inputs({"command": cmd}, {"command": True}), self.t))
        self.t += self.period
        self.steps += 1
        return self.last

    def _absorb(self, out: Mapping[str, Any] | None) -> None:
        obs = None
        for value in (out or {}).values():
            if isinstance(value, Observation):
                obs = value
            elif isinstance(value, Image):
                self.images[value.camera] = value
        if obs is None:
            raise OrcaError(f"sink '{self.sink.name}' published no Observation: a policy needs one to act on")
        self.images.update(obs.images)
        self.last = obs


_ROLLOUTS: weakref.WeakKeyDictionary[Component, Rollout] = weakref.WeakKeyDictionary()


def step_policy(sink: Component, policy: Any, task: str | None = None) -> Observation:
    """One closed-loop tick of ``policy`` on ``sink`` (keeps the sink's newest observation between calls)."""
    r = _ROLLOUTS.get(sink)
    if r is None or r.policy is not policy:
        r = Rollout(sink, policy, task=task)
        _ROLLOUTS[sink] = r
    r.task = task
    return r.step()
