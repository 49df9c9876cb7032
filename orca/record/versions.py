"""Crash safety for a LeRobot dataset being written: the dataset folder is a symlink to one complete version.

LeRobot's v3 writer keeps parquet files open until ``finalize()`` (no footer: unreadable if the process dies),
writes new parquet/mp4 files straight into ``data/`` and ``videos/`` (which the loader reads whole) and rewrites
``info.json``/``stats.json``/``tasks.parquet`` in place.  A kill during an episode's save therefore used to leave a
folder that ``LeRobotDataset`` (and ``lerobot-train``) refused until the next ``orca record`` repaired it.

So the path the user names (``<root>``) is a relative symlink to ``<root>.versions/v<NNNNNN>``, a complete dataset
that nothing writes to.  Each episode is recorded and saved into the next version, made before the episode
starts as a clone of the current one (hard links for ``data/`` and ``videos/``, whose files LeRobot never writes
again once a resumed writer has moved on to new files; copies of ``meta/``, which it rewrites in place).  The
save is committed by fsyncing the new files and replacing the symlink (``rename(2)``: atomic), then the old
version is removed.  At every instant ``<root>`` is a finished dataset: the one before the save, or the one
after it.  A kill leaves an unfinished version beside it, which :meth:`DatasetVersions.recover` removes.

A dataset folder written before this (a plain directory, or a symlink made by the user) is adopted the same way:
cloned into the store, then the name is swapped for the symlink (``renameat2(RENAME_EXCHANGE)`` where the kernel
and filesystem have it, else two renames with a recovery rule for the instant between them).
"""

from __future__ import annotations

import ctypes
import os
import re
import shutil
from pathlib import Path

#: the version an adopted (pre-existing) dataset becomes; fresh datasets start at 1
ADOPTED = 0
_NAME = re.compile(r"^v(\d{6})$")
#: folders of a version whose files LeRobot never rewrites (a resumed writer starts new files): hard-linked
LINKED_DIRS = ("data", "videos")


def fsync_path(path: Path, *, directory: bool = False) -> None:
    """fsync a file or (``directory=True``) a folder's entries, best effort: a filesystem that cannot is skipped."""
    try:
        fd = os.open(path, os.O_RDONLY | (os.O_DIRECTORY if directory else 0))
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _exchange(a: Path, b: Path) -> bool:
    """Swap two names atomically (Linux ``renameat2(RENAME_EXCHANGE)``); False where unsupported."""
    try:
        fn = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    rc = fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange)
    return rc == 0


def clone(src: Path, dst: Path) -> None:
    """``dst`` = a copy of the dataset ``src``: hard links under :data:`LINKED_DIRS`, copies elsewhere (``meta/``),
    LeRobot's staging (``images/``) and encoder scratch (``tmp*/``) left out."""
    dst.mkdir(parents=True)
    for dirpath, dirnames, filenames in os.walk(src):
        rel = Path(dirpath).relative_to(src)
        if rel == Path("."):
            dirnames[:] = [d for d in dirnames if d != "images" and not d.startswith("tmp")]
        out = dst / rel
        out.mkdir(exist_ok=True)
        link = rel.parts[:1] and rel.parts[0] in LINKED_DIRS
        for name in filenames:
            s, d = Path(dirpath) / name, out / name
            if link:
                try:
                    os.link(s, d)
                    continue
                except OSError:
                    pass  # a filesystem without hard links: copy
            shutil.copy2(s, d)


def drop_scratch(version: Path) -> None:
    """Remove LeRobot's staging of the saved episode's frames (``images/``, encoded by now) and any encoder scratch
    folder (``tmp*/`` holding only .mp4): not part of a finished dataset."""
    shutil.rmtree(version / "images", ignore_errors=True)
    for scratch in version.glob("tmp*"):
        if scratch.is_dir() and all(p.is_file() and p.suffix == ".mp4" for p in scratch.iterdir()):
            shutil.rmtree(scratch, ignore_errors=True)


