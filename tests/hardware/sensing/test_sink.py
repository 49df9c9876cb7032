"""`orca run sink=real_touch` on the emulated full hand: encoder state, tactile port, both in the MCAP recording."""

from __future__ import annotations

import numpy as np
import pytest


@pytest.mark.slow
def test_real_touch_sink_records_tactile_and_leaves_torque_off(sensing_rig, tmp_path, capsys):
    from orca.cli import main
    from orca.schema.codec import BY_SCHEMA
    from orca.sources.replay import read_messages

    emu, board, path = sensing_rig("full")
    board.press("thumb", 3.0)
    out = tmp_path / "run.mcap"
    code = main(["run", "source=poses", "retargeter=none", "sink=real_touch", f"sink.port={emu.port}",
                 f"sink.sensor_port={board.port}", f"sink.calibration_path={path}", "recorder=mcap",
                 f"recorder.path={out}", "pipeline.duration_s=1.5", "pipeline.status=false"])  # fmt: skip
    assert code == 0, capsys.readouterr().err
    assert not any(m.torque for m in emu.motors)
    topics, msgs = read_messages(out, "sink.tactile")
    assert topics["sink.tactile"] == "orca.Tactile" and len(msgs) > 20
    t = BY_SCHEMA["orca.Tactile"].decode_bytes(msgs[-1][2])
    assert t.normal[0] == 3.0 and t.present.all()
    _, obs = read_messages(out, "sink.observation")
    last = BY_SCHEMA["orca.Observation"].decode_bytes(obs[-1][2])
    assert last.tactile is not None and np.isfinite(last.state.as_array()).all()
