"""Config composition (Hydra) and validation (pydantic), with one-line errors.

Hydra composes ``conf/config.yaml`` with the user's overrides; every component's parameters are then validated
by its pydantic model.  Any mistake — an unknown option, an unknown key, a value of the wrong type — becomes a
:class:`~orca.errors.ConfigError` whose message names the key and the valid choices.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Mapping, Sequence
from typing import Any, cast

from orca.errors import ConfigError

#: config groups whose entry is a pipeline node, in the order they appear in messages
NODE_GROUPS: tuple[str, ...] = ("source", "retargeter", "sink", "recorder", "viz")


def group_options(group: str) -> list[str]:
    from orca.paths import conf_dir

    d = conf_dir() / group
    return sorted(p.stem for p in d.glob("*.yaml") if not p.stem.startswith("_")) if d.is_dir() else []


def plugin_node(group: str, name: str) -> dict[str, Any] | None:
    """The config node of option ``name`` of ``group`` that an installed plugin provides (an ``orca.components``
    entry point, see :mod:`orca.plugins`), or None when none does.

    A plugin ships no YAML: the node is ``type: <name>`` plus its ``Config`` class's defaults (``???`` for a field
    with none, which ``make_component`` reports as required), so its defaults live in one place."""
    from orca.plugins import GROUP_KINDS, PluginError, load

    kind = GROUP_KINDS.get(group)
    if kind is None:
        return None
    try:
        cls = load(kind, name)
    except PluginError as e:
        raise ConfigError(f"{group}={name}: {e}") from None
    if cls is None:
        return None
    fields = getattr(getattr(cls, "Config", None), "model_fields", None)
    if fields is None:
        raise ConfigError(f"{group}={name}: the plugin's {cls.__qualname__} has no pydantic Config: give it one "
                          "(subclass orca.pipeline.component.ComponentConfig)")  # fmt: skip
    from pydantic_core import to_jsonable_python

    node: dict[str, Any] = {"type": name}
    for key, field in fields.items():
        node[key] = "???" if field.is_required() else to_jsonable_python(field.get_default(call_default_factory=True))
    return node


def _offer_plugin(group: str, name: str) -> bool:
    """Make a plugin's option composable as ``group=name`` (Hydra's ConfigStore); False when no plugin has it."""
    node = plugin_node(group, name)
    if node is None:
        return False
    from hydra.core.config_store import ConfigStore

    ConfigStore.instance().store(group=group, name=name, node=node)
    return True


def _plugin_names(group: str) -> list[str]:
    from orca.plugins import GROUP_KINDS, entry_points

    kind = GROUP_KINDS.get(group)
    return sorted(entry_points(kind)) if kind else []


def groups() -> list[str]:
    from orca.paths import conf_dir

    return sorted(p.name for p in conf_dir().iterdir() if p.is_dir())


def compose(overrides: Sequence[str] = (), config_name: str = "config") -> Any:
    """The composed config (an OmegaConf DictConfig) for ``overrides`` such as ``["source=synthetic"]``."""
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    from orca.paths import conf_dir

    overrides = [_open_wiring(o) for o in overrides]
    _precheck(overrides)
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(conf_dir()), version_base=None, job_name="orca"):
            cfg = hydra_compose(config_name=config_name, overrides=overrides)
    except Exception as e:  # noqa: BLE001 - hydra raises several types; all become one line
        raise ConfigError(translate_hydra_error(e, overrides)) from None
    finally:
        GlobalHydra.instance().clear()
    for group in chosen_groups(overrides):
        cfg._set_flag(CHOSEN_FLAG + group, True)  # the composed values cannot tell a default from a choice
    return cfg


CHOSEN_FLAG = "orca_chosen_"


def chosen_groups(overrides: Sequence[str]) -> list[str]:
    """The config groups ``overrides`` pick an option of explicitly (``retargeter=keyvector``)."""
    known = set(groups())
    keys = [o.lstrip("+~").partition("=")[0] for o in overrides if "=" in o]
    return [k for k in keys if k in known]


def was_chosen(cfg: Any, group: str) -> bool:
    """Whether the user picked ``group=<option>`` when composing ``cfg`` (not only got the default)."""
    try:
        return bool(cfg._get_flag(CHOSEN_FLAG + group))
    except AttributeError:  # a plain mapping, not a composed config
        return False


def _open_wiring(override: str) -> str:
    """``pipeline.wiring={a.b: c.d}`` as Hydra can apply it: the default ``wiring: {}`` is a closed (struct) map."""
    key = override.lstrip("+~").partition("=")[0]
    if not override.startswith("~") and (key == "pipeline.wiring" or key.startswith("pipeline.wiring.")):
        return "++" + override.lstrip("+")
    return override


def _precheck(overrides: Sequence[str]) -> None:
    """Catch the common mistakes with a better message than Hydra's."""
    known = set(groups())
    for ov in overrides:
        key, sep, value = ov.lstrip("+~").partition("=")
        if not sep:
            raise ConfigError(f"'{ov}' is not an override: write key=value, e.g. source=synthetic")
        if key in known and value != "null" and "," not in value:
            options = group_options(key)
            if value not in options and not _offer_plugin(key, value):
                raise ConfigError(_unknown_option(key, value, [*options, *_plugin_names(key)]))
        elif key in known and "," in value:  # a sweep (-m source=a,b): Hydra names the unknown ones
            options = group_options(key)
            for v in value.split(","):
                if v.strip() not in options:
                    _offer_plugin(key, v.strip())


