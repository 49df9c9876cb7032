"""A table of bad configs and the one-line message each gets."""

import pytest

from orca.config import compose
from orca.errors import ConfigError, OrcaError
from orca.pipeline import build_pipeline

BAD = [
    (["source=quets"], "source=quets: no such option (did you mean 'quest'?); choose one of"),
    (["sink=simm"], "sink=simm: no such option"),
    (["source=poses", "source.rate_hz=abc"], "source.rate_hz: Input should be a valid number"),
    (["source=poses", "source.rate_hz=-3"], "source.rate_hz: Input should be greater than 0 (got -3)"),
    (
        ["source=poses", "source.sequence=[fist,wave]"],
        "source.sequence: unknown pose 'wave'; the hand model knows neutral",
    ),
    (["source=poses", "source.sequnce=[fist]"], "source.sequnce: unknown key (did you mean 'source.sequence'?)"),
    (["sink=mock", "sink.tau_s=-1"], "sink.tau_s: Input should be greater than or equal to 0"),
    (["hand.side=middle"], "hand.side: Input should be 'right' or 'left'"),
    (["hand.rom_deg.wrist=[40,-40]"], "hand: Value error, rom_deg.wrist = [40.0, -40.0]: the upper bound"),
    (["pipeline.rate_hz=0"], "pipeline.rate_hz: must be positive"),
    (["pipeline.rate_hz=abc"], "pipeline.rate_hz: Input should be a valid number"),
    (["pipeline.duration_s=abc"], "pipeline.duration_s: Input should be a valid number"),
    (["pipeline.duration_s=-1"], "pipeline.duration_s: must be positive, or null for no bound (got -1)"),
    (["pipeline.max_ticks=1.5"], "pipeline.max_ticks: Input should be a valid integer"),
    (["pipeline.deterministic=maybe"], "pipeline.deterministic: Input should be a valid boolean"),
    (["seed=abc"], "seed: must be an integer (got 'abc')"),
    (["pipelin.rate_hz=5"], "pipelin: unknown key (did you mean 'pipeline'?); valid keys are"),
    (
        ["source=poses", "sink=mock", "pipeline.wiring={sink.command: nowhere.joints}"],
        "pipeline.wiring entry 'sink.command: nowhere.joints'",
    ),
    (
        ["source=synthetic", "retargeter=none", "sink=mock"],
        "sink 'mock' needs OrcaJointPositions but source 'synthetic' gives HandFrame: add retargeter=keyvector",
    ),
    (["source=poses", "source.rate_hz=500"], "source 'poses' asks for 500 Hz but the pipeline ticks at 100 Hz"),
    (["source=replay"], "source.path is required: set source.path=<value>"),
    (["source=replay", "source.path=/nope.mcap"], "source.path: no such file /nope.mcap"),
    (["sourc=poses"], "sourc: unknown key (did you mean 'source'?); valid keys are"),
    (["justaword"], "'justaword' is not an override: write key=value"),
]


@pytest.mark.parametrize(("overrides", "message"), BAD)
def test_bad_config_gets_one_line_naming_the_key(overrides, message):
    with pytest.raises(OrcaError) as e:
        build_pipeline(compose(overrides))
    text = str(e.value)
    assert message in text
    assert "\n" not in text


def test_good_config_composes_every_group_option():
    from orca.config import group_options

    for opt in group_options("hand"):
        assert compose([f"hand={opt}"]).hand.family == opt
    cfg = compose(["hand.side=left", "pipeline.rate_hz=50"])
    assert cfg.hand.side == "left" and cfg.pipeline.rate_hz == 50
    p = build_pipeline(cfg)
    assert p.context.hand.side == "left" and p.rate_hz == 50


def test_config_error_is_a_config_error():
    with pytest.raises(ConfigError):
        compose(["source=quets"])


def test_wiring_override_applies_as_the_graph_error_suggests():
    """`pipeline.wiring='{sink.command: source.joints}'` (what GraphError tells the user to write) composes and wires."""
    cfg = compose(["source=poses", "sink=mock", "pipeline.wiring={sink.command: source.joints}"])
    assert dict(cfg.pipeline.wiring) == {"sink.command": "source.joints"}
    assert build_pipeline(cfg).graph is not None
