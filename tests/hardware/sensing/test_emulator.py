"""The emulated sensing board through pyserial, for every variant: identity, registers, streams, baud rate, the
physics behind the numbers, and `orca emulate variant=` / `orca doctor` on it."""

from __future__ import annotations

import time

import numpy as np
import pytest
import serial

from orca.core.hand_model import load_hand_model
from orca.core.joints import JOINT_INDEX
from orca.hardware.emulator.sensing import SensingBoard
from orca.hardware.sensing import protocol as p
from orca.hardware.sensing.doctor import check_sensing
from orca.hardware.sensing.encoder_calibration import EncoderCalibration
from orca.hardware.sensing.encoders import EncoderClient
from orca.hardware.sensing.link import SensingError, SensingLink


@pytest.fixture
def board_for(emulator_factory):
    made: list[SensingBoard] = []

    def make(variant: str, **kw) -> SensingBoard:
        emu = emulator_factory("dynamixel")
        b = SensingBoard(emu, load_hand_model("dynamixel"), variant, **kw)
        b.start()
        made.append(b)
        return b

    yield make
    for b in made:
        b.stop()


def _read_exact(ser: serial.Serial, n: int, timeout: float = 1.0) -> bytes:
    out = b""
    end = time.monotonic() + timeout
    while len(out) < n and time.monotonic() < end:
        out += ser.read(n - len(out))
    return out


def test_touch_board_answers_registers_byte_exact_at_its_baud_only(board_for):
    b = board_for("touch")
    with serial.Serial(b.port, 921_600, timeout=0.05) as ser:
        ser.write(p.read_request(p.ADDR_CONNECTED, 4))
        assert _read_exact(ser, 13) == p.read_reply(p.ADDR_CONNECTED, bytes.fromhex("44 44 04 00"))
        ser.write(p.INFO_QUERY)
        assert ser.read_until(b"\n") == b"ORCA:SENSOR;SIDE=R;HW=2;FW=12;SN=EMU-0001;BID=e0e0e0e0;CFG=2000\n"
    # the tactile adapter runs at 921600: silence at 2 Mbaud
    with (
        SensingLink(b.port, 2_000_000) as link,
        pytest.raises(SensingError, match="did not answer a register read at 0x0010"),
    ):
        link.read_register(p.ADDR_CONNECTED, 4, attempts=2)


@pytest.mark.parametrize("variant", ["touch", "joint", "full"])
def test_every_variant_streams_what_it_has_and_doctor_names_it(board_for, variant):
    b = board_for(variant)
    found, lines = check_sensing([b.port])
    assert found.variant == variant and found.info.config == p.CONFIG_OF_VARIANT[variant]
    text = "\n".join(m for _, m in lines)
    assert all(level == "ok" for level, _ in lines), text
    assert ("fingertips: thumb (51 taxels)" in text) == (variant != "joint")
    assert ("joint encoders:" in text) == (variant != "touch")
    if variant != "touch":
        with SensingLink(b.port, found.baudrate) as link:
            enc = EncoderClient(link)
            enc.start()
            enc.wait_first()
            time.sleep(0.3)
            assert enc.rate_hz() > 150  # about 466 frames/s nominal; the test machine's scheduler takes its share


def test_encoders_follow_the_joint_with_the_side_polarity(board_for):
    b = board_for("joint", slack_rad=0.0)
    emu = b.motors_emu
    model = b.model
    cal = EncoderCalibration.from_sample("right", b.anchor_counts, model.upper)
    j = JOINT_INDEX["index_pip"]  # polarity -1 on a right hand: counts fall as it flexes
    with SensingLink(b.port) as link:
        enc = EncoderClient(link, cal)
        enc.start()
        before_counts = enc.wait_first().counts[j]
        before = enc.joint_positions()[0][j]
        m = emu.motor(model.motor_ids[j])
        with emu._lock:
            m.theta += 0.2 * (-1 if model.motor_inverted[j] else 1)  # the motor turns, flexing the joint
        time.sleep(0.1)
        after = enc.joint_positions()[0][j]
        after_counts = enc.latest().counts[j]
    assert after > before + 0.05
    assert ((after_counts - before_counts + 8192) % 16384 - 8192) < 0
    np.testing.assert_allclose(after, b.joint_angles()[j], atol=2e-3)


def test_orca_emulate_variant_prints_both_ports(capsys):
    from orca.cli import main

    assert main(["emulate", "hand=dynamixel", "variant=joint", "--duration-s", "0.3"]) == 0
    out, err = capsys.readouterr()
    ports = out.split()
    assert len(ports) == 2 and all(x.startswith("/dev/") for x in ports)
    assert "joint sensing board at 2000000 baud" in err and "CFG=1500" in err
    assert main(["emulate", "hand=dynamixel", "variant=glove"]) == 2
    assert "variant='glove': use variant=touch" in capsys.readouterr().err
