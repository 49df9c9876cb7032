"""The sensing codec byte for byte: frames written out by hand, the stream scanner, and orca_core's decoders as the
independent check (where it is installed)."""

from __future__ import annotations

import numpy as np
import pytest

from orca.core.joints import JOINT_NAMES
from orca.hardware.sensing import joint_encoders as je
from orca.hardware.sensing import protocol as p


def test_lrc_and_register_requests_byte_exact():
    assert p.lrc(b"\x55\xaa\x00\x03\x10\x00\x04\x00") == (-(0x55 + 0xAA + 0x03 + 0x10 + 0x04)) & 0xFF
    assert p.read_request(0x0010, 4) == bytes.fromhex("55 aa 00 03 10 00 04 00 ea")
    assert p.write_request(0x0017, b"\x01") == bytes.fromhex("55 aa 00 10 17 00 01 00 01 d8")
    assert p.read_reply(0x0010, b"\x44\x44\x04\x00") == bytes.fromhex("aa 55 00 03 10 00 04 00 44 44 04 00 5e")
    assert p.write_reply(0x0017) == bytes.fromhex("aa 55 00 10 17 00 01 00 00 d9")
    assert sum(p.read_reply(0x0500, bytes(168))) & 0xFF == 0  # the LRC makes the whole frame sum to 0


def test_register_frames_parse_back_and_bad_ones_say_why():
    f = p.parse_register(p.read_reply(0x0030, bytes(range(56))))
    assert (f.header, f.func, f.address, f.length, f.data) == (p.RESPONSE, p.FUNC_READ, 0x0030, 56, bytes(range(56)))
    req = p.parse_register(p.read_request(0x0500, 168))
    assert (req.func, req.address, req.length, req.data) == (p.FUNC_READ, 0x0500, 168, b"")
    bad = bytearray(p.write_reply(0x0017))
    bad[-2] ^= 1
    with pytest.raises(p.FrameError, match="LRC"):
        p.parse_register(bytes(bad))
    with pytest.raises(p.FrameError, match="too short"):
        p.parse_register(b"\xaa\x55\x00")


def test_resultant_and_taxel_packing():
    assert p.pack_resultant(np.array([-0.1, 1.2, 25.5])) == bytes.fromhex("ff ff 0c 00 ff ff")
    assert p.pack_resultant(np.array([0.0, 0.0, 40.0]))[4] == 255  # fz saturates at the 25.5 N ceiling
    np.testing.assert_allclose(p.unpack_resultant(bytes.fromhex("ff ff 0c 00 ff ff")), [-0.1, 1.2, 25.5])
    tax = np.array([[0.3, -0.2, 1.0], [-12.8, 12.7, 0.0]])
    assert p.pack_taxels(tax) == bytes.fromhex("03 fe 0a 80 7f 00")
    np.testing.assert_allclose(p.unpack_taxels(p.pack_taxels(tax), 0, 2), tax)


def test_tactile_frame_layout_per_finger_resultant_then_taxels():
    fingers = ["thumb", "index"]
    counts = {"thumb": 2, "index": 1}
    forces = {"thumb": np.array([0.1, 0.0, 2.0]), "index": np.array([0.0, -0.5, 3.3])}
    taxels = {"thumb": np.array([[0, 0, 1.0], [0, 0, 1.0]]), "index": np.array([[0.2, 0, 3.3]])}
    data = p.encode_tactile_payload(fingers, forces, taxels, resultant=True, taxels=True)
    assert len(data) == p.payload_size(fingers, counts, True, True) == 6 + 6 + 6 + 3
    assert data[:6] == bytes.fromhex("01 00 00 00 14 00") and data[6:12] == bytes.fromhex("00 00 0a 00 00 0a")
    assert data[12:18] == bytes.fromhex("00 00 fb ff 21 00")  # index: fy -0.5 N sign-extended, fz 3.3 N
    frame = p.auto_frame(p.AUTO_TACTILE, data)
    assert frame[:5] == bytes.fromhex("aa 56 00") + (len(data) + 1).to_bytes(2, "little") and frame[5] == 0
    _err, back = p.auto_payload(frame)
    res, tax = p.decode_tactile_payload(back, fingers, counts, resultant=True, taxels=True)
    np.testing.assert_allclose(res["index"], [0.0, -0.5, 3.3])
    np.testing.assert_allclose(tax["thumb"], taxels["thumb"])
    with pytest.raises(p.FrameError, match="plugged or unplugged"):
        p.decode_tactile_payload(back, ["thumb"], counts, resultant=True, taxels=True)


def test_connected_and_taxel_count_registers():
    assert p.encode_connected({0, 1, 2, 3, 4}) == bytes.fromhex("44 44 04 00")
    assert p.decode_connected(bytes.fromhex("40 04 00 00")) == {1, 2}
    block = p.encode_taxel_counts({0: 51, 1: 87, 4: 51})
    assert block[4:6] == (51).to_bytes(2, "little") and block[0x54 - 0x30 : 0x56 - 0x30] == (51).to_bytes(2, "little")
    assert p.decode_taxel_counts(block) == {0: 51, 1: 87, 2: 0, 3: 0, 4: 51}


