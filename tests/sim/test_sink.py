"""Sink ``sim`` in real pipelines (deterministic clock): follows the source, publishes observations and images."""

from __future__ import annotations

import numpy as np
import pytest

from orca.config import compose
from orca.core.types import Image, Observation
from orca.errors import ConfigError, OrcaError
from orca.pipeline import build_pipeline

DET = ["pipeline.deterministic=true", "pipeline.status=false"]


def test_poses_drive_the_simulated_hand():
    cfg = compose(
        [
            "source=poses",
            "sink=sim",
            "pipeline.max_ticks=150",
            "source.sequence=[fist]",
            "source.transition_s=0.5",
            "source.hold_s=5",
            *DET,
        ]
    )
    p = build_pipeline(cfg)
    sink = p.nodes["sink"]
    seen: list[Observation] = []
    original = sink.observe

    def spy(t):
        obs = original(t)
        seen.append(obs)
        return obs

    sink.observe = spy
    report = p.run()
    assert report.ticks == 150
    stats = sink.stats()
    assert stats["physics_steps"] == pytest.approx(149 * 5, abs=1)  # 10 ms of physics per 100 Hz tick
    fist = p.context.hand.named_pose("fist")
    final = seen[-1].state.as_array()
    # ring and pinky close fully (index and middle meet the thumb folding over them)
    idx = [i for i, j in enumerate(p.context.hand.joints) if j in ("ring_mcp", "ring_pip", "pinky_mcp", "pinky_pip")]
    np.testing.assert_allclose(final[idx], fist[idx], atol=0.1)
    assert seen[-1].action is not None and "qvel" in seen[-1].extras


def test_cameras_are_image_ports_and_the_cube_task_loads_its_scene():
    cfg = compose(
        [
            "source=poses",
            "sink=sim",
            "task=cube",
            "sink.cameras=[top,wrist]",
            "sink.camera_width=64",
            "sink.camera_height=48",
            "sink.camera_rate_hz=50",
            "pipeline.max_ticks=6",
            *DET,
        ]
    )
    p = build_pipeline(cfg)
    sink = p.nodes["sink"]
    assert sink.output_ports() == {"observation": Observation, "top": Image, "wrist": Image}
    outs = []
    sink.start()
    from orca.pipeline.component import Inputs

    for k in range(4):
        outs.append(sink.step(Inputs({"command": None}, {"command": False}), k * 0.01))
    sink.stop()
    rendered = [o for o in outs if "top" in o]
    assert len(rendered) == 2  # 50 Hz cameras on a 100 Hz loop
    img = rendered[0]["top"]
    assert img.pixels.shape == (48, 64, 3) and img.camera == "top"
    obs = outs[0]["observation"]
    assert obs.task == "rotate the cube so the red face points up"
    assert len(obs.extras["cube_pose"]) == 7
    assert sink.scene_name() == "cube_right"


def test_whole_cube_pipeline_runs():
    report = build_pipeline(compose(["source=poses", "sink=sim", "task=cube", "pipeline.max_ticks=20", *DET])).run()
    assert report.ticks == 20


def test_bad_config_is_one_line():
    with pytest.raises(ConfigError, match="camera"):
        build_pipeline(compose(["source=poses", "sink=sim", "sink.cameras=[side]", *DET]))
    cfg = compose(["source=poses", "sink=sim", "task=cube", "hand.side=left", "pipeline.max_ticks=1", *DET])
    with pytest.raises(ConfigError, match="hand.side=right"):
        build_pipeline(cfg).run()


def test_viewer_without_a_display_says_so(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    import sys

    if not sys.platform.startswith("linux"):
        pytest.skip("display detection is Linux-specific")
    p = build_pipeline(compose(["source=poses", "sink=sim", "sink.viewer=true", "pipeline.max_ticks=1", *DET]))
    with pytest.raises(OrcaError, match="needs a display"):
        p.run()


def test_deterministic_runs_repeat_exactly():
    def run() -> list[float]:
        p = build_pipeline(compose(["source=poses", "sink=sim", "pipeline.max_ticks=60", *DET]))
        sink = p.nodes["sink"]
        states: list[float] = []
        original = sink.observe

        def spy(t):
            obs = original(t)
            states.extend(obs.state.as_array().tolist())
            return obs

        sink.observe = spy
        p.run()
        return states

    first, second = run(), run()
    assert len(first) == 60 * 17, f"recorded {len(first) // 17} observations of 60 ticks"  # not vacuously equal
    assert np.ptp(np.reshape(first, (60, 17)), axis=0).max() > 0.1  # the hand moved: the runs had something to agree on
    assert first == second


def test_collision_set_is_a_sink_option():
    cfg = compose(["source=poses", "sink=sim", "sink.collision=convex", "pipeline.max_ticks=3", *DET])
    p = build_pipeline(cfg)
    p.run()
    m = p.nodes["sink"].hand.mj_model
    names = [m.geom(i).name for i in range(m.ngeom)]
    assert any("_convex_" in n for n in names) and not any("_primitive_" in n for n in names)
    with pytest.raises(ConfigError, match="collision"):
        build_pipeline(compose(["source=poses", "sink=sim", "sink.collision=voxels", *DET]))
