"""Every component's YAML (conf/<group>/<name>.yaml) and its pydantic config class agree: one set of defaults.

A YAML key the class does not know would be a config error at run time; a value that differs from the class default
means two places claim to be the default (the YAML wins at run time, the class's docs and `orca list` say
otherwise).  So every YAML sets exactly the class's fields, to the class's defaults."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from orca.paths import conf_dir
from orca.pipeline.registry import get

GROUPS = {"source": "source", "retargeter": "retargeter", "sink": "sink", "recorder": "recorder", "viz": "recorder"}


def _yamls() -> list[tuple[str, Path]]:
    out = []
    for group, kind in GROUPS.items():
        for path in sorted((conf_dir() / group).glob("*.yaml")):
            data = OmegaConf.to_container(OmegaConf.load(path), resolve=False)
            if isinstance(data, dict) and data.get("type") not in (None, "none"):
                out.append((kind, path))
    return out


def _same(a, b) -> bool:
    if isinstance(a, float) or isinstance(b, float):
        try:
            return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-12)
        except (TypeError, ValueError):
            return False
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    return a == b


@pytest.mark.parametrize(("kind", "path"), _yamls(), ids=lambda v: v.stem if isinstance(v, Path) else v)
def test_yaml_and_config_class_agree(kind, path):
    data = OmegaConf.to_container(OmegaConf.load(path), resolve=False)
    cls = get(kind, str(data.pop("type")))
    fields = cls.Config.model_fields
    unknown = sorted(set(data) - set(fields))
    assert not unknown, f"{path.name}: keys {unknown} are not fields of {cls.Config.__name__}"
    missing = sorted(k for k, f in fields.items() if k not in data and f.is_required() is False and k != "rate_hz")
    assert not missing, f"{path.name}: fields {missing} of {cls.Config.__name__} are missing from the YAML"
    for key, value in data.items():
        field = fields[key]
        if field.is_required():
            continue
        default = field.get_default(call_default_factory=True)
        if hasattr(default, "model_dump"):
            default = default.model_dump()
        if isinstance(value, str) and "${" in value:
            continue  # an interpolation: resolved from the composed config at run time
        assert _same(value, default), (
            f"{path.name}: {key} is {value!r} in the YAML but {default!r} in {cls.Config.__name__}"
        )