class DatasetVersions:
    """The versions of the dataset at ``root`` (see the module docstring)."""

    def __init__(self, root: Path | str) -> None:
        self.root = Path(root)
        self.store = self.root.parent / f"{self.root.name}.versions"

    # --- what is there ---------------------------------------------------------------------------------
    def _versions(self) -> dict[int, Path]:
        if not self.store.is_dir():
            return {}
        return {int(m.group(1)): p for p in self.store.iterdir() if (m := _NAME.match(p.name)) and p.is_dir()}

    def current(self) -> Path | None:
        """The committed version ``root`` points to (None: no dataset, or not one of ours)."""
        if not self.root.is_symlink():
            return None
        target = Path(os.readlink(self.root))
        if target.parent.name != self.store.name or not _NAME.match(target.name):
            return None
        path = self.store / target.name
        return path if path.is_dir() else None

    def is_dataset(self) -> bool:
        return (self.root / "meta" / "info.json").is_file()

    # --- the life of a save ----------------------------------------------------------------------------
    def recover(self) -> bool:
        """Remove what an interrupted episode or save left (unfinished versions, temporary links); True if any.
        Finishes an adoption cut between its two renames."""
        adopted = self.store / f"v{ADOPTED:06d}"
        if not os.path.lexists(self.root) and adopted.is_dir() and (adopted / "meta" / "info.json").is_file():
            self._point_to(adopted)  # the adoption's fallback died between moving the folder and linking it
        keep = self.current()
        undone = False
        for p in self._versions().values():
            if p != keep:
                shutil.rmtree(p, ignore_errors=True)
                undone = True
        for tmp in self.root.parent.glob(f".{self.root.name}.*.tmp"):
            if tmp.is_symlink() or tmp.is_file():
                tmp.unlink()
            else:
                shutil.rmtree(tmp, ignore_errors=True)
        if self.store.is_dir() and not any(self.store.iterdir()):
            self.store.rmdir()
        return undone

    def adopt(self) -> None:
        """Make a dataset that is not (yet) versioned a version: after this ``root`` is our symlink."""
        if self.current() is not None or not self.is_dataset():
            return
        version = self.store / f"v{ADOPTED:06d}"
        if version.exists():
            shutil.rmtree(version)
        clone(self.root.resolve(), version)
        self._sync_new(version)
        if self.root.is_symlink():  # the user's own link to a dataset elsewhere: theirs stays untouched
            self._point_to(version)
            return
        old = self.root.parent / f".{self.root.name}.adopted.tmp"
        link = self._make_link(version)
        if _exchange(link, self.root):  # root is our link, `link` holds the old folder: one atomic step
            fsync_path(self.root.parent, directory=True)
            shutil.rmtree(link, ignore_errors=True)
            return
        link.unlink()
        os.rename(self.root, old)  # a kill right here: recover() links v000000, which is complete
        self._point_to(version)
        shutil.rmtree(old, ignore_errors=True)

    def next(self) -> Path:
        """A new version to record the next episode into: a clone of the current one, or (no dataset yet) a name
        that does not exist, for ``LeRobotDataset.create``."""
        have = self._versions()
        path = self.store / f"v{max(have, default=ADOPTED) + 1:06d}"
        cur = self.current()
        self.store.mkdir(parents=True, exist_ok=True)
        if cur is not None:
            clone(cur, path)
        return path

    def commit(self, version: Path) -> None:
        """Make ``version`` durable, point ``root`` at it (the commit point: one rename), drop the older ones."""
        drop_scratch(version)
        self._sync_new(version)
        self._point_to(version)
        for p in self._versions().values():
            if p != version:
                shutil.rmtree(p, ignore_errors=True)

    def discard(self, version: Path | None) -> None:
        """Drop an uncommitted version (an episode that was not saved)."""
        if version is not None and version != self.current() and version.exists():
            shutil.rmtree(version, ignore_errors=True)
        if self.store.is_dir() and not any(self.store.iterdir()):
            self.store.rmdir()

    # --- helpers ---------------------------------------------------------------------------------------
    def _make_link(self, version: Path) -> Path:
        link = self.root.parent / f".{self.root.name}.link.tmp"
        if os.path.lexists(link):
            link.unlink()
        os.symlink(Path(self.store.name) / version.name, link)  # relative: the parent folder may move
        return link

    def _point_to(self, version: Path) -> None:
        os.replace(self._make_link(version), self.root)
        fsync_path(self.root.parent, directory=True)

    @staticmethod
    def _sync_new(version: Path) -> None:
        """fsync what this version wrote (its files with one link: new or copied; the linked ones were synced
        when their version was committed) and every folder of it."""
        for dirpath, _, filenames in os.walk(version):
            for name in filenames:
                p = Path(dirpath) / name
                try:
                    if p.stat().st_nlink == 1:
                        fsync_path(p)
                except OSError:
                    pass
            fsync_path(Path(dirpath), directory=True)
