"""A LeRobot dataset's episodes in Rerun: the 3D hand posed from ``observation.state`` and ``action`` beside the
cameras, on the dataset's ``frame_index`` and ``timestamp`` timelines (what ``lerobot-dataset-viz`` shows for
arms, with the Orcahand's own model).

The dataset is read with lerobot's own ``LeRobotDataset`` (the PyAV video backend), so every format lerobot
reads is viewable; joint names come from the dataset's features and must be the canonical ones.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from orca.core.joints import JOINT_INDEX
from orca.core.types import Image, Observation, OrcaJointPositions
from orca.errors import OrcaError


@dataclass
class ViewSummary:
    episodes: list[int]
    frames: int
    cameras: list[str]
    destination: str


def open_dataset(root: Path, repo_id: str | None = None) -> Any:
    import logging

    logging.getLogger("lerobot.utils.import_utils").setLevel(logging.ERROR)
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    if not (root / "meta" / "info.json").is_file():
        raise OrcaError(f"{root} is not a LeRobot dataset (no meta/info.json): pass a dataset root, e.g. "
                        "outputs/datasets/orca-cube")  # fmt: skip
    try:
        return LeRobotDataset(repo_id or f"local/{root.name}", root=root, video_backend="pyav")
    except Exception as e:  # noqa: BLE001 - lerobot raises many types for unreadable datasets
        raise OrcaError(f"cannot read the dataset at {root} ({type(e).__name__}: {e})") from None


def _joint_order(ds: Any) -> list[str]:
    from orca.schema.contract import ObservationContract

    names = list(ObservationContract.from_features(ds.meta.features, ds.fps).joint_names)
    bad = [n for n in names if n not in JOINT_INDEX]
    if bad:
        raise OrcaError(f"observation.state names {bad[:3]} are not Orcahand joints: this view needs an orca dataset")
    return names


def _image(cam: str, x: Any, t: float) -> Image:
    a = np.asarray(x)
    if a.ndim == 3 and a.shape[0] == 3 and a.shape[-1] != 3:  # lerobot gives CHW floats in [0, 1]
        a = a.transpose(1, 2, 0)
    if a.dtype != np.uint8:
        a = np.clip(a * 255.0 + 0.5, 0, 255).astype(np.uint8)
    return Image(cam, np.ascontiguousarray(a), time=t)


def log_dataset(ds: Any, rec: Any, episodes: Sequence[int] | None = None, side: str = "right",
                destination: str = "") -> ViewSummary:  # fmt: skip
    """Log ``episodes`` (default: all) of ``ds`` to the Rerun recording ``rec``; one entity tree per episode."""
    from orca.viz.rerun_log import RerunHand
    from orca.viz.scene import load_scene

    names = _joint_order(ds)
    cams = [k for k in ds.meta.features if k.startswith("observation.images.")]
    eps = list(range(ds.num_episodes)) if episodes is None else list(episodes)
    bad = [e for e in eps if not 0 <= e < ds.num_episodes]
    if bad:
        raise OrcaError(f"--episode {bad[0]}: the dataset has episodes 0..{ds.num_episodes - 1}")
    hand = RerunHand(rec, load_scene(side))
    hand.log_static()
    index = ds.meta.episodes
    frames = 0
    for e in eps:
        start, stop = int(index["dataset_from_index"][e]), int(index["dataset_to_index"][e])
        for i in range(start, stop):
            item = ds[i]
            t = float(item["timestamp"])
            rec.set_time("frame_index", sequence=int(item["frame_index"]))
            rec.set_time("timestamp", duration=t)
            rec.set_time("episode", sequence=e)
            state = OrcaJointPositions.from_dict(dict(zip(names, np.asarray(item["observation.state"], float).tolist(),
                                                          strict=True)), rom="clamp")  # fmt: skip
            action = None
            if "action" in item:
                action = OrcaJointPositions.from_dict(dict(zip(names, np.asarray(item["action"], float).tolist(),
                                                               strict=True)), rom="clamp")  # fmt: skip
            images = {c[len("observation.images."):]: _image(c[len("observation.images."):], item[c], float(i))
                      for c in cams}  # fmt: skip
            hand.value("dataset", Observation(state=state, action=action, images=images, time=t))
            frames += 1
    return ViewSummary(eps, frames, [c[len("observation.images.") :] for c in cams], destination)
