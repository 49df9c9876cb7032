"""The teleop Python API users of the old stack know, as thin wrappers over the one pipeline.

>>> from orca.teleop import run, run_local, OrcaHandSink, OrcaHandSimSink
>>> run_local(sink=OrcaHandSimSink(env_name="right"), show_video=True)   # webcam -> retargeter -> sim
>>> run(sink=OrcaHandSink(), port=50051)                                  # robot side of the network link

Each call composes the same Hydra config ``orca run`` would (``source=webcam|grpc``, ``retargeter=…``,
``sink=real|sim``) and runs it; ``overrides`` passes anything else (``["pipeline.rate_hz=60"]``).  The sink
objects also work alone (``connect()``, ``step_policy()``) for scripted rollouts.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import Any

from orca.errors import OrcaError


def override(key: str, value: Any) -> str:
    """``key=value`` in Hydra's override grammar (strings quoted when they need it)."""
    if value is None:
        v = "null"
    elif isinstance(value, bool):
        v = "true" if value else "false"
    elif isinstance(value, int | float):
        v = repr(value)
    else:
        s = str(value)
        v = s if re.fullmatch(r"[\w./@+-]+", s) else "'" + s.replace("\\", "\\\\").replace("'", "\\'") + "'"
    return f"{key}={v}"


class HandSinkSpec:
    """A sink named by its config option plus parameters; usable in :func:`run`, or directly."""

    option = "mock"

    def __init__(self, hand_overrides: Mapping[str, Any] | None = None, **params: Any) -> None:
        self.params = dict(params)
        self.hand_overrides = dict(hand_overrides or {})
        self._sink: Any = None

    def overrides(self) -> list[str]:
        return [f"sink={self.option}", *(override(f"sink.{k}", v) for k, v in self.params.items()),
                *(override(f"hand.{k}", v) for k, v in self.hand_overrides.items())]  # fmt: skip

    # --- direct use (scripted control, policy rollouts) -----------------------------------------------------
    def connect(self, extra_overrides: Sequence[str] = ()) -> None:
        """Build and start the sink (its hand connected, torque on), outside any pipeline."""
        from orca.config import compose, load_hand, to_dict
        from orca.pipeline import make_component
        from orca.pipeline.component import RunContext

        cfg = compose([*self.overrides(), *extra_overrides])
        sink = make_component("sink", to_dict(cfg.sink), RunContext(hand=load_hand(cfg), task=to_dict(cfg.get("task"))))
        if sink is None:
            raise OrcaError(f"sink={self.option} is 'none': choose a sink that drives a hand")
        sink.start()
        self._sink = sink
        self._t = 0.0
        self.observation = self._step(None)

    def _require(self) -> Any:
        if self._sink is None:
            raise OrcaError(f"{type(self).__name__} is not connected: call connect() first")
        return self._sink

    def _step(self, command: Any):
        from orca.pipeline.component import Inputs

        sink = self._require()
        out = sink.step(Inputs({"command": command}, {"command": command is not None}), self._t)
        self._t += 1.0 / max(float(sink.ctx.rate_hz), 1e-6)
        return (out or {}).get("observation")

    def send(self, command: Any):
        """Command joint targets (an OrcaJointPositions); returns the new observation."""
        self.observation = self._step(command)
        return self.observation

    def step_policy(self, policy: Any, task: str | None = None):
        """One closed-loop step: ``policy.select_action(observation, task=task)`` → command → new observation."""
        self._require()
        action = (
            policy.select_action(self.observation, task=task)
            if task is not None
            else policy.select_action(self.observation)
        )
        return self.send(action)

    def disconnect(self) -> None:
        sink, self._sink = self._sink, None
        if sink is not None:
            try:
                sink.safe_stop()
            finally:
                sink.stop()

    def __enter__(self):
        self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.disconnect()


class OrcaHandSink(HandSinkSpec):
    """The real Orcahand (``sink=real``); ``hand`` picks the model (dynamixel | feetech), params go to the sink."""

    option = "real"

    def __init__(self, hand: str | None = None, side: str | None = None, **params: Any) -> None:
        self.hand_option = hand
        hand_overrides = {"side": side} if side else {}
        super().__init__(hand_overrides, **params)

    def overrides(self) -> list[str]:
        base = super().overrides()
        return ([f"hand={self.hand_option}"] if self.hand_option else []) + base


class OrcaHandSimSink(HandSinkSpec):
    """The simulated Orcahand (``sink=sim``); ``env_name`` is the hand's side ("right" | "left")."""

    option = "sim"

    def __init__(self, env_name: str = "right", **params: Any) -> None:
        if env_name not in ("right", "left"):
            raise OrcaError(f"env_name must be 'right' or 'left', not {env_name!r}")
        super().__init__({"side": env_name}, **params)


class MockHandSink(HandSinkSpec):
    """An in-memory hand (``sink=mock``): the whole teleop chain with no hardware and no simulator."""

    option = "mock"


def _sink_overrides(sink: HandSinkSpec | str) -> list[str]:
    if isinstance(sink, str):
        return [f"sink={sink}"]
    if isinstance(sink, HandSinkSpec):
        return sink.overrides()
    raise OrcaError("sink must be OrcaHandSink(), OrcaHandSimSink(...), MockHandSink() or a sink option name")


def _run(overrides: list[str], duration_s: float | None, status: bool):
    from orca.config import compose
    from orca.runner import run_config

    if duration_s is not None:
        overrides.append(override("pipeline.duration_s", float(duration_s)))
    return run_config(compose(overrides), status=status)


def run(
    sink: HandSinkSpec | str | None = None,
    port: int = 50051,
    *,
    host: str = "127.0.0.1",
    token: str | None = None,
    retargeter: str = "keyvector",
    duration_s: float | None = None,
    overrides: Sequence[str] = (),
    status: bool = True,
):
    """The robot side: HandFrames from the network (``source=grpc``) → retargeter → ``sink``; returns the report."""
    ovs = [
        "source=grpc", override("source.port", port), override("source.host", host), override("source.token", token),
        f"retargeter={retargeter}", *_sink_overrides(sink if sink is not None else OrcaHandSink()), *overrides,
    ]  # fmt: skip
    return _run(ovs, duration_s, status)


def run_local(
    sink: HandSinkSpec | str | None = None,
    show_video: bool = True,
    *,
    camera: int | str = 0,
    retargeter: str = "keyvector",
    duration_s: float | None = None,
    overrides: Sequence[str] = (),
    status: bool = True,
):
    """One machine: webcam (MediaPipe) → retargeter → ``sink`` (default: the simulated right hand)."""
    ovs = [
        "source=webcam", override("source.camera", camera), override("source.preview", show_video),
        f"retargeter={retargeter}", *_sink_overrides(sink if sink is not None else OrcaHandSimSink()), *overrides,
    ]  # fmt: skip
    return _run(ovs, duration_s, status)
