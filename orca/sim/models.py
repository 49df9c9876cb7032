"""Where the shipped hand models and scenes live (``models/`` in the repo, ``orca/_bundled/models`` in a wheel).

These are the paths other packages code against (retargeting loads the URDF, arm platforms attach the MJCF).
"""

from __future__ import annotations

from pathlib import Path

from orca.core.joints import SIDES, Side
from orca.errors import OrcaError
from orca.paths import models_dir


def _side(side: str) -> Side:
    if side not in SIDES:
        raise OrcaError(f"hand side must be 'right' or 'left', not {side!r}")
    return side


def _existing(path: Path) -> Path:
    if not path.is_file():
        raise OrcaError(f"model file {path} is missing: regenerate it with `python -m orca.sim.generate`")
    return path


def hand_urdf_path(side: Side = "right") -> Path:
    """The Orcahand v2 URDF for ``side`` (canonical joint names; palm, fingertip and joint-site links)."""
    return _existing(models_dir() / "urdf" / f"orcahand_{_side(side)}.urdf")


def hand_mjcf_path(side: Side = "right") -> Path:
    """The Orcahand v2 MJCF for ``side``: bodies, sites, primitive geoms and 17 position actuators."""
    return _existing(models_dir() / "mjcf" / f"orcahand_{_side(side)}.xml")


def hand_cad_urdf_path(side: Side = "right") -> Path:
    """The CAD Orcahand v2 URDF for ``side``: the same kinematics as :func:`hand_urdf_path`, the published meshes
    as visuals (``../meshes/<side>/``), the fitted primitives as collision shapes, inertias from the CAD."""
    return _existing(models_dir() / "urdf" / f"orcahand_{_side(side)}_cad.urdf")


def hand_cad_mjcf_path(side: Side = "right") -> Path:
    """The CAD Orcahand v2 MJCF for ``side``: mesh visuals, every collision set (``primitive`` on; switch with
    :func:`orca.sim.physics.load_model`'s ``collision=``), CAD inertias; joints, sites, actuators as
    :func:`hand_mjcf_path`."""
    return _existing(models_dir() / "mjcf" / f"orcahand_{_side(side)}_cad.xml")


def scene_path(name: str) -> Path:
    """A generated scene (``hand_right``, ``hand_left``, ``cube_right``...) under ``models/mjcf/scenes``."""
    path = models_dir() / "mjcf" / "scenes" / f"{name}.xml"
    if not path.is_file():
        have = sorted(p.stem for p in (models_dir() / "mjcf" / "scenes").glob("*.xml"))
        raise OrcaError(
            f"no scene '{name}': available scenes are {', '.join(have) or '(none)'}; "
            "regenerate with `python -m orca.sim.generate`"
        )
    return path
