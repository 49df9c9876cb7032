"""The MediaPipe hand model, assembled once at install time so teleop runs offline afterwards.

mediapipe 1.2.3 (the version orca pins) ships no model files, and orca downloads nothing at run time.  The
``mediapipe==0.10.14`` wheel on PyPI still carries the two hand networks as TFLite files; a Tasks
``hand_landmarker.task`` bundle is a zip of exactly those two files under the names the Tasks graph looks for.
``python -m orca.teleop.assets build`` fetches that wheel with pip (no install: ``--no-deps``, for a fixed
platform tag so every machine gets byte-identical files), checks each file's sha256, writes the bundle
deterministically (stored, fixed timestamps: same bytes everywhere) into the user cache, and checks the
bundle's sha256 too.  A user may point a source at their own model (``model_path=...``) verified by sha256.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

from orca.errors import OrcaError

WHEEL_REQUIREMENT = "mediapipe==0.10.14"
#: wheel member -> name inside the .task bundle, with the member's sha256
MEMBERS: dict[str, tuple[str, str]] = {
    "mediapipe/modules/palm_detection/palm_detection_full.tflite": (
        "hand_detector.tflite",
        "1b14e9422c6ad006cde6581a46c8b90dd573c07ab7f3934b5589e7cea3f89a54",
    ),
    "mediapipe/modules/hand_landmark/hand_landmark_full.tflite": (
        "hand_landmarks_detector.tflite",
        "11c272b891e1a99ab034208e23937a8008388cf11ed2a9d776ed3d01d0ba00e3",
    ),
}
#: sha256 of the bundle :func:`build` writes (deterministic, so the same on every machine)
TASK_SHA256 = "76839f622b2923ac8ee857300422283621490de0122425c2313ab8f040a7d100"
#: Google's published hand_landmarker.task (float16/1), accepted as a user-supplied model without a hash
GOOGLE_TASK_SHA256 = "fbc2a30080c3c557093b5ddfc334698132eb341044ccee322ccf8bcf3607cde1"
KNOWN_SHA256 = {TASK_SHA256: "orca-built bundle", GOOGLE_TASK_SHA256: "Google's hand_landmarker.task"}

TASK_NAME = "hand_landmarker.task"
BUILD_COMMAND = "python -m orca.teleop.assets build"
_ZIP_DATE = (1980, 1, 1, 0, 0, 0)


def cache_dir() -> Path:
    """``$ORCA_CACHE_DIR``, else ``$XDG_CACHE_HOME/orca``, else ``~/.cache/orca``."""
    if os.environ.get("ORCA_CACHE_DIR"):
        return Path(os.environ["ORCA_CACHE_DIR"]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base).expanduser() / "orca"


def default_model_path() -> Path:
    return cache_dir() / TASK_NAME


def sha256_of(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def _write_bundle(files: dict[str, bytes], out: Path) -> None:
    """A deterministic .task zip (stored, fixed dates, fixed order) written atomically."""
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=out.parent, prefix=".hand_landmarker.", suffix=".tmp")
    os.close(fd)
    try:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_STORED) as z:
            for name in sorted(files):
                info = zipfile.ZipInfo(name, _ZIP_DATE)
                info.compress_type = zipfile.ZIP_STORED
                info.external_attr = 0o644 << 16
                info.create_system = 3  # "Unix" on every OS, so the bytes (and the sha256) never vary
                z.writestr(info, files[name])
        digest = sha256_of(Path(tmp))
        if digest != TASK_SHA256:
            raise OrcaError(
                f"the assembled {TASK_NAME} has sha256 {digest}, expected {TASK_SHA256}: the bundle layout changed; "
                "report this as a bug"
            )
        os.chmod(tmp, 0o644)
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _extract(wheel: Path) -> dict[str, bytes]:
    files: dict[str, bytes] = {}
    try:
        with zipfile.ZipFile(wheel) as z:
            for member, (name, want) in MEMBERS.items():
                try:
                    data = z.read(member)
                except KeyError:
                    raise OrcaError(f"{wheel.name} has no {member}: pass the {WHEEL_REQUIREMENT} wheel") from None
                got = hashlib.sha256(data).hexdigest()
                if got != want:
                    raise OrcaError(f"{member} in {wheel.name} has sha256 {got}, expected {want}: use the PyPI wheel")
                files[name] = data
    except zipfile.BadZipFile:
        raise OrcaError(f"{wheel} is not a wheel (zip) file: pass the {WHEEL_REQUIREMENT} wheel") from None
    return files


def _download_wheel(dest: Path) -> Path:
    cmd = [
        sys.executable, "-m", "pip", "download", "--no-deps", "--only-binary=:all:",
        "--platform", "manylinux_2_17_x86_64", "--python-version", "3.12", "--implementation", "cp",
        "--dest", str(dest), WHEEL_REQUIREMENT,
    ]  # fmt: skip
    print(f"downloading {WHEEL_REQUIREMENT} (35.7 MB, not installed) to extract its hand models …", flush=True)
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)  # its failure is explained below
    except FileNotFoundError:
        raise OrcaError(f"cannot run {sys.executable} -m pip: install pip, or pass --wheel PATH") from None
    if proc.returncode != 0:
        last = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or ["(no output)"]
        raise OrcaError(
            f"pip could not download {WHEEL_REQUIREMENT} ({last[0]}): check the network or pass --wheel PATH to a "
            "downloaded wheel"
        )
    wheels = sorted(dest.glob("mediapipe-0.10.14-*.whl"))
    if not wheels:
        raise OrcaError(f"pip reported success but left no {WHEEL_REQUIREMENT} wheel in {dest}")
    return wheels[0]


def build(out: Path | None = None, *, wheel: Path | None = None, force: bool = False) -> Path:
    """Assemble ``hand_landmarker.task`` into ``out`` (default: the user cache); returns its path.

    Idempotent: an existing bundle with the right sha256 is kept (unless ``force``).  ``wheel`` is a
    ``mediapipe-0.10.14`` wheel already on disk (offline builds); otherwise pip downloads it to a temp folder.
    """
    out = Path(out) if out is not None else default_model_path()
    if out.is_file() and not force and sha256_of(out) == TASK_SHA256:
        return out
    if wheel is not None:
        files = _extract(Path(wheel))
    else:
        with tempfile.TemporaryDirectory(prefix="orca-mediapipe-") as tmp:
            files = _extract(_download_wheel(Path(tmp)))
    _write_bundle(files, out)
    return out


def resolve_model(path: str | os.PathLike[str] | None = None, sha256: str | None = None) -> Path:
    """The model file a MediaPipe source loads, verified; one-line :class:`OrcaError` naming the fix otherwise.

    ``path=None`` → the bundle built by ``python -m orca.teleop.assets build``.  A user path must match ``sha256``
    when given, else one of the known hashes (the orca bundle or Google's published ``hand_landmarker.task``).
    """
    if path is None or str(path) == "":
        p = default_model_path()
        if not p.is_file():
            raise OrcaError(f"the MediaPipe hand model is missing ({p}): run `{BUILD_COMMAND}` once (online)")
        digest = sha256_of(p)
        if digest != TASK_SHA256:
            raise OrcaError(f"{p} is damaged (sha256 {digest[:12]}…): run `{BUILD_COMMAND} --force`")
        return p
    p = Path(path).expanduser()
    if not p.is_file():
        raise OrcaError(
            f"model_path {p} does not exist: pass an existing .task file, or omit it and run `{BUILD_COMMAND}`"
        )
    digest = sha256_of(p)
    if sha256:
        if digest != sha256.lower():
            raise OrcaError(
                f"model_path {p} has sha256 {digest}, not the model_sha256 {sha256} you gave: check the file"
            )
    elif digest not in KNOWN_SHA256:
        raise OrcaError(f"model_path {p} has an unknown sha256 {digest}: pass model_sha256={digest} to trust this file")
    return p


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m orca.teleop.assets", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="cmd", required=True)
    b = sub.add_parser("build", help=f"assemble {TASK_NAME} into the user cache (downloads {WHEEL_REQUIREMENT})")
    b.add_argument("--wheel", type=Path, help="use this already-downloaded mediapipe 0.10.14 wheel (offline)")
    b.add_argument("--out", type=Path, help=f"write here instead of {default_model_path()}")
    b.add_argument("--force", action="store_true", help="rebuild even if a valid bundle exists")
    sub.add_parser("path", help="print where the bundle lives")
    sub.add_parser("verify", help="check the bundle's sha256")
    args = parser.parse_args(argv)
    try:
        if args.cmd == "build":
            p = build(args.out, wheel=args.wheel, force=args.force)
            print(f"{p} ready (sha256 {TASK_SHA256[:12]}…)")
        elif args.cmd == "path":
            print(default_model_path())
        else:
            print(f"{resolve_model()} ok")
    except OrcaError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
