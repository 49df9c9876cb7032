"""The calibration file: motor limits found at the hard stops, written atomically after every step.

A calibration run may be interrupted at any point (unplug, Ctrl-C, overheating).  Every finished step is on disk
before the next one starts (temp file + fsync + ``os.replace``), so the file is always either the old or the new
complete version, never half written, and a new run resumes after the last finished step.

Format (YAML)::

    format: 1
    hand: orcahand_v2_dynamixel      # the hand model's name, family, side and version it belongs to
    family: dynamixel
    side: right
    version: v2
    updated: 2025-01-01T12:00:00
    steps_done: [1, 2, 3]
    motors:                           # per motor id, in the driver's continuous frame (rad)
      17: {lower: -0.8123, upper: 0.1931, homing_offset: 0}
    complete: false
    ratios: {thumb_cmc: 0.7383}       # motor rad per joint rad, once a joint has both limits
"""

from __future__ import annotations

import datetime as _dt
import math
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from orca.errors import OrcaError

FORMAT = 1


class CalibrationFileError(OrcaError):
    """A calibration file that cannot be used as it is."""


def orca_home() -> Path:
    return Path(os.environ.get("ORCA_HOME", Path.home() / ".orca")).expanduser()


def progress_path(path: Path | str) -> Path:
    """Where a calibration run keeps its finished steps while a complete calibration is still in ``path``:
    ``<name>.partial.yaml`` beside it, so an interrupted ``orca calibrate --force`` never replaces a working file
    with a half-finished one."""
    path = Path(path)
    return path.with_name(f"{path.stem}.partial{path.suffix or '.yaml'}")


def default_calibration_path(model: Any) -> Path:
    """Where a hand model's calibration lives unless told otherwise: ``$ORCA_HOME/calibration/<name>_<side>_<v>.yaml``."""
    return orca_home() / "calibration" / f"{model.name}_{model.side}_{model.version}.yaml"


@dataclass
class MotorLimits:
    lower: float | None = None
    upper: float | None = None
    #: Feetech: the Homing_Offset the limits were measured with (they are only valid with it)
    homing_offset: int | None = None

    @property
    def complete(self) -> bool:
        return self.lower is not None and self.upper is not None


@dataclass
class CalibrationData:
    hand: str
    family: str
    side: str
    version: str
    motors: dict[int, MotorLimits] = field(default_factory=dict)
    steps_done: list[int] = field(default_factory=list)
    complete: bool = False
    updated: str = ""
    #: motor rad per joint rad, per joint (derived from the limits and the ROM; written for people and old tools)
    ratios: dict[str, float] = field(default_factory=dict)

    @classmethod
    def for_model(cls, model: Any) -> CalibrationData:
        return cls(model.name, model.family, model.side, model.version)

    def matches(self, model: Any) -> str | None:
        """Why this calibration does not belong to ``model`` (None if it does)."""
        for key in ("family", "side", "version"):
            mine, theirs = getattr(self, key), getattr(model, key)
            if mine != theirs:
                return f"it was made for {key} {mine}, the hand model is {key} {theirs}"
        return None

    def limits(self, motor_id: int) -> MotorLimits:
        return self.motors.setdefault(motor_id, MotorLimits())

    def is_complete_for(self, motor_ids: list[int]) -> bool:
        return all(i in self.motors and self.motors[i].complete for i in motor_ids)

    # --- persistence -----------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        motors = {}
        for i in sorted(self.motors):
            m = self.motors[i]
            d: dict[str, Any] = {
                "lower": None if m.lower is None else round(float(m.lower), 6),
                "upper": None if m.upper is None else round(float(m.upper), 6),
            }
            if m.homing_offset is not None:
                d["homing_offset"] = int(m.homing_offset)
            motors[int(i)] = d
        return {
            "format": FORMAT, "hand": self.hand, "family": self.family, "side": self.side, "version": self.version,
            "updated": self.updated, "steps_done": sorted(set(int(s) for s in self.steps_done)),
            "motors": motors, "complete": bool(self.complete),
            **({"ratios": {j: round(float(r), 6) for j, r in self.ratios.items()}} if self.ratios else {}),
        }  # fmt: skip

    def save(self, path: Path | str) -> None:
        """Write atomically: a crash leaves the previous file, never a torn one."""
        import yaml

        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        self.updated = _dt.datetime.now().isoformat(timespec="seconds")
        text = "# orca hand calibration: written by `orca calibrate`; edit only if you know the limits\n"
        text += yaml.safe_dump(self.to_dict(), sort_keys=False)
        fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
        try:
            with os.fdopen(fd, "w") as f:
                f.write(text)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, path)
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise
        try:
            dfd = os.open(path.parent, os.O_RDONLY)
            try:
                os.fsync(dfd)
            finally:
                os.close(dfd)
        except OSError:
            pass

    @classmethod
    def load(cls, path: Path | str) -> CalibrationData:
        import yaml

        path = Path(path)
        fix = f"fix it, or delete {path} and run `orca calibrate` again"
        try:
            raw = yaml.safe_load(path.read_text())
        except FileNotFoundError:
            raise
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            where = f" (line {mark.line + 1})" if mark is not None else ""
            raise CalibrationFileError(f"calibration file {path} is not valid YAML{where}: {fix}") from None
        if not isinstance(raw, dict):
            raise CalibrationFileError(f"calibration file {path} does not hold a mapping: {fix}")
        if raw.get("format") != FORMAT:
            raise CalibrationFileError(
                f"calibration file {path} has format {raw.get('format')!r}, expected {FORMAT}: {fix}"
            )
        try:
            data = cls(
                hand=str(raw["hand"]), family=str(raw["family"]), side=str(raw["side"]), version=str(raw["version"]),
                steps_done=[int(s) for s in raw.get("steps_done") or []], complete=bool(raw.get("complete", False)),
                updated=str(raw.get("updated", "")),
                ratios={str(j): float(r) for j, r in (raw.get("ratios") or {}).items()},
            )  # fmt: skip
            for k, v in (raw.get("motors") or {}).items():
                lo, hi = v.get("lower"), v.get("upper")
                lim = MotorLimits(
                    None if lo is None else float(lo),
                    None if hi is None else float(hi),
                    None if v.get("homing_offset") is None else int(v["homing_offset"]),
                )
                for name, val in (("lower", lim.lower), ("upper", lim.upper)):
                    if val is not None and not math.isfinite(val):
                        raise ValueError(f"motor {k} {name} is not a finite number")
                if lim.complete and not lim.upper > lim.lower:  # type: ignore[operator]
                    raise ValueError(f"motor {k}: upper {lim.upper} must be above lower {lim.lower}")
                data.motors[int(k)] = lim
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise CalibrationFileError(f"calibration file {path} is malformed ({e}): {fix}") from None
        return data
