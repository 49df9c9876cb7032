"""The old path of the teleop Python API (``from orca.teleop.api import run``); it lives in :mod:`orca.api.teleop`."""

from orca.api.teleop import (
    HandSinkSpec,
    MockHandSink,
    OrcaHandSimSink,
    OrcaHandSink,
    override,
    run,
    run_local,
)

__all__ = ["HandSinkSpec", "MockHandSink", "OrcaHandSimSink", "OrcaHandSink", "override", "run", "run_local"]
