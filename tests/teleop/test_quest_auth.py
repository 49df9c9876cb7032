"""Who may drive the hand through the Quest page: the session token, the Origin check, TLS off loopback."""

from __future__ import annotations

import asyncio
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import aiohttp
import pytest

from orca.errors import OrcaError
from orca.sources.quest import QuestSource
from orca.teleop.simulate import webxr_message

from .helpers import check_hand_frame, read_until

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def quest(ctx):
    src = QuestSource(QuestSource.Config(port=0, max_rate_hz=1000, show_url=False), ctx)
    src.start()
    yield src
    src.stop()


async def _ws_status(url: str, **headers: str) -> int:
    """The HTTP status a WebSocket upgrade to ``url`` gets (101 when it opens)."""
    async with aiohttp.ClientSession() as s:
        try:
            async with s.ws_connect(url, headers=headers) as ws:
                await ws.send_str(webxr_message(0.3))
                await asyncio.sleep(0.05)
                return 101
        except aiohttp.WSServerHandshakeError as e:
            return e.status


def test_the_websocket_needs_the_session_token(quest):
    base = quest.server.base_url.replace("http", "ws", 1) + "ws"
    assert "token=" in quest.url and len(quest.server.token) >= 16
    assert asyncio.run(_ws_status(base)) == 403
    assert asyncio.run(_ws_status(base + "?token=wrong")) == 403
    assert quest.stats()["refused_token"] == 2 and quest.stats().get("frames", 0) == 0
    assert asyncio.run(_ws_status(quest.ws_url)) == 101
    check_hand_frame(read_until(quest, 1)[0])


def test_a_page_from_another_origin_cannot_open_the_websocket(quest):
    own = quest.server.base_url.rstrip("/").replace("localhost", "127.0.0.1")
    url = quest.ws_url.replace("localhost", "127.0.0.1")
    assert asyncio.run(_ws_status(url, Origin="http://evil.example")) == 403
    assert asyncio.run(_ws_status(url, Origin="null")) == 403
    assert quest.stats()["refused_origin"] == 2
    assert asyncio.run(_ws_status(url, Origin=own)) == 101  # the page's own origin


def test_status_and_log_need_the_token_and_log_counters_stay_bounded(quest):
    async def go():
        async with aiohttp.ClientSession() as s:
            async with s.get(quest.server.base_url + "status") as r:
                assert r.status == 403
            async with s.post(quest.server.base_url + "log", json={"level": "error", "message": "x"}) as r:
                assert r.status == 403
            for i in range(300):
                async with s.post(quest.server.endpoint("log"), json={"level": f"lvl{i}", "message": "m"}) as r:
                    assert r.status == 204

    asyncio.run(go())
    s = quest.stats()
    assert s["client_other"] == 300
    assert len([k for k in s if k.startswith("client_")]) == 1  # not one counter per level name sent


def test_a_network_interface_without_tls_is_refused_unless_insecure(ctx):
    src = QuestSource(QuestSource.Config(host="0.0.0.0", port=0, show_url=False), ctx)
    with pytest.raises(OrcaError, match=r"source.host=0.0.0.0 without TLS.*source.certfile=.*source.insecure=true"):
        src.start()
    from orca.teleop._runtime import is_loopback
    from orca.teleop.quest_server import check_exposure

    assert is_loopback("127.0.0.1") and is_loopback("::1") and is_loopback("localhost") and is_loopback("127.3.0.1")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.5") and not is_loopback("example.local")
    check_exposure("0.0.0.0", tls=True, insecure=False)
    check_exposure("0.0.0.0", tls=False, insecure=True)


def _orca_quest(*args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "orca.cli", "quest", "--check", "--no-adb", "--duration", "0.5", *args],
                          env=env, capture_output=True, text=True, timeout=60)  # fmt: skip


def test_orca_quest_check_honours_source_overrides_and_prints_a_qr_code():
    p = _orca_quest("--port", "0", "source.token=fixed-token-42")
    assert p.returncode == 0, p.stderr
    assert re.search(r"open http://localhost:[1-9]\d*/\?token=fixed-token-42 in the Quest Browser", p.stderr), p.stderr
    assert "▄" in p.stderr or "█" in p.stderr  # the QR code of that URL
    bad = _orca_quest("--port", "0", "source.host=0.0.0.0")
    assert bad.returncode != 0 and "source.insecure=true" in bad.stderr and "Traceback" not in bad.stderr, bad.stderr
    hand = _orca_quest("--port", "0", "source.hand=middle")
    assert hand.returncode == 2 and "source.hand" in hand.stderr, hand.stderr


def test_orca_quest_prints_https_when_it_serves_tls(tmp_path):
    if shutil.which("openssl") is None:
        pytest.skip("openssl is not installed: cannot make a test certificate")
    cert, key = tmp_path / "cert.pem", tmp_path / "key.pem"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "1", "-subj", "/CN=localhost",
                    "-keyout", str(key), "-out", str(cert)], check=True, capture_output=True, timeout=60)  # fmt: skip
    p = _orca_quest("--port", "0", f"source.certfile={cert}", f"source.keyfile={key}")
    assert p.returncode == 0, p.stderr
    assert re.search(r"open https://localhost:[1-9]\d*/\?token=", p.stderr), p.stderr
    assert "http://localhost" not in p.stderr
