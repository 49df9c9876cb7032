"""The one joint order and the one set of names used everywhere in orca.

Canonical names follow orca_core v2 (``thumb_dip`` is the thumb's distal joint; v1's ``thumb_pip`` naming is gone).
Every array of joint values in orca, from a retargeter's output to a dataset's ``observation.state``, uses
:data:`JOINT_NAMES` order unless it carries its own explicit order.  Model files (URDF, MJCF) use exactly these
names for their joints, and the keypoint/site names below for palm, fingertip and joint frames.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Final, Literal

Side = Literal["right", "left"]
SIDES: Final[tuple[Side, ...]] = ("right", "left")

FINGERS: Final[tuple[str, ...]] = ("thumb", "index", "middle", "ring", "pinky")

#: The 17 joints in canonical order (wrist, thumb ×4, then abd/mcp/pip for each finger).
JOINT_NAMES: Final[tuple[str, ...]] = (
    "wrist",
    "thumb_cmc", "thumb_abd", "thumb_mcp", "thumb_dip",
    "index_abd", "index_mcp", "index_pip",
    "middle_abd", "middle_mcp", "middle_pip",
    "ring_abd", "ring_mcp", "ring_pip",
    "pinky_abd", "pinky_mcp", "pinky_pip",
)  # fmt: skip
NUM_JOINTS: Final[int] = len(JOINT_NAMES)
JOINT_INDEX: Final[dict[str, int]] = {name: i for i, name in enumerate(JOINT_NAMES)}

#: Joints of each finger, proximal to distal.
FINGER_JOINTS: Final[dict[str, tuple[str, ...]]] = {
    finger: tuple(j for j in JOINT_NAMES if j.startswith(finger + "_")) for finger in FINGERS
}

#: Frames every hand model provides (as URDF links and MJCF sites), for retargeting and metrics.
PALM_SITE: Final[str] = "palm"
TIP_SITES: Final[dict[str, str]] = {finger: f"{finger}_tip" for finger in FINGERS}
JOINT_SITES: Final[dict[str, str]] = {joint: f"{joint}_site" for joint in JOINT_NAMES}


def unknown_joints(names: Iterable[str]) -> list[str]:
    """Names in ``names`` that are not canonical joints (order kept)."""
    return [n for n in names if n not in JOINT_INDEX]


def unknown_joint_message(bad: list[str]) -> str:
    """One-line error for unknown joint names, listing what is valid."""
    import difflib

    hints = []
    for name in bad:
        close = difflib.get_close_matches(str(name), JOINT_NAMES, n=1)
        hints.append(f"'{name}'" + (f" (did you mean '{close[0]}'?)" if close else ""))
    return f"unknown joint {', '.join(hints)}: valid joints are {', '.join(JOINT_NAMES)}"
