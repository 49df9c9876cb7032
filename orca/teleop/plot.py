"""Pictures of the HandFrame convention (docs/img/teleop_handframe.png), drawn from real frames by orca's code.

``python -m orca.teleop.plot docs/img/teleop_handframe.png [--video clip.mp4]`` tracks one frame of the video
with the webcam/video pipeline's own tracker and conversion, and draws it in the wrist frame beside the
right/left convention.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from orca.teleop.mediapipe_hands import HAND_BONES

_FINGER_COLOURS = {"thumb": "#d62728", "index": "#ff7f0e", "middle": "#2ca02c", "ring": "#1f77b4", "pinky": "#9467bd"}
_FINGER_OF = {**dict.fromkeys(range(1, 5), "thumb"), **dict.fromkeys(range(5, 9), "index"),
              **dict.fromkeys(range(9, 13), "middle"), **dict.fromkeys(range(13, 17), "ring"),
              **dict.fromkeys(range(17, 21), "pinky")}  # fmt: skip


_PALM = {(0, 1), (0, 5), (0, 17), (5, 9), (9, 13), (13, 17)}


def _bone_colour(a: int, b: int) -> str:
    """Palm edges grey, finger bones in their finger's colour."""
    return "#777777" if (a, b) in _PALM else _FINGER_COLOURS[_FINGER_OF[b]]


def draw_hand(ax, lm: np.ndarray, dims: tuple[int, int] | None = None, axes_len: float = 0.04) -> None:
    """Bones, joints and the wrist-frame axes; 3D when ``dims`` is None, else that 2D projection (0=x, 1=y, 2=z)."""
    for a, b in HAND_BONES:
        pts = lm[[a, b]]
        c = _bone_colour(a, b)
        if dims is None:
            ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], color=c, lw=2)
        else:
            ax.plot(pts[:, dims[0]], pts[:, dims[1]], color=c, lw=2)
    if dims is None:
        ax.scatter(lm[:, 0], lm[:, 1], lm[:, 2], s=10, color="k")
    else:
        ax.scatter(lm[:, dims[0]], lm[:, dims[1]], s=10, color="k", zorder=3)
    names = "xyz"
    for i, col in enumerate(("#e41a1c", "#4daf4a", "#377eb8")):
        v = np.zeros(3)
        v[i] = axes_len
        if dims is None:
            ax.quiver(0, 0, 0, *v, color=col, lw=2.5, arrow_length_ratio=0.2)
            ax.text(*(v * 1.25), f"+{names[i]}", color=col, fontsize=11, weight="bold")
        elif i in dims:
            d = [v[dims[0]], v[dims[1]]]
            ax.annotate("", xy=d, xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color=col, lw=2.5))
            ax.text(d[0] * 1.2 + 0.003, d[1] * 1.2 + 0.003, f"+{names[i]}", color=col, fontsize=11, weight="bold")


def handframe_figure(out: Path, video: Path | None = None, frame_index: int = 120) -> Path:
    """Write the convention figure; with ``video``, panel 1 is a real tracked frame, else the synthetic hand."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from orca.teleop.landmarks import hand_frame
    from orca.teleop.simulate import mediapipe_local

    title = "synthetic right hand"
    lm = mediapipe_local(0.35)
    if video is not None and Path(video).is_file():
        import cv2

        from orca.teleop.assets import resolve_model
        from orca.teleop.mediapipe_hands import HandTracker

        cap = cv2.VideoCapture(str(video))
        cap.set(cv2.CAP_PROP_POS_FRAMES, frame_index)
        ok, bgr = cap.read()
        cap.release()
        tracker = HandTracker(resolve_model())
        try:
            dets = tracker.detect(bgr[:, :, ::-1], 0.0) if ok else []
        finally:
            tracker.close()
        if dets:
            f = hand_frame(dets[0].world, dets[0].handedness, source="video", source_time=0, receive_time=0)
            lm, title = f.landmarks, f"real right hand (video frame {frame_index}, MediaPipe → HandFrame)"
    right = hand_frame(mediapipe_local(0.15), "right", source="", source_time=0, receive_time=0).landmarks
    left = hand_frame(mediapipe_local(0.15) * [-1, 1, 1], "left", source="", source_time=0, receive_time=0).landmarks

    fig = plt.figure(figsize=(15, 5.2))
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    draw_hand(ax, lm)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.view_init(elev=25, azim=-60)
    lim = 0.1
    ax.set_xlim(-lim / 1.5, lim / 1.5)
    ax.set_ylim(0, 2 * lim)
    ax.set_zlim(-lim / 2, lim)
    for k, (pts, side) in enumerate(((right, "right"), (left, "left"))):
        a2 = fig.add_subplot(1, 3, 2 + k)
        draw_hand(a2, pts, dims=(0, 1))
        a2.set_aspect("equal")
        a2.set_xlim(-0.09, 0.09)
        a2.set_ylim(-0.02, 0.2)
        a2.grid(alpha=0.3)
        a2.set_xlabel("x (m)")
        a2.set_ylabel("y (m)")
        thumb = "thumb side" if side == "right" else "little-finger side"
        a2.set_title(f"{side} hand, seen from the palm side (+z towards you)\n+x = y × z points to the {thumb}",
                     fontsize=10)  # fmt: skip
    handles = [plt.Line2D([], [], color=c, lw=2, label=n) for n, c in _FINGER_COLOURS.items()]
    fig.legend(handles=handles, loc="lower center", ncol=5, frameon=False)
    fig.suptitle("orca HandFrame: 21 landmarks in metres, origin at the wrist, +y to the middle knuckle, "
                 "+z out of the palm", fontsize=12)  # fmt: skip
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m orca.teleop.plot", description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--video", type=Path, help="track a frame of this video for the 3D panel")
    ap.add_argument("--frame", type=int, default=120)
    args = ap.parse_args(argv)
    if args.video is not None and not args.video.is_file():  # never fall back to the synthetic hand unasked
        ap.error(f"--video {args.video}: no such file; pass the clip, e.g. tests/data/human_hand_video.mp4")
    print(handframe_figure(args.out, args.video, args.frame))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
