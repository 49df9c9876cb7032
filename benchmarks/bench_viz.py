"""Viewer and recorder cost on the loop, and MCAP size: a teleop-shaped pipeline with two 224² cameras.

source=synthetic (30 Hz HandFrames) -> retargeter=keyvector -> a mock hand sink that also publishes two cameras
at 30 Hz (a moving gradient, compressible like a rendered scene; defined here), at pipeline.rate_hz=100, run in
real time for ``--seconds``, once per configuration: nothing attached; the legacy JSON MCAP; the Foxglove MCAP;
the live Foxglove server with a WebSocket client subscribed to every channel; Rerun saving a .rrd; MCAP and
Foxglove together.  Prints loop rate, tick p99, jitter p99, overruns, the recorder's tap p99 and MB per minute.
Run: PYTHONPATH=. .venv/bin/python benchmarks/bench_viz.py [--seconds 10] (full run: about 2 min on 2 cores, one
round of the six configurations).  ``--smoke``: 0.5 s per configuration, the same code paths; the figures mean
nothing (the test suite runs it).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from _machine import machine, smoke_banner

from orca.core.types import Image, Observation
from orca.pipeline import make_component
from orca.pipeline.component import RunContext
from orca.pipeline.graph import build_graph
from orca.pipeline.scheduler import Scheduler
from orca.sinks.mock import MockSink


class CameraMockSink(MockSink):
    """The mock hand plus two cameras at 30 Hz, on their own ports and inside the observation (as sink=sim)."""

    CAMS = ("top", "wrist")

    def output_ports(self):
        return {"observation": Observation, **dict.fromkeys(self.CAMS, Image)}

    def start(self):
        super().start()
        yy, xx = np.mgrid[0:224, 0:224]
        self._base = np.stack([xx, yy, (xx + yy) // 2], axis=-1).astype(np.uint8)
        self._next = -1.0

    def step(self, inputs, t):
        out = dict(super().step(inputs, t) or {})
        obs = out.get("observation")
        if t >= self._next and obs is not None:
            self._next = t + 1 / 30
            shift = int(t * 60) % 224
            imgs = {c: Image(c, np.roll(self._base, shift + 50 * i, axis=1), time=t) for i, c in enumerate(self.CAMS)}
            out.update(imgs)
            out["observation"] = Observation(state=obs.state, action=obs.action, images=imgs, time=t)
        return out


CLIENT = """
import json, sys
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect
n = size = sub = 0
try:
    with connect(sys.argv[1], subprotocols=["foxglove.sdk.v1", "foxglove.websocket.v1"]) as ws:
        while True:
            msg = ws.recv()
            if isinstance(msg, str):
                m = json.loads(msg)
                if m.get("op") == "advertise":
                    subs = []
                    for c in m["channels"]:
                        sub += 1
                        subs.append({"id": sub, "channelId": c["id"]})
                    ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
            else:
                n += 1
                size += len(msg)
except ConnectionClosed:
    pass
