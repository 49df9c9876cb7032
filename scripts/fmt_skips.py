"""List (or remove) the ``# fmt: skip`` comments that ``ruff format`` does not need.

A ``# fmt: skip`` keeps a hand-aligned statement as written.  Once the statement is what the formatter would write
anyway (the table was re-flowed, the line got shorter, the line length grew to 120), the comment only adds noise.
For each one, this script formats the file, drops that one comment and formats again: if nothing changes, the
comment is redundant.  Run it after merges, before ``ruff format``:

    python scripts/fmt_skips.py          # list the redundant ones (exit 1 if there are any)
    python scripts/fmt_skips.py --fix    # remove them (the rest of each file is left as it is)
"""

from __future__ import annotations

import argparse
import io
import re
import subprocess
import sys
import tokenize
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SKIP = re.compile(r"\s*#\s*fmt:\s*skip\b")


def ruff() -> str:
    exe = Path(sys.executable).with_name("ruff")
    return str(exe) if exe.exists() else "ruff"


def fmt(text: str, path: Path) -> str | None:
    """``ruff format`` of ``text`` as if it were ``path`` (its config applies); None when ruff cannot parse it."""
    proc = subprocess.run(
        [ruff(), "format", "--stdin-filename", str(path), "-"],
        input=text,
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=False,
    )
    return proc.stdout if proc.returncode == 0 else None


def skip_lines(text: str) -> list[int]:
    """0-based indices of the lines that end in a ``# fmt: skip`` comment (not the words inside a string)."""
    rows = [
        tok.start[0] - 1
        for tok in tokenize.generate_tokens(io.StringIO(text).readline)
        if tok.type == tokenize.COMMENT and SKIP.search(tok.string)
    ]
    return sorted(set(rows))


def without_skip(line: str) -> str:
    out = SKIP.sub("", line, count=1).rstrip()
    return out[:-1].rstrip() if out.endswith("#") else out  # other comments on the line stay


def redundant(path: Path, text: str) -> list[int]:
    """0-based indices, in ``text``, of the ``# fmt: skip`` lines whose statement formats the same without it."""
    base = fmt(text, path)
    if base is None:
        return []
    lines = base.split("\n")
    found = []
    for i in skip_lines(base):
        trial = "\n".join([*lines[:i], without_skip(lines[i]), *lines[i + 1 :]])
        if fmt(trial, path) == trial:
            found.append(lines[i])
    # the formatter keeps a skipped line verbatim: the k-th such text in the formatted file is the k-th in the file
    src = text.split("\n")
    rows = skip_lines(text)
    out, seen = [], {}
    for line in found:
        k = seen.get(line, 0)
        hits = [j for j in rows if src[j] == line]
        if k < len(hits):
            out.append(hits[k])
        seen[line] = k + 1
    return out


def files(paths: list[str]) -> list[Path]:
    """The Python files under ``paths`` that ruff sees (its excludes apply)."""
    proc = subprocess.run(
        [ruff(), "check", "--show-files", *paths], capture_output=True, text=True, cwd=ROOT, check=True
    )
    return sorted(Path(p) for p in proc.stdout.split() if p.endswith(".py"))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("paths", nargs="*", default=["."])
    parser.add_argument("--fix", action="store_true", help="remove the redundant comments")
    args = parser.parse_args(argv)
    total = kept = 0
    for path in files(args.paths):
        text = path.read_text()
        n = len(skip_lines(text)) if SKIP.search(text) else 0
        if not n:
            continue
        idx = redundant(path, text)
        total += n
        kept += n - len(idx)
        if not idx:
            continue
        lines = text.split("\n")
        for j in idx:
            print(f"{path.relative_to(ROOT) if path.is_absolute() else path}:{j + 1}: redundant `# fmt: skip`")
            lines[j] = without_skip(lines[j])
        if args.fix:
            path.write_text("\n".join(lines))
    print(
        f"{total} `# fmt: skip`: {total - kept} redundant ({'removed' if args.fix else 'listed'}), {kept} needed",
        file=sys.stderr,
    )
    return 0 if args.fix or kept == total else 1


if __name__ == "__main__":
    sys.exit(main())
