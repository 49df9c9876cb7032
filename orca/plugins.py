"""Components from other packages: the ``orca.components`` entry-point group.

A plugin package adds a source (sink, retargeter, recorder, env) without editing orca by declaring, in its own
``pyproject.toml``::

    [project.entry-points."orca.components"]
    "source.myglove" = "my_glove.source:GloveSource"

The name is ``<kind>.<name>`` (kind: source, retargeter, sink, recorder, env) and the value names the component
class.  Once the package is installed, ``orca run source=myglove`` works: the registry loads the class on first
use, and the config group gets an option ``myglove`` whose defaults are the class's ``Config`` defaults (the same
single source of defaults a built-in component's YAML repeats).

This module sits at the bottom of the layers (it imports nothing from orca), so both ``orca.config`` and
``orca.pipeline.registry`` can ask it.  Nothing here runs unless a name is not one of orca's own, so the
built-in components and ``orca --help`` never pay for the entry-point scan.
"""

from __future__ import annotations

from typing import Any

GROUP = "orca.components"
#: the component kind each config group's options are (``viz`` is a second recorder slot)
GROUP_KINDS = {
    "source": "source",
    "retargeter": "retargeter",
    "sink": "sink",
    "recorder": "recorder",
    "viz": "recorder",
}


class PluginError(ImportError):
    """An ``orca.components`` entry point that is malformed or fails to load."""


def entry_points(kind: str) -> dict[str, Any]:
    """``{name: EntryPoint}`` of the installed ``orca.components`` entry points of ``kind``."""
    from importlib.metadata import entry_points as installed

    out: dict[str, Any] = {}
    for ep in installed(group=GROUP):
        k, sep, name = ep.name.partition(".")
        if sep and k == kind and name:
            out.setdefault(name, ep)  # the first distribution on sys.path wins, as for imports
    return out


def load(kind: str, name: str) -> type | None:
    """The class the entry point ``<kind>.<name>`` names, or None when no installed package declares it.

    Raises :class:`PluginError` (one line naming the entry point and the fix) when it cannot be imported or does
    not name a class."""
    ep = entry_points(kind).get(name)
    if ep is None:
        return None
    where = f"entry point '{ep.name} = {ep.value}' ({GROUP})"
    try:
        obj = ep.load()
    except Exception as e:  # noqa: BLE001 - a plugin's import may raise anything; it becomes one line naming it
        raise PluginError(f"{where} failed to import: {type(e).__name__}: {e}") from None
    if not isinstance(obj, type):
        raise PluginError(f"{where} must name the component class ('module:Class'), not {type(obj).__name__}")
    return obj
