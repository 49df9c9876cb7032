"""The joint-encoder anchors: which count each encoder read with its joint at a known angle, on disk.

Stored beside the motor calibration as ``<calibration>.encoders.yaml`` (temp file + fsync + replace, so it is
never half written)::

    format: 1
    side: right
    joints:                       # per joint: the anchor count and the angle it was taken at (rad)
      index_mcp: {count: 5123, angle: 1.7453}
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from orca.core.joints import JOINT_NAMES
from orca.errors import OrcaError
from orca.hardware.sensing import joint_encoders as je

FORMAT = 1


class EncoderCalibrationError(OrcaError):
    """An encoder anchor file that cannot be used."""


def encoder_calibration_path(calibration_path: Path | str) -> Path:
    path = Path(calibration_path)
    return path.with_name(f"{path.stem}.encoders.yaml")


@dataclass(frozen=True)
class EncoderCalibration:
    """Anchor counts and angles per joint (JOINT_NAMES order) and the side whose polarity applies."""

    side: str
    counts: np.ndarray
    angles: np.ndarray

    def __post_init__(self) -> None:
        je.polarity(self.side)  # raises for an unknown side
        if np.shape(self.counts) != (len(JOINT_NAMES),) or np.shape(self.angles) != (len(JOINT_NAMES),):
            raise EncoderCalibrationError("an encoder calibration needs one anchor per joint (17)")

    def to_rad(self, counts: np.ndarray) -> np.ndarray:
        return je.counts_to_rad(counts, self.counts, je.polarity(self.side), self.angles)

    def to_counts(self, q: np.ndarray) -> np.ndarray:
        return je.rad_to_counts(q, self.counts, je.polarity(self.side), self.angles)

    @classmethod
    def from_sample(cls, side: str, counts: np.ndarray, angles: np.ndarray) -> EncoderCalibration:
        return cls(side, np.asarray(counts, dtype=np.int64) % 16384, np.asarray(angles, dtype=np.float64))

    def save(self, path: Path | str) -> None:
        import yaml

        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        doc = {"format": FORMAT, "side": self.side,
               "joints": {j: {"count": int(c), "angle": round(float(a), 6)}
                          for j, c, a in zip(JOINT_NAMES, self.counts, self.angles, strict=True)}}  # fmt: skip
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
        try:
            with os.fdopen(fd, "w") as fh:
                yaml.safe_dump(doc, fh, sort_keys=False)
                fh.flush()
                os.fsync(fh.fileno())
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise

    @classmethod
    def load(cls, path: Path | str) -> EncoderCalibration:
        import yaml

        path = Path(path)
        try:
            doc = yaml.safe_load(path.read_text())
            joints = doc["joints"]
            counts = np.array([int(joints[j]["count"]) for j in JOINT_NAMES])
            angles = np.array([float(joints[j]["angle"]) for j in JOINT_NAMES])
            side = str(doc["side"])
            if int(doc.get("format", 0)) != FORMAT:
                raise ValueError(f"format {doc.get('format')} (this orca reads {FORMAT})")
        except FileNotFoundError:
            raise
        except Exception as e:  # noqa: BLE001 - any malformed file (YAML, keys, values) gets the same one-line error
            raise EncoderCalibrationError(
                f"the encoder anchors in {path} cannot be read ({type(e).__name__}: {e}): delete the file and "
                "re-anchor with hand.anchor_encoders() (OrcaHandTouch)"
            ) from None
        return cls(side, counts, angles)
