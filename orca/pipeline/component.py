"""What every pipeline node is: a class with typed ports, a pydantic config and a small lifecycle.

A component is constructed cheaply (no hardware opened, no threads started) so the whole graph can be built and
validated before anything runs; :meth:`Component.start` opens resources, :meth:`Component.step` runs once per due
tick, :meth:`Component.safe_stop` brings hardware to a safe state, :meth:`Component.stop` releases everything.

Sources that block (a camera, a socket) set ``blocking = True`` and implement :meth:`Component.read`; the
scheduler calls it on a thread of its own and keeps only the newest value (a slow producer never delays the loop,
a stale frame is never replayed).
"""

from __future__ import annotations

import abc
import enum
import random
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

from pydantic import BaseModel, ConfigDict, Field

if TYPE_CHECKING:
    from orca.core.hand_model import HandModel


class Kind(str, enum.Enum):
    SOURCE = "source"
    RETARGETER = "retargeter"
    SINK = "sink"
    ENV = "env"
    RECORDER = "recorder"


class AnyStream:
    """Port type of recorders' tap: accepts every stream of the graph."""


@dataclass(frozen=True)
class Port:
    """A typed port.  ``optional`` inputs may stay unfed; ``feedback`` inputs read a sink's previous-tick state."""

    type: type
    optional: bool = False
    feedback: bool = False
    doc: str = ""


def as_port(spec: type | Port) -> Port:
    return spec if isinstance(spec, Port) else Port(spec)


class ComponentConfig(BaseModel):
    """Base of every component's parameters: unknown keys are errors, values are validated and typed."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    rate_hz: float | None = Field(
        None, gt=0, description="run at most this often (Hz); None = every pipeline tick / every new input"
    )


class Clock:
    """The pipeline's time.  Real time in live runs; a simulated clock in deterministic mode."""

    def time(self) -> float:
        return time.monotonic()


@dataclass
class RunContext:
    """What a component may know about the run it is part of."""

    hand: HandModel
    rate_hz: float = 100.0
    seed: int = 0
    deterministic: bool = False
    clock: Clock = field(default_factory=Clock)
    output_dir: Path = field(default_factory=lambda: Path("outputs"))
    task: Mapping[str, Any] = field(default_factory=dict)

    def rng(self, salt: str = "") -> random.Random:
        """A reproducible RNG for a component (seeded by the run seed and the component's name)."""
        return random.Random(f"{self.seed}:{salt}")

    def now(self) -> float:
        return self.clock.time()


class Inputs(Mapping[str, Any]):
    """The newest value on each input port, and whether it arrived since this node last ran."""

    __slots__ = ("_fresh", "_values")

    def __init__(self, values: dict[str, Any], fresh: dict[str, bool]) -> None:
        self._values = values
        self._fresh = fresh

    def __getitem__(self, port: str) -> Any:
        return self._values[port]

    def __iter__(self):
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)

    def fresh(self, port: str) -> bool:
        return self._fresh.get(port, False)

    def new(self, port: str) -> Any:
        """The value if it is new since this node last ran, else None (stale values are not replayed)."""
        return self._values.get(port) if self._fresh.get(port, False) else None

    @property
    def any_fresh(self) -> bool:
        return any(self._fresh.values())


class Component:
    """Base class of sources, retargeters, sinks and recorders."""

    kind: ClassVar[Kind]
    #: registry name, as written in configs (``source=synthetic``)
    name: ClassVar[str]
    Config: ClassVar[type[ComponentConfig]] = ComponentConfig
    inputs: ClassVar[Mapping[str, type | Port]] = {}
    outputs: ClassVar[Mapping[str, type]] = {}
    #: run :meth:`read` on a thread of its own and keep the newest value (sources only)
    blocking: ClassVar[bool] = False
    #: "fresh": step only when an input is new (retargeters); "tick": step on every due tick (sinks, sources)
    run_on: ClassVar[str] = "tick"

    def __init__(self, config: ComponentConfig, context: RunContext) -> None:
        self.config = config
        self.ctx = context
        #: instance name in the graph (the config group, e.g. 'source'), set by the graph builder
        self.node_name: str = getattr(self, "name", type(self).__name__)

    # Ports may depend on the config (a sim sink's cameras): override these to compute them.
    def input_ports(self) -> dict[str, Port]:
        return {k: as_port(v) for k, v in self.inputs.items()}

    def output_ports(self) -> dict[str, type]:
        return dict(self.outputs)

    # --- lifecycle ----------------------------------------------------------------------------------------
    def start(self) -> None:
        """Open resources (ports, files, simulators).  Called once, after the graph validated."""

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        """Run once; return ``{output_port: value}`` (missing or None = nothing new on that port)."""
        return None

    def read(self) -> Mapping[str, Any] | None:
        """Blocking sources: wait for and return the next ``{port: value}``; None when there is nothing (yet)."""
        raise TypeError(f"{type(self).__name__} is not a blocking source")

    def finished(self) -> bool:
        """True when a source has nothing more to give (a replay at its end): the pipeline then stops."""
        return False

    def safe_stop(self) -> None:
        """Bring hardware to a safe state (hold, torque off).  Called first on shutdown, for sinks."""

    def stop(self) -> None:
        """Release resources.  Called once at the end, in reverse start order."""

    def stats(self) -> dict[str, float]:
        """Counters the component wants in the run summary (drops, rejects, ...)."""
        return {}

    def __repr__(self) -> str:
        return f"<{self.kind.value} '{self.name}'>"


class Source(Component):
    kind = Kind.SOURCE


class Retargeter(Component):
    kind = Kind.RETARGETER
    run_on = "fresh"


class Sink(Component):
    kind = Kind.SINK


class Recorder(Component, abc.ABC):
    kind = Kind.RECORDER
    inputs = {"*": Port(AnyStream, optional=True, doc="every stream of the graph")}

    @abc.abstractmethod
    def record(self, stream: str, value: Any, t: float) -> None:
        """Store one new value of ``stream`` (``node.port``); called by the scheduler's tap."""
