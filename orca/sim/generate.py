"""Regenerate every file in ``models/`` (hand URDF + MJCF for both sides, and the env scenes) from the description.

python -m orca.sim.generate           # write models/
python -m orca.sim.generate --check   # exit 1 if a committed file differs from what the description gives
python -m orca.sim.generate --meshes PATH   # first rederive models/meshes/ from the published CAD (the `cad`
                                            # extra), then write models/ (PATH: an orcahand_description checkout)
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from orca.core.joints import SIDES


def _write_text(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def generate(out: Path) -> list[Path]:
    """Write all generated model files under ``out`` (a ``models/`` folder); returns the paths written."""
    from orca.sim.description import cad_description, hand_description
    from orca.sim.mjcf_writer import hand_root, meshdir, to_xml
    from orca.sim.urdf_writer import write_urdf

    written: list[Path] = []
    for side in SIDES:
        desc = hand_description(side)
        urdf = out / "urdf" / f"orcahand_{side}.urdf"
        write_urdf(desc, urdf)
        mjcf = out / "mjcf" / f"orcahand_{side}.xml"
        _write_text(mjcf, to_xml(hand_root(desc)))
        written += [urdf, mjcf]
        cad = cad_description(side)
        urdf = out / "urdf" / f"orcahand_{side}_cad.urdf"
        write_urdf(cad_description(side, "primitive"), urdf)  # URDF: one collision set, the fitted primitives
        mjcf = out / "mjcf" / f"orcahand_{side}_cad.xml"
        _write_text(mjcf, to_xml(hand_root(cad), meshdir(cad, 0)))
        written += [urdf, mjcf]
    try:
        from orca.sim.scenes import write_scenes
    except ImportError:  # scenes are optional while the package is being assembled
        return written
    written += write_scenes(out)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--check", action="store_true", help="compare with the committed files instead of writing")
    parser.add_argument("--out", type=Path, default=None, help="models folder (default: the package's models/)")
    parser.add_argument(
        "--meshes",
        type=Path,
        default=None,
        metavar="PATH",
        help="rederive models/meshes/ (visual meshes, collision sets, inertias, fit) from the CAD in "
        "an orcahand_description checkout first (needs the `cad` extra)",
    )
    args = parser.parse_args(argv)
    from orca.paths import models_dir

    target = args.out or models_dir()
    if args.meshes is not None:
        if args.check:
            parser.error("--meshes and --check exclude each other")
        from orca.errors import OrcaError
        from orca.sim import cad

        try:
            data = cad.derive(args.meshes, models_dir())
        except OrcaError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
        doc = Path(__file__).resolve().parents[2] / "docs" / "sim.md"
        if cad.update_docs(doc, data):
            print(f"fit table written to {doc}")
        from orca.sim.description import cad_data, cad_description

        cad_data.cache_clear()
        cad_description.cache_clear()
    if not args.check:
        for p in generate(target):
            print(p)
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        fresh = generate(Path(tmp))
        stale = []
        for p in fresh:
            committed = target / p.relative_to(tmp)
            if not committed.is_file() or committed.read_bytes() != p.read_bytes():
                stale.append(str(committed))
    if stale:
        print("out of date (run `python -m orca.sim.generate`): " + ", ".join(stale), file=sys.stderr)
        return 1
    print("models/ is up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
