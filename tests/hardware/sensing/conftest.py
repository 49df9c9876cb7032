"""Fixtures: a calibrated emulated hand plus its emulated sensing board, each on its own pseudo-terminal."""

from __future__ import annotations

import pytest

from orca.core.hand_model import load_hand_model
from orca.hardware.emulator.sensing import SensingBoard
from orca.hardware.sensing.encoder_calibration import EncoderCalibration, encoder_calibration_path


@pytest.fixture
def sensing_rig(calibrated):
    """``make(variant, anchored=True, **board_kw) -> (emu, board, calibration_path)``; boards stop at the end.

    ``anchored`` writes the encoder anchors the board's magnets really have (what ``anchor_encoders()`` finds, which
    has its own test), so tests about the loop do not spend seconds anchoring."""
    boards: list[SensingBoard] = []

    def make(variant: str, *, anchored: bool = True, family: str = "dynamixel", **kw):
        emu, path = calibrated(family)
        model = load_hand_model(family)
        board = SensingBoard(emu, model, variant, **kw)
        board.start()
        boards.append(board)
        if anchored and board.has_encoders:
            EncoderCalibration.from_sample(model.side, board.anchor_counts, model.upper).save(
                encoder_calibration_path(path)
            )
        return emu, board, path

    yield make
    for b in boards:
        b.stop()