print(n, size)
"""


def _client(port: int) -> subprocess.Popen:
    """A Foxglove client in a process of its own (as the app is), subscribed to every channel."""
    return subprocess.Popen([sys.executable, "-c", CLIENT, f"ws://127.0.0.1:{port}"], stdout=subprocess.PIPE, text=True)


def run(config: dict, seconds: float, tmp: Path) -> dict:
    from orca.core.hand_model import default_hand_model

    ctx = RunContext(hand=default_hand_model(), rate_hz=100, output_dir=tmp)
    nodes = {"source": make_component("source", {"type": "synthetic"}, ctx),
             "retargeter": make_component("retargeter", {"type": "keyvector"}, ctx)}  # fmt: skip
    sink = CameraMockSink(MockSink.Config(), ctx)
    sink.node_name = "sink"
    nodes["sink"] = sink
    for group in ("recorder", "viz"):
        if group in config:
            nodes[group] = make_component(group, config[group], ctx)
    graph = build_graph(nodes, rate_hz=100)
    sched = Scheduler(graph, 100)
    client: list[subprocess.Popen] = []
    if "viz" in config and config["viz"]["type"] == "foxglove":
        viz = nodes["viz"]
        orig = viz.start

        def start_and_connect():
            orig()
            client.append(_client(viz.port))

        viz.start = start_and_connect  # type: ignore[method-assign]
    r = sched.run(duration_s=seconds)
    counts = {}
    if client:
        out, _ = client[0].communicate(timeout=20)
        counts["messages"] = int(out.split()[0]) if out.strip() else 0
    size = sum(p.stat().st_size for p in tmp.rglob("*") if p.is_file())
    taps = [n for n in r.nodes if n.kind == "recorder"]
    return {"rate": r.rate_hz, "tick_p99": r.tick_p99_ms, "jitter_p99": r.jitter_p99_ms, "overruns": r.overruns,
            "tap_p99": max((n.p99_ms for n in taps), default=0.0),
            "cpu_pct": 100 * sum(n.extra.get("worker_cpu_s", 0.0) for n in taps) / max(r.duration_s, 1e-9),
            "mb_min": size / 1e6 / r.duration_s * 60,
            "client_msgs": counts.get("messages", 0)}  # fmt: skip


CONFIGS = {
    "nothing attached": {},
    "recorder=mcap format=json (before)": {"recorder": {"type": "mcap", "format": "json"}},
    "recorder=mcap (Foxglove schemas, after)": {"recorder": {"type": "mcap"}},
    "viz=foxglove + a subscribed client": {"viz": {"type": "foxglove", "port": 0}},
    "viz=rerun mode=save": {"viz": {"type": "rerun", "mode": "save"}},
    "recorder=mcap + viz=foxglove + client": {"recorder": {"type": "mcap"}, "viz": {"type": "foxglove", "port": 0}},
}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--only", default=None, help="substring of one configuration's name")
    ap.add_argument("--rounds", type=int, default=1, help="interleaved rounds; the table shows medians (min-max)")
    ap.add_argument("--smoke", action="store_true", help="0.5 s per configuration, 1 round; figures mean nothing")
    args = ap.parse_args()
    if args.smoke:
        smoke_banner()
        args.seconds, args.rounds = 0.5, 1
    print(f"machine: {machine()}")
    print(
        f"pipeline: synthetic 30 Hz -> keyvector -> mock hand + 2 cameras 224x224 @ 30 Hz, 100 Hz, "
        f"{args.seconds:g} s x {args.rounds} rounds\n"
    )
    print(
        "| attached | loop Hz | tick p99 ms | jitter p99 ms | overruns | tap p99 ms | writer/view CPU % of a core "
        "| MB/min | client msgs |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    names = [n for n in CONFIGS if not args.only or args.only in n]
    results: dict[str, list[dict]] = {n: [] for n in names}
    for _ in range(args.rounds):  # interleaved, so a burst of load elsewhere hits every configuration alike
        for name in names:
            with tempfile.TemporaryDirectory() as d:
                results[name].append(run(CONFIGS[name], args.seconds, Path(d)))

    def cell(rs: list[dict], key: str, fmt: str) -> str:
        v = sorted(r[key] for r in rs)
        med = v[len(v) // 2]
        return f"{med:{fmt}}" if len(v) == 1 else f"{med:{fmt}} ({v[0]:{fmt}}–{v[-1]:{fmt}})"

    for name in names:
        rs = results[name]
        print(f"| {name} | {cell(rs, 'rate', '.1f')} | {cell(rs, 'tick_p99', '.2f')} | "
              f"{cell(rs, 'jitter_p99', '.2f')} | "
              f"{cell(rs, 'overruns', 'd')} | {cell(rs, 'tap_p99', '.3f')} | {cell(rs, 'cpu_pct', '.1f')} | "
              f"{cell(rs, 'mb_min', '.1f')} | "
              f"{cell(rs, 'client_msgs', 'd') if rs[0]['client_msgs'] else ''} |", flush=True)  # fmt: skip


if __name__ == "__main__":
    main()
