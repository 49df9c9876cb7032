"""``orca list``: every registered component with its config fields, and the YAML options of each group."""

from __future__ import annotations

from typing import Any

from orca.errors import ConfigError
from orca.pipeline.component import Kind


class _Required:
    """The default of a field that has none: ``orca list`` prints ``(required)``."""

    def __repr__(self) -> str:
        return "(required)"


REQUIRED = _Required()


def catalog(kind: str | None = None) -> dict[str, dict[str, Any]]:
    """``{kind: {name: {"class", "module", "fields": {field: (type, default, description)}}}}``."""
    from orca.pipeline import registry

    kinds = [Kind(kind)] if kind else list(Kind)
    out: dict[str, dict[str, Any]] = {}
    for k in kinds:
        entries = {}
        for name, cls in sorted(registry.scan(k).items()):
            config = getattr(cls, "Config", None)
            fields = {}
            for fname, f in (getattr(config, "model_fields", None) or {}).items():
                ann = getattr(f.annotation, "__name__", None) or str(f.annotation).replace("typing.", "")
                # a default_factory's value, not PydanticUndefined; REQUIRED where there is no default at all
                default = REQUIRED if f.is_required() else f.get_default(call_default_factory=True)
                fields[fname] = (ann, default, f.description or "")
            entries[name] = {"class": cls.__qualname__, "module": cls.__module__, "fields": fields,
                             "doc": (cls.__doc__ or "").strip().splitlines()[0] if cls.__doc__ else ""}  # fmt: skip
        out[k.value] = entries
    return out


def print_catalog(kind: str | None = None, console: Any = None) -> None:
    from rich.console import Console
    from rich.table import Table

    from orca.pipeline import registry

    if kind is not None and kind not in Kind._value2member_map_:
        raise ConfigError(f"unknown kind '{kind}': choose one of {', '.join(k.value for k in Kind)}")
    console = console or Console()
    for k, entries in catalog(kind).items():
        table = Table(title=f"{k}s", show_lines=False, title_justify="left")
        table.add_column("name", style="bold")
        table.add_column("what")
        table.add_column("config fields (type = default)")
        for name, info in entries.items():
            fields = "\n".join(f"{f}: {t} (required)" if d is REQUIRED else f"{f}: {t} = {d!r}"
                               for f, (t, d, _) in info["fields"].items())  # fmt: skip
            table.add_row(name, info["doc"], fields)
        console.print(table)
    broken = registry.import_errors()
    if broken:
        for module, err in broken.items():
            console.print(f"[yellow]could not load {module}: {err}[/yellow]")
