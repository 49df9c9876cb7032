"""Auto-detection: the port from USB ids (pure logic), family and baud by ping sweep (on the emulator)."""

from __future__ import annotations

import pytest

from orca.hardware.detect import BusNotFoundError, PortInfo, PortNotFoundError, choose_port, probe_bus

U2D2 = PortInfo("/dev/ttyUSB0", 0x0403, 0x6014, "USB <-> Serial Converter")
CH340 = PortInfo("/dev/ttyUSB1", 0x1A86, 0x7523, "USB Serial")
OTHER = PortInfo("/dev/ttyACM0", 0x2341, 0x0043, "Arduino Uno")
TACTILE = PortInfo("/dev/ttyACM1", 0x28E9, 0x0001, "tactile")
BUILTIN = PortInfo("/dev/ttyS0")


def test_known_adapter_of_the_family_wins():
    assert choose_port([OTHER, U2D2], "dynamixel").device == "/dev/ttyUSB0"
    assert choose_port([U2D2, CH340], "feetech").device == "/dev/ttyUSB1"
    assert "U2D2" in choose_port([U2D2, OTHER]).reason


def test_only_usb_port_is_used_and_tactile_boards_are_skipped():
    assert choose_port([BUILTIN, OTHER, TACTILE], "dynamixel").reason == "the only USB serial port"


def test_ambiguity_and_absence_are_clear_lists():
    with pytest.raises(PortNotFoundError, match="several motor adapters.*ttyUSB0.*ttyUSB2.*port=<device>"):
        choose_port([U2D2, PortInfo("/dev/ttyUSB2", 0x0403, 0x6001)], "dynamixel")
    with pytest.raises(PortNotFoundError, match="no USB serial port found.*other serial ports: /dev/ttyS0"):
        choose_port([BUILTIN], "dynamixel")
    with pytest.raises(PortNotFoundError, match="cannot tell which"):
        choose_port([OTHER, PortInfo("/dev/ttyACM3", 0x1234, 1)], "dynamixel")


def test_baud_sweep_finds_a_3mbaud_dynamixel_hand(emulator_factory):
    emu = emulator_factory("dynamixel", baudrate=3_000_000)
    found = probe_bus(emu.port, list(range(1, 18)))
    assert (found.family, found.baudrate) == ("dynamixel", 3_000_000) and found.responding[1][0] == 1080


def test_family_sweep_finds_feetech(emulator_factory):
    emu = emulator_factory("feetech")
    found = probe_bus(emu.port, list(range(1, 18)))
    assert (found.family, found.baudrate) == ("feetech", 1_000_000) and found.responding[17][0] == 6922


def test_nothing_answering_names_what_was_tried(emulator_factory):
    emu = emulator_factory("dynamixel")
    emu.power_off()
    with pytest.raises(BusNotFoundError, match="dynamixel@1000000.*feetech@1000000.*powered"):
        probe_bus(emu.port, list(range(1, 18)), bauds={"dynamixel": (1_000_000,), "feetech": (1_000_000,)})


def test_port_hints_name_the_option_of_the_command_in_use(monkeypatch, tmp_path, capsys):
    """No adapter plugged in: the hint names the setting where the user is (Python keyword, --port, sink.port=)."""
    from orca.hardware import detect

    monkeypatch.setattr(detect, "list_ports", lambda: [BUILTIN])
    with pytest.raises(PortNotFoundError, match="or pass --port <device>"):
        choose_port([BUILTIN], "dynamixel", option="--port <device>")

    from orca.hardware.hand import OrcaHand

    with pytest.raises(PortNotFoundError, match=r"or pass port=<device> \("):  # the Python API: a keyword
        OrcaHand(calibration_path=tmp_path / "c.yaml", hand="dynamixel", baudrate=1_000_000).connect()

    from orca.cli import main  # the hardware commands: their flag

    cal = ["--calibration", str(tmp_path / "c.yaml")]
    for cmd in (["calibrate", *cal], ["doctor", *cal], ["tension", "--yes"], ["stress", *cal]):
        main([*cmd, "hand=dynamixel"])
        out = capsys.readouterr()
        text = out.out + out.err
        assert "--port <device>" in text and "pass port=" not in text, (cmd, text)

    from orca.config import compose  # `orca run sink=real`: the sink's key
    from orca.pipeline import build_pipeline

    cfg = compose(["sink=real", f"sink.calibration_path={tmp_path / 'c.yaml'}", "pipeline.status=false",
                   "pipeline.duration_s=0.1"])  # fmt: skip
    with pytest.raises(PortNotFoundError, match=r"or pass sink\.port=<device>"):
        build_pipeline(cfg).run()