def test_encoder_frame_parity_error_bit_and_layout():
    counts = np.arange(17) * 900 + 5
    frame = p.encode_encoder_frame(counts, angle_error=np.arange(17) == 3)
    assert len(frame) == p.ENCODER_FRAME_SIZE == 41
    assert frame[:6] == bytes.fromhex("aa a9 00 23 00 00")
    words = np.frombuffer(frame[6:-1], dtype="<u2")
    assert all(bin(int(w)).count("1") % 2 == 0 for w in words)  # even parity over each 16-bit word
    assert words[3] & p.ANGLE_ERROR_BIT and not words[2] & p.ANGLE_ERROR_BIT
    dec = p.decode_encoder_frame(frame)
    np.testing.assert_array_equal(dec.counts, counts)
    assert dec.valid.tolist() == [i != 3 for i in range(17)]
    flipped = bytearray(frame)
    flipped[6] ^= 0x01  # one angle bit flipped and the LRC fixed up: parity catches it
    flipped[-1] = p.lrc(flipped[:-1])
    assert not p.decode_encoder_frame(bytes(flipped)).valid[0]


def test_scanner_splits_an_interleaved_stream_and_resyncs():
    enc = p.encode_encoder_frame(np.zeros(17, dtype=int))
    tac = p.auto_frame(p.AUTO_TACTILE, p.pack_resultant(np.array([0, 0, 1.0])))
    reply = p.read_reply(0x0010, b"\x04\x00\x00\x00")
    info = b"ORCA:SENSOR;SIDE=R;CFG=2500\n"
    corrupt = bytearray(enc)
    corrupt[10] ^= 0xFF
    stream = b"\x13\x37" + enc + bytes(corrupt) + tac + info + reply + enc[:20]
    frames, start, skips = [], 0, 0
    while True:
        frame, start, skipped = p.scan(stream, start)
        skips += skipped
        if frame is None:
            break
        frames.append(frame)
    assert frames == [enc, tac, info, reply]
    assert skips >= 2 and stream[start:] == enc[:20]  # the partial frame waits for its tail


def test_identity_line_and_provisioned_codes():
    info = p.BoardInfo("sensor", "left", 2, 7, "OH-0042", "a1b2", 1500)
    line = p.format_info(info)
    assert line == b"ORCA:SENSOR;SIDE=L;HW=2;FW=7;SN=OH-0042;BID=a1b2;CFG=1500\n"
    assert p.parse_info(line) == info and info.variant == "joint"
    assert p.parse_info(b"ORCA:MOTOR;SIDE=R;CFG=0\n") == p.BoardInfo("motor", "right")  # CFG 0: unprovisioned
    assert p.parse_info(b"hello\n") is None
    assert {p.SENSING_CONFIGS[c] for c in (1500, 2000, 2500)} == {"joint", "touch", "full"}


def test_encoder_counts_to_radians_wrap_and_side():
    pol = je.polarity("right")
    assert pol[JOINT_NAMES.index("index_pip")] == -1 and pol[JOINT_NAMES.index("index_abd")] == 1
    left = je.polarity("left")
    assert left[JOINT_NAMES.index("index_abd")] == -1 and left[JOINT_NAMES.index("index_mcp")] == 1
    anchors = np.full(17, 16380)
    angles = np.full(17, 1.5)
    q = np.linspace(-0.4, 1.5, 17)
    counts = je.rad_to_counts(q, anchors, pol, angles)
    np.testing.assert_allclose(je.counts_to_rad(counts, anchors, pol, angles), q, atol=je.RAD_PER_COUNT)
    assert je.mean_counts(np.array([[16383] * 17, [1] * 17])).tolist() == [0] * 17  # circular mean across the wrap
    with pytest.raises(ValueError, match="right or left"):
        je.polarity("up")


def test_orca_core_decodes_our_frames_the_same():
    oc = pytest.importorskip("orca_core.hardware.sensing.tactile_protocol")
    ocenc = pytest.importorskip("orca_core.hardware.sensing.encoder_protocol")
    assert p.read_request(0x0500, 168) == oc.build_read_request(0x0500, 168)
    assert p.write_request(0x0016, b"\x03") == oc.build_write_request(0x0016, b"\x03")
    fingers = ["thumb", "middle"]
    counts = {"thumb": 51, "middle": 87}
    rng = np.random.default_rng(0)
    forces = {f: np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 20)]) for f in fingers}
    taxels = {f: np.column_stack([rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(0, 2, n)])
              for f, n in counts.items()}  # fmt: skip
    data = p.encode_tactile_payload(fingers, forces, taxels, resultant=True, taxels=True)
    theirs_res, theirs_tax = oc.decode_auto_payload(data, fingers, counts, True, True)
    ours_res, ours_tax = p.decode_tactile_payload(data, fingers, counts, resultant=True, taxels=True)
    for f in fingers:
        np.testing.assert_allclose(ours_res[f], theirs_res[f], atol=1e-9)
        np.testing.assert_allclose(ours_tax[f], theirs_tax[f], atol=1e-9)
    enc = p.encode_encoder_frame(np.arange(17) * 963, angle_error=np.arange(17) == 5)
    r = ocenc.parse_encoder_frame(enc)
    assert (r.parity_ok & ~r.angle_error).tolist() == p.decode_encoder_frame(enc).valid.tolist()
    np.testing.assert_array_equal(r.raw_counts & p.ANGLE_MASK, np.arange(17) * 963)
