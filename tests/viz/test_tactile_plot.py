"""`orca plot`: the fingertip-force picture from a recording's orca.Tactile channel, and clear errors without one."""

from __future__ import annotations

import numpy as np
import pytest

from orca.core.types import Tactile
from orca.record.mcap import McapWriter
from orca.schema.codec import BY_TYPE


def _recording(path, with_tactile=True):
    w = McapWriter(path)
    for k in range(50):
        t = k * 0.02
        if with_tactile:
            f = {"thumb": [0, 0, 2.0 * np.sin(t * 3) ** 2], "index": [0.1, 0, 1.0 + t]}
            w.write("sink.tactile", BY_TYPE[Tactile], Tactile.from_dict(f, seq=k), t)
        from orca.core.types import OrcaJointPositions

        w.write("source.joints", BY_TYPE[OrcaJointPositions], OrcaJointPositions.from_dict({"wrist": 0.0}), t)
    w.close()


@pytest.mark.slow
def test_orca_plot_draws_the_forces(tmp_path, capsys):
    from orca.cli import main
    from orca.viz.tactile import read_tactile

    rec = tmp_path / "touch.mcap"
    _recording(rec)
    times, readings, topic = read_tactile(rec)
    assert topic == "sink.tactile" and len(readings) == 50 and times[0] == 0.0 and abs(times[-1] - 0.98) < 1e-6
    assert readings[10].present.tolist() == [True, True, False, False, False]
    assert main(["plot", str(rec)]) == 0
    png = tmp_path / "touch.tactile.png"
    assert capsys.readouterr().out.strip() == str(png) and png.stat().st_size > 10_000


def test_orca_plot_says_what_is_missing(tmp_path, capsys):
    from orca.cli import main

    rec = tmp_path / "plain.mcap"
    _recording(rec, with_tactile=False)
    assert main(["plot", str(rec)]) == 2
    assert "no fingertip forces (no orca.Tactile channel)" in capsys.readouterr().err
    assert main(["plot", str(tmp_path / "nope.mcap")]) == 2
