"""The sensing pictures of docs/hardware.md and docs/sim.md, drawn by orca's own code (not a benchmark).

* ``docs/img/tactile_emulator.png``: the emulated full hand (``orca emulate variant=full``'s board, in process)
  closes its middle finger on an object while the thumb pad is pressed, through ``OrcaHandTouch``;
* ``docs/img/sim_touch.png``: ``SimOrcaHand(tactile=True)`` pinches thumb and index, then closes the hand.

Run: ``PYTHONPATH=$PWD python benchmarks/figures_sensing.py`` (about 1 min).
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np

from orca.core.joints import JOINT_INDEX

IMG = Path(__file__).resolve().parents[1] / "docs" / "img"


def emulator_figure(out: Path) -> Path:
    from orca.core.hand_model import load_hand_model
    from orca.hardware.emulator import Emulator
    from orca.hardware.emulator.sensing import SensingBoard
    from orca.hardware.hand import OrcaHand
    from orca.hardware.sensing.encoder_calibration import EncoderCalibration, encoder_calibration_path
    from orca.hardware.touch_hand import OrcaHandTouch
    from orca.viz.tactile import tactile_figure

    model = load_hand_model("dynamixel")
    with tempfile.TemporaryDirectory() as d, Emulator.for_hand(model, time_scale=4.0, seed=3) as emu:
        cal = str(Path(d) / "cal.yaml")
        h = OrcaHand(hand="dynamixel", port=emu.port, calibration_path=cal)
        h.connect()
        h.calibrate()
        h.disconnect()
        with SensingBoard(emu, model, "full") as board:
            EncoderCalibration.from_sample(model.side, board.anchor_counts, model.upper).save(
                encoder_calibration_path(cal)
            )
            hand = OrcaHandTouch(hand="dynamixel", port=emu.port, calibration_path=cal, sensor_port=board.port)
            hand.connect()
            hand.enable_torque()
            board.block("middle", 0.8)
            q = hand.get_joint_positions_array()
            times, readings = [], []
            t0 = time.monotonic()
            while (t := time.monotonic() - t0) < 4.0:
                closing = 0.5 < t < 2.5
                for j in ("middle_mcp", "middle_pip"):
                    q[JOINT_INDEX[j]] = model.upper[JOINT_INDEX[j]] if closing else 0.0
                if 1.5 < t < 3.5:
                    board.press("thumb", [0.4, -0.2, 2.0 + 3.0 * np.sin((t - 1.5) * np.pi / 2)])
                else:
                    board.release("thumb")
                hand.command(q)
                r = hand.get_tactile_forces()
                if r is not None:
                    times.append(t)
                    readings.append(r)
                time.sleep(0.01)
            hand.disconnect()
    return tactile_figure(
        times, readings, out, title="emulated full hand: middle finger closes on an object, thumb pressed"
    )


def sim_figure(out: Path) -> Path:
    from orca.sim.hand import SimOrcaHand
    from orca.viz.tactile import tactile_figure

    hand = SimOrcaHand(tactile=True)
    hand.connect()
    neutral = hand.get_joint_positions_array()
    pinch = neutral.copy()
    for j, v in dict(thumb_cmc=0.3, thumb_abd=0.9, thumb_mcp=0.9, thumb_dip=0.9, index_mcp=1.2, index_pip=1.2).items():
        pinch[JOINT_INDEX[j]] = v
    fist = pinch.copy()
    for f in ("middle", "ring", "pinky"):
        fist[JOINT_INDEX[f"{f}_mcp"]], fist[JOINT_INDEX[f"{f}_pip"]] = 1.7, 1.8
    times, readings = [], []
    for t in np.arange(0.0, 4.0, 0.01):
        w = np.clip((t - 0.5) / 1.0, 0, 1)
        target = neutral + w * (pinch - neutral)
        if t > 2.0:
            target = pinch + np.clip((t - 2.0) / 1.0, 0, 1) * (fist - pinch)
        hand.set_joint_positions(target)
        hand.advance(0.01)
        times.append(float(t))
        readings.append(hand.get_tactile_forces())
    return tactile_figure(times, readings, out, title="SimOrcaHand(tactile=True): pinch, then close the hand")


if __name__ == "__main__":
    print(emulator_figure(IMG / "tactile_emulator.png"))
    print(sim_figure(IMG / "sim_touch.png"))
