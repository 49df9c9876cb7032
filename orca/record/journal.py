"""The per-episode journal of earlier orca releases: rolls back a save they left interrupted.

The recorder now saves each episode into a new version of the dataset and swaps a symlink
(:mod:`orca.record.versions`), which keeps the dataset loadable at every instant; this module stays so that a
dataset folder an older release left mid-save is rolled back before it is adopted.  How that release worked:

LeRobot's v3 writer keeps parquet files open until ``finalize()`` (no footer, so unreadable if the process dies)
and rewrites ``info.json``/``stats.json``/``tasks.parquet`` in place.  The recorder therefore finalizes after every
episode, and wraps each save in a journal:

1. :meth:`EpisodeJournal.begin` writes ``.orca-journal.json`` (atomically) listing every file of the dataset and
   keeps a copy of the few files LeRobot rewrites in place;
2. LeRobot saves the episode (new parquet/mp4 files only, because a resumed writer always starts new files);
3. :meth:`EpisodeJournal.commit` syncs the new files and removes the journal: that unlink is the commit point.

If the process dies anywhere in between, the next run finds the journal and :func:`recover` rolls the dataset back
to the last committed episode: the files the failed save created are removed and the rewritten ones restored.  A
crash mid-episode (before any save) leaves only LeRobot's temporary PNG frames, which are removed too.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

from orca.record.versions import fsync_path

JOURNAL_NAME = ".orca-journal.json"
BACKUP_DIR = ".orca-journal"
#: files LeRobot rewrites in place when an episode is saved
REWRITTEN = ("meta/info.json", "meta/stats.json", "meta/tasks.parquet")
#: LeRobot's staging folder for an episode's frames before they are encoded
STAGING_DIR = "images"


def _files(root: Path) -> list[str]:
    out = []
    for p in root.rglob("*"):
        rel = p.relative_to(root).as_posix()
        if rel.startswith((BACKUP_DIR, JOURNAL_NAME, STAGING_DIR + "/")) or _is_temp(rel):
            continue
        if p.is_file():
            out.append(rel)
    return sorted(out)


def _is_temp(rel: str) -> bool:
    """LeRobot's encoder scratch space: ``<root>/tmpXXXXXXXX/`` (``tempfile.mkdtemp(dir=root)``)."""
    top = rel.split("/", 1)[0]
    return top.startswith("tmp") and "/" in rel


def _atomic_write_json(path: Path, data: object) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w") as f:
        json.dump(data, f)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    fsync_path(path.parent, directory=True)


class EpisodeJournal:
    """Begin / commit / roll back the save of one episode into the dataset at ``root``."""

    def __init__(self, root: Path | str) -> None:
        self.root = Path(root)
        self.path = self.root / JOURNAL_NAME
        self.backup = self.root / BACKUP_DIR

    @property
    def pending(self) -> bool:
        return self.path.exists()

    def begin(self) -> None:
        if self.pending:
            recover(self.root)
        if self.backup.exists():
            shutil.rmtree(self.backup)
        self.backup.mkdir(parents=True)
        saved = []
        for rel in REWRITTEN:
            src = self.root / rel
            if src.is_file():
                dst = self.backup / rel
                dst.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(src, dst)
                saved.append(rel)
        _atomic_write_json(self.path, {"files": _files(self.root), "saved": saved})

    def commit(self) -> None:
        """Make the save durable, then drop the journal (the commit point) and the backups."""
        state = json.loads(self.path.read_text())
        before = set(state["files"])
        for rel in _files(self.root):
            if rel not in before or rel in REWRITTEN:
                fsync_path(self.root / rel)
        for d in {(self.root / rel).parent for rel in _files(self.root)}:
            fsync_path(d, directory=True)
        self.path.unlink()
        fsync_path(self.root, directory=True)
        shutil.rmtree(self.backup, ignore_errors=True)

    def rollback(self) -> None:
        recover(self.root)


def recover(root: Path | str) -> bool:
    """Undo an interrupted save and drop staged frames of an unfinished episode; True if anything was undone."""
    root = Path(root)
    journal = root / JOURNAL_NAME
    undone = False
    if journal.exists():
        try:
            state = json.loads(journal.read_text())
        except (OSError, ValueError):
            state = None  # the journal itself was being written: nothing after it happened
        if state is not None:
            before = set(state["files"])
            for rel in _files(root):
                if rel not in before:
                    (root / rel).unlink()
            backup = root / BACKUP_DIR
            for rel in state.get("saved", []):
                src = backup / rel
                if src.is_file():
                    os.replace(src, root / rel)
            for rel in REWRITTEN:
                if rel not in state.get("saved", []) and rel not in before and (root / rel).exists():
                    (root / rel).unlink()
            _prune_empty_dirs(root)
        journal.unlink()
        undone = True
    shutil.rmtree(root / BACKUP_DIR, ignore_errors=True)
    for tmp in root.glob(JOURNAL_NAME + ".tmp"):
        tmp.unlink()
    staging = root / STAGING_DIR
    if staging.exists():
        shutil.rmtree(staging)
        undone = True
    for scratch in root.glob("tmp*"):
        if scratch.is_dir() and all(p.is_file() and p.suffix == ".mp4" for p in scratch.iterdir()):
            shutil.rmtree(scratch)
            undone = True
    return undone


def _prune_empty_dirs(root: Path) -> None:
    for d in sorted((p for p in root.rglob("*") if p.is_dir()), key=lambda p: len(p.parts), reverse=True):
        if not any(d.iterdir()):
            d.rmdir()
