"""A plugin package adds a source through the ``orca.components`` entry-point group, without editing orca.

The distribution is a real one, made in the test: a module and a ``*.dist-info`` folder (METADATA and
entry_points.txt, what ``pip install`` writes) on ``sys.path``, so ``importlib.metadata`` finds it exactly as it
finds an installed package."""

from __future__ import annotations

import importlib
import os
import subprocess
import sys
from pathlib import Path

import pytest

from orca.errors import ConfigError
from orca.pipeline import registry

PLUGIN_SOURCE = '''
"""A tiny plugin source: one joint ramps from 0 to ``peak`` rad, the others stay at 0."""

from pydantic import Field

from orca.core.joints import JOINT_NAMES
from orca.core.types import OrcaJointPositions
from orca.pipeline.component import ComponentConfig, Source


class RampConfig(ComponentConfig):
    joint: str = Field("index_mcp", description="the joint that ramps")
    peak: float = Field(0.6, description="where the ramp ends (rad)")
    ticks: int = Field(20, ge=1, description="ticks the ramp takes")


class RampSource(Source):
    """Ramps one joint (a plugin's source, registered by its entry point only)."""

    Config = RampConfig
    outputs = {"joints": OrcaJointPositions}

    def start(self):
        self.n = 0

    def step(self, inputs, t):
        self.n += 1
        value = self.config.peak * min(self.n / self.config.ticks, 1.0)
        return {"joints": OrcaJointPositions.from_dict({self.config.joint: value}, model=self.ctx.hand)}

    def finished(self):
        return self.n >= self.config.ticks


class NotAComponent:
    pass
'''


def _install(root: Path, entry_points: dict[str, str], dist: str = "orca_test_ramp") -> Path:
    (root / f"{dist}.py").write_text(PLUGIN_SOURCE)
    info = root / f"{dist}-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 0.1\n")
    lines = "\n".join(f"{k} = {v}" for k, v in entry_points.items())
    (info / "entry_points.txt").write_text(f"[orca.components]\n{lines}\n")
    return root


@pytest.fixture
def plugin_path(tmp_path, monkeypatch):
    """Install the plugin (its source as ``source.test_ramp`` plus two broken entry points) for this test only."""
    _install(tmp_path, {
        "source.test_ramp": "orca_test_ramp:RampSource",
        "source.test_not_component": "orca_test_ramp:NotAComponent",
        "source.test_missing": "orca_test_ramp_gone:Nothing",
    })  # fmt: skip
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.invalidate_caches()
    # the registry is process-wide: let scan() look again, and forget what this test adds
    monkeypatch.setattr(registry, "_SCANNED", set())
    monkeypatch.setattr(registry, "_IMPORT_ERRORS", {})
    yield tmp_path
    for name in ("test_ramp", "test_not_component", "test_missing"):
        registry._REGISTRY[registry.Kind.SOURCE].pop(name, None)
    sys.modules.pop("orca_test_ramp", None)


def test_registry_finds_a_plugin_source(plugin_path):
    cls = registry.get("source", "test_ramp")
    assert cls.__name__ == "RampSource" and cls.__module__ == "orca_test_ramp"
    assert cls.name == "test_ramp" and cls.kind.value == "source"
    assert "test_ramp" in registry.scan("source") and "webcam" in registry.scan("source")


def test_a_broken_entry_point_is_one_line_naming_it(plugin_path):
    with pytest.raises(
        registry.UnknownComponentError, match=r"test_missing.*orca_test_ramp_gone:Nothing.*failed to import"
    ):
        registry.get("source", "test_missing")
    with pytest.raises(registry.UnknownComponentError, match="NotAComponent is not an orca component"):
        registry.get("source", "test_not_component")
    scanned = registry.scan("source")  # a broken plugin hides neither orca's sources nor the good plugin
    assert "test_ramp" in scanned and "synthetic" in scanned and "test_missing" not in scanned


def test_plugin_option_composes_with_its_class_defaults(plugin_path):
    from orca.config import compose, to_dict

    cfg = compose(["source=test_ramp", "source.peak=0.4"])
    assert to_dict(cfg.source) == {"type": "test_ramp", "rate_hz": None, "joint": "index_mcp", "peak": 0.4, "ticks": 20}
    with pytest.raises(ConfigError, match="source=test_rampp: no such option.*did you mean 'test_ramp'"):
        compose(["source=test_rampp"])
    with pytest.raises(ConfigError, match="source.peek: unknown key"):
        compose(["source=test_ramp", "source.peek=1"])


def test_orca_run_runs_a_plugin_source(plugin_path):
    """`orca run source=<plugin>` in a fresh process: entry point → registry → pipeline → the mock hand."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(plugin_path), *sys.path])}
    r = subprocess.run([sys.executable, "-m", "orca.cli", "run", "source=test_ramp", "source.ticks=5", "sink=mock",
                        "pipeline.duration_s=5"], capture_output=True, text=True, timeout=120, env=env, check=False)  # fmt: skip
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "commands=5" in out and "source 'test_ramp' finished" in out, out
    r = subprocess.run([sys.executable, "-m", "orca.cli", "run", "source=test_missing", "sink=mock"],
                       capture_output=True, text=True, timeout=120, env=env, check=False)  # fmt: skip
    assert r.returncode == 2 and "orca_test_ramp_gone" in r.stderr and "Traceback" not in r.stderr
