"""The plugin's feature keys: ``<joint>.pos`` for each Orcahand joint, as LeRobot's own robots name motors.

A bare joint name would collide with a camera of the same name: the simulated scene has a ``wrist`` camera and
the hand a ``wrist`` joint, and ``lerobot-record`` files a 3-d feature as an image and a float as state by name,
so one overwrote the other (a 16-d ``observation.state`` beside a 17-d ``action``).  Namespacing the joints keeps
every camera name free; the order stays orca's canonical joint order.
"""

from __future__ import annotations

from orca.core.joints import JOINT_NAMES

SUFFIX = ".pos"
#: the 17 action / state keys, in orca's joint order
JOINT_KEYS: tuple[str, ...] = tuple(f"{j}{SUFFIX}" for j in JOINT_NAMES)


def joint_of(key: str) -> str | None:
    """The joint a ``<joint>.pos`` key names, or None when it names none."""
    joint = key[: -len(SUFFIX)] if key.endswith(SUFFIX) else None
    return joint if joint in JOINT_NAMES else None
