"""The registry of pluggable components: ``(kind, name) -> class``.

A component registers itself with :func:`register` when its module is imported.  Modules are found by
convention, so adding one is one file plus one YAML: the registry first imports ``<package>.<name>`` for the
kind's packages (fast path: ``source=webcam`` imports only ``orca.sources.webcam``), and scans every module of
those packages only to list or to suggest.  Component modules keep heavy imports (torch, mujoco, mediapipe)
inside functions, so a scan stays cheap.

Other packages add components through the ``orca.components`` entry-point group (:mod:`orca.plugins`); a name
that is none of orca's own modules is looked up there, so a plugin's source works as ``source=<name>`` without
editing orca.
"""

from __future__ import annotations

import difflib
import importlib
import pkgutil
from collections.abc import Callable
from typing import TypeVar

from orca.pipeline.component import Component, Kind

#: where each kind's modules live
PACKAGES: dict[Kind, tuple[str, ...]] = {
    Kind.SOURCE: ("orca.sources",),
    Kind.RETARGETER: ("orca.retarget",),
    Kind.SINK: ("orca.sinks",),
    Kind.ENV: ("orca.sim.envs", "orca.arm.envs"),
    Kind.RECORDER: ("orca.record", "orca.viz"),
}

_REGISTRY: dict[Kind, dict[str, type[Component]]] = {k: {} for k in Kind}
_SCANNED: set[Kind] = set()
_IMPORT_ERRORS: dict[str, str] = {}

C = TypeVar("C", bound=type)


class UnknownComponentError(LookupError):
    pass


def register(kind: Kind | str, name: str) -> Callable[[C], C]:
    """Class decorator: make ``cls`` available as ``kind=name`` in configs."""
    k = Kind(kind)

    def deco(cls: C) -> C:
        existing = _REGISTRY[k].get(name)
        if existing is not None and existing is not cls and existing.__qualname__ != cls.__qualname__:
            raise ValueError(f"{k.value} '{name}' is registered twice: by {existing.__module__} and {cls.__module__}")
        cls.name = name  # type: ignore[attr-defined]
        if k is not Kind.ENV:
            cls.kind = k  # type: ignore[attr-defined]
        _REGISTRY[k][name] = cls
        return cls

    return deco


def _try_import(module: str) -> bool:
    try:
        importlib.import_module(module)
        return True
    except ModuleNotFoundError as e:
        if e.name and (module == e.name or module.startswith(e.name + ".")):
            return False  # the module (or its package) does not exist: not an error, just not there
        _IMPORT_ERRORS[module] = f"{type(e).__name__}: {e}"
        return False
    except Exception as e:  # noqa: BLE001 - a broken component must not hide the others (reported on lookup)
        _IMPORT_ERRORS[module] = f"{type(e).__name__}: {e}"
        return False


def _from_plugin(k: Kind, name: str) -> bool:
    """Register the ``orca.components`` entry point ``<kind>.<name>`` if an installed package declares one."""
    from orca.plugins import PluginError, load

    try:
        cls = load(k.value, name)
    except PluginError as e:
        _IMPORT_ERRORS[f"entry point {k.value}.{name}"] = str(e)
        return False
    if cls is None:
        return False
    if _REGISTRY[k].get(name) is not cls:  # the class may have registered itself on import (``@register``)
        if not issubclass(cls, Component):
            _IMPORT_ERRORS[f"entry point {k.value}.{name}"] = (
                f"{cls.__module__}.{cls.__qualname__} is not an orca component: subclass one of "
                "orca.pipeline.component's Source, Retargeter, Sink or Recorder"
            )
            return False
        register(k, name)(cls)
    return True


def scan(kind: Kind | str) -> dict[str, type[Component]]:
    """Import every module of ``kind``'s packages, load its plugins' entry points, and return the registered
    components by name."""
    from orca.plugins import entry_points

    k = Kind(kind)
    if k not in _SCANNED:
        for package in PACKAGES[k]:
            try:
                pkg = importlib.import_module(package)
            except ModuleNotFoundError:
                continue
            for info in pkgutil.iter_modules(pkg.__path__, package + "."):
                if not info.name.rsplit(".", 1)[-1].startswith("_"):
                    _try_import(info.name)
        for name in entry_points(k.value):
            if name not in _REGISTRY[k]:
                _from_plugin(k, name)
        _SCANNED.add(k)
    return dict(_REGISTRY[k])


def get(kind: Kind | str, name: str) -> type[Component]:
    """The class registered as ``kind=name``; a one-line error naming the valid choices otherwise."""
    k = Kind(kind)
    if name not in _REGISTRY[k]:
        for package in PACKAGES[k]:
            module = f"{package}.{name}"
            if _try_import(module) and name in _REGISTRY[k]:
                break
    if name not in _REGISTRY[k]:
        _from_plugin(k, name)
    if name not in _REGISTRY[k]:
        known = scan(k)
        if name in known:
            return known[name]
        plugin_error = _IMPORT_ERRORS.get(f"entry point {k.value}.{name}")
        if plugin_error:
            raise UnknownComponentError(f"{k.value} '{name}': {plugin_error}")
        broken = [f"{m} ({err})" for m, err in _IMPORT_ERRORS.items() if m.rsplit(".", 1)[-1] == name]
        if broken:
            raise UnknownComponentError(f"{k.value} '{name}' failed to import: {broken[0]}")
        close = difflib.get_close_matches(name, list(known), n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        raise UnknownComponentError(
            f"unknown {k.value} '{name}'{hint}: choose one of {', '.join(sorted(known)) or '(none registered)'}"
        )
    return _REGISTRY[k][name]


def import_errors() -> dict[str, str]:
    return dict(_IMPORT_ERRORS)
