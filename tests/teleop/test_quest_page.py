"""The WebXR page itself, in headless Chromium: its script runs without errors and, with WebXR emulated by
Meta's IWER (a Quest 3 with tracked hands), streams telemetry that the host turns into HandFrames."""

from __future__ import annotations

import asyncio
import time

import numpy as np
import pytest

from orca.sources.quest import QuestSource

from .cdp import Browser
from .helpers import check_hand_frame, read_until, wait_for

IWER_SETUP = """
(function () {
  const device = new IWER.XRDevice(IWER.metaQuest3);
  device.installRuntime({ forceInstall: true });  // Chromium has a native navigator.xr (no device)
  device.primaryInputMode = 'hand';
  window.__iwer = device;
})();
"""


@pytest.fixture
def quest(ctx):
    src = QuestSource(QuestSource.Config(port=0), ctx)
    src.start()
    yield src
    src.stop()


def test_page_runs_without_errors_in_chromium(quest, chromium, tmp_path):
    async def go():
        async with Browser(chromium, tmp_path / "profile") as b:
            await b.open(quest.url)
            assert await b.eval("window.isSecureContext") is True  # localhost: WebXR allowed without a certificate
            assert await b.eval("typeof window.orcaStart") == "function"
            ok = await asyncio.to_thread(wait_for, lambda: quest.stats().get("hellos", 0) >= 1, 10)
            assert ok, "the page never said hello over the WebSocket"
            link = await b.eval("document.getElementById('st-link').textContent")
            return b.errors, link

    errors, link = asyncio.run(go())
    assert errors == []
    assert link == "connected"
    assert quest.stats().get("client_error", 0) == 0


NO_FILL_POSES = "delete window.XRFrame.prototype.fillPoses;"  # browsers without the batch call


async def _stream(chromium, profile, quest, iwer_js, batch: bool):
    """(page errors, the first five frames, frames the page sent, host wall time bracketing the stream)."""
    async with Browser(chromium, profile) as b:
        setup = iwer_js.read_text() + IWER_SETUP + ("" if batch else NO_FILL_POSES)
        await b.call("Page.addScriptToEvaluateOnNewDocument", source=setup)
        await b.open(quest.url)
        await asyncio.to_thread(wait_for, lambda: quest.stats().get("hellos", 0) >= 1, 10)
        assert await b.eval("window.orcaState.xrMode") in ("immersive-ar", "immersive-vr")
        assert await b.eval("typeof XRFrame.prototype.fillPoses === 'function'") is batch
        while quest.read() is not None:  # the previous session's last frame still waits in the latest-value slot
            pass
        started = time.time()
        await b.eval("document.getElementById('start').click()", user_gesture=True)
        frames = await asyncio.to_thread(read_until, quest, 5, 20)
        # stamped here, not after the browser's teardown (which takes seconds on a loaded CI machine)
        received = time.time()
        sent = await b.eval("window.orcaState.sent")
        return b.errors, frames, sent, (started, received)


def test_emulated_quest_streams_hands_to_the_host(quest, chromium, iwer_js, tmp_path):
    """Both ways the page reads joints (the batch fillPoses and per-joint getJointPose) give the same hand."""
    results = {}
    for batch in (True, False):
        errors, frames, sent, (started, received) = asyncio.run(
            _stream(chromium, tmp_path / f"profile{batch}", quest, iwer_js, batch)
        )
        assert errors == []
        assert len(frames) == 5 and sent >= 5
        for f in frames:
            check_hand_frame(f, source="quest", wrist_pose=True, now_wall=received)
            # the page's Date.now() mapped onto this host's clock: inside the window the stream ran in
            assert started - 0.5 < f.source_time < received + 0.5, (started, f.source_time, received)
        results[batch] = frames[-1]
    np.testing.assert_allclose(results[True].landmarks, results[False].landmarks, atol=1e-4)
    s = quest.stats()
    assert s.get("event_session_start") == 2
    assert results[False].epoch == results[True].epoch + 1  # the second XR session re-anchors consumers
    assert s["dropped"] == 0 and s.get("client_error", 0) == 0