def _unknown_option(group: str, value: str, options: list[str]) -> str:
    close = difflib.get_close_matches(value, options, n=1)
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    return f"{group}={value}: no such option{hint}; choose one of {', '.join(options)}"


def translate_hydra_error(e: Exception, overrides: Sequence[str]) -> str:
    msg = str(e)
    m = re.search(r"Could not find '([\w/]+)/(\w+)'", msg)
    if m:
        group, value = m.group(1), m.group(2)
        return _unknown_option(group, value, group_options(group))
    m = re.search(r"Could not override '([\w.]+)'", msg) or re.search(r"Key '(\w+)' is not in struct", msg)
    if m:
        key = _first_unknown(m.group(1), overrides)
        parent, _, leaf = key.rpartition(".")
        valid = _valid_keys(parent, [o for o in overrides if o.lstrip("+~").partition("=")[0] != key])
        close = difflib.get_close_matches(leaf, valid, n=1)
        hint = f" (did you mean '{parent + '.' if parent else ''}{close[0]}'?)" if close else ""
        where = f"under {parent} " if parent else ""
        return f"{key}: unknown key{hint}; valid keys {where}are {', '.join(valid) or '(none)'}"
    first = msg.strip().splitlines()[0] if msg.strip() else type(e).__name__
    return f"bad override ({first}): write overrides as key=value, e.g. source=synthetic pipeline.rate_hz=50"


def _first_unknown(key: str, overrides: Sequence[str]) -> str:
    """The shortest prefix of ``key`` the config lacks: ``pipelin.rate_hz`` is wrong at ``pipelin``."""
    parts = key.split(".")
    for i in range(1, len(parts)):
        parent, leaf = ".".join(parts[: i - 1]), parts[i - 1]
        if leaf not in _valid_keys(parent, [o for o in overrides if o.lstrip("+~").partition("=")[0] != key]):
            return ".".join(parts[:i])
    return key


def _valid_keys(parent: str, overrides: Sequence[str]) -> list[str]:
    """Keys under ``parent`` in the config composed without the offending key overrides."""
    try:
        from omegaconf import OmegaConf

        safe = [o for o in overrides if "." not in o.partition("=")[0] and o.partition("=")[0] in groups()]
        cfg = compose(safe)
        node = OmegaConf.select(cfg, parent) if parent else cfg
        return sorted(node.keys()) if node is not None and hasattr(node, "keys") else []
    except Exception:  # noqa: BLE001 - only used to improve a message
        return []


def to_dict(node: Any) -> dict[str, Any]:
    from omegaconf import DictConfig, OmegaConf

    if node is None:
        return {}
    if isinstance(node, DictConfig):
        out = OmegaConf.to_container(node, resolve=True)
        assert isinstance(out, dict)
        return cast(dict[str, Any], out)  # a config node's keys are names
    if isinstance(node, Mapping):
        return dict(node)
    raise ConfigError(f"expected a mapping, got {type(node).__name__}")


def validation_message(prefix: str, err: Any, model: type | None = None) -> str:
    """One line from a pydantic ValidationError: the first problem, with its key and a fix."""
    first = err.errors()[0]
    loc = ".".join(str(p) for p in first.get("loc", ()))
    key = f"{prefix}.{loc}" if loc else prefix
    if first.get("type") == "extra_forbidden":
        fields = sorted(getattr(model, "model_fields", {}) or {}) if model is not None else []
        close = difflib.get_close_matches(str(first["loc"][-1]), fields, n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        return f"{key}: unknown key{hint}; valid keys are {', '.join(fields)}"
    value = first.get("input")
    shown = f" (got {value!r})" if not isinstance(value, (dict, list)) else ""
    more = len(err.errors()) - 1
    tail = f"; and {more} more problem{'s' if more > 1 else ''}" if more > 0 else ""
    return f"{key}: {first.get('msg', 'invalid value')}{shown}{tail}"


def validate_component_config(group: str, cls: type, params: Mapping[str, Any]) -> Any:
    """``cls.Config`` validated from ``params``, or a ConfigError naming ``group.key``."""
    from pydantic import ValidationError

    try:
        return cls.Config.model_validate(dict(params))  # type: ignore[attr-defined]
    except ValidationError as e:
        raise ConfigError(validation_message(group, e, cls.Config)) from None  # type: ignore[attr-defined]


def load_hand(cfg: Any) -> Any:
    """The validated :class:`~orca.core.hand_model.HandModel` of a composed config."""
    from pydantic import ValidationError

    from orca.core.hand_model import HandModel

    raw = to_dict(cfg.get("hand"))
    try:
        return HandModel.model_validate(raw)
    except ValidationError as e:
        raise ConfigError(validation_message("hand", e, HandModel)) from None
