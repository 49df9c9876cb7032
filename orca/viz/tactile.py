"""The picture of a touch recording: each fingertip's normal force over time, as lines and as a heat strip.

``orca plot FILE.mcap`` draws it from a recording's ``orca.Tactile`` channel (``sink.tactile``: the real sensors or
the simulated ones), so a lab sees at a glance which finger touched, when and how hard.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from orca.core.joints import FINGERS
from orca.core.types import Tactile
from orca.errors import OrcaError

COLOURS = {"thumb": "#d62728", "index": "#ff7f0e", "middle": "#2ca02c", "ring": "#1f77b4", "pinky": "#9467bd"}


def read_tactile(path: Path, topic: str | None = None) -> tuple[np.ndarray, list[Tactile], str]:
    """``(times s from the first, readings, topic)`` of the first ``orca.Tactile`` channel (or ``topic``)."""
    from orca.schema.codec import BY_SCHEMA
    from orca.sources.replay import read_messages

    topics, _ = read_messages(path, "\0")  # topic names and schemas only
    names = [t for t, s in topics.items() if s == "orca.Tactile"]
    if topic is None:
        if not names:
            raise OrcaError(
                f"{path} has no fingertip forces (no orca.Tactile channel): record with a touch sink (sink=real_touch "
                "or sink.tactile=true) and recorder=mcap"
            )
        topic = names[0]
    elif topic not in names:
        raise OrcaError(f"{path} has no orca.Tactile channel '{topic}' (it has {', '.join(names) or 'none'})")
    _, msgs = read_messages(path, topic)
    codec = BY_SCHEMA["orca.Tactile"]
    readings = [codec.decode_bytes(m[2]) for m in msgs]
    t = np.array([m[1] for m in msgs], dtype=np.float64) * 1e-9
    return t - (t[0] if len(t) else 0.0), readings, topic


def tactile_figure(
    times: Sequence[float] | np.ndarray, readings: Sequence[Tactile], out: Path, title: str = ""
) -> Path:
    """Normal force (N) per finger over time: lines on top, a finger x time heat strip below."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not readings:
        raise OrcaError("no tactile readings to draw")
    t = np.asarray(times, dtype=np.float64)
    fz = np.array([r.normal for r in readings])  # (n, 5), NaN where a finger has no sensor
    fig, (ax, strip) = plt.subplots(2, 1, figsize=(8, 5), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    for i, f in enumerate(FINGERS):
        if np.isfinite(fz[:, i]).any():
            ax.plot(t, fz[:, i], color=COLOURS[f], label=f, lw=1.5)
    ax.set_ylabel("normal force fz (N)")
    ax.legend(loc="upper right", ncol=5, fontsize=8)
    ax.grid(alpha=0.3)
    ax.set_title(title or "fingertip forces")
    top = max(1.0, float(np.nanmax(fz)) if np.isfinite(fz).any() else 1.0)
    im = strip.imshow(np.nan_to_num(fz.T, nan=0.0), aspect="auto", cmap="magma", vmin=0, vmax=top,
                      extent=(float(t[0]), float(t[-1]) if len(t) > 1 else float(t[0]) + 1, len(FINGERS) - 0.5, -0.5),
                      interpolation="nearest")  # fmt: skip
    strip.set_yticks(range(len(FINGERS)), FINGERS)
    strip.set_xlabel("time (s)")
    fig.colorbar(im, ax=[ax, strip], label="N", fraction=0.03)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
