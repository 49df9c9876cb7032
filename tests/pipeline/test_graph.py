import pytest

from orca.core.types import HandFrame, Observation, OrcaJointPositions
from orca.pipeline.component import ComponentConfig, Port, Sink, Source
from orca.pipeline.graph import GraphError, build_graph

from .nodes import Counter, HandSource, Passthrough, SlowNode, Tap


def _named(**nodes):
    for k, v in nodes.items():
        v.node_name = k
    return nodes


def test_edges_by_type_and_order(ctx):
    g = build_graph(_named(sink=SlowNode(ctx), retargeter=Passthrough(ComponentConfig(), ctx),
                           source=HandSource(ComponentConfig(), ctx), recorder=Tap(ctx)))  # fmt: skip
    assert g.order == ["source", "retargeter", "sink", "recorder"]
    assert {(e.stream, e.dst) for e in g.edges} == {("source.hand", "retargeter"), ("retargeter.joints", "sink")}
    assert set(g.taps["recorder"]) == {"source.hand", "retargeter.joints"}


def test_missing_retargeter_names_the_fix(ctx):
    with pytest.raises(GraphError) as e:
        build_graph(_named(source=HandSource(ComponentConfig(), ctx), sink=SlowNode(ctx)))
    assert str(e.value) == (
        "sink 'slow' needs OrcaJointPositions but source 'hands' gives HandFrame: add retargeter=keyvector"
    )


def test_two_producers_need_explicit_wiring(ctx):
    nodes = _named(source=Counter(ctx=ctx), other=Counter(ctx=ctx), sink=SlowNode(ctx))
    with pytest.raises(
        GraphError, match=r"could come from source.joints, other.joints: choose one with pipeline.wiring"
    ):
        build_graph(nodes)
    g = build_graph(nodes, wiring={"sink.command": "other.joints"})
    assert [e.stream for e in g.edges] == ["other.joints"]


def test_bad_wiring_entries(ctx):
    nodes = _named(source=Counter(ctx=ctx), sink=SlowNode(ctx))
    with pytest.raises(GraphError, match="not a node.port"):
        build_graph(nodes, wiring={"sink.command": "nowhere.joints"})
    with pytest.raises(GraphError, match="has no output 'hand'"):
        build_graph(nodes, wiring={"sink.command": "source.hand"})


def test_type_mismatch_through_wiring(ctx):
    nodes = _named(source=HandSource(ComponentConfig(), ctx), sink=SlowNode(ctx))
    with pytest.raises(GraphError, match="needs OrcaJointPositions on 'command' but 'source.hand' gives HandFrame"):
        build_graph(nodes, wiring={"sink.command": "source.hand"})


class _A(Source):
    name = "a"
    inputs = {"obs": Observation}
    outputs = {"joints": OrcaJointPositions}


class _B(Sink):
    name = "b"
    inputs = {"command": OrcaJointPositions}
    outputs = {"observation": Observation}


class _APolicy(_A):
    inputs = {"obs": Port(Observation, feedback=True)}


def test_cycles_rejected_unless_through_feedback(ctx):
    with pytest.raises(GraphError, match="cycle"):
        build_graph(_named(source=_A(ComponentConfig(), ctx), sink=_B(ComponentConfig(), ctx)))
    g = build_graph(_named(source=_APolicy(ComponentConfig(), ctx), sink=_B(ComponentConfig(), ctx)))
    assert g.order == ["source", "sink"] and any(e.feedback for e in g.edges)


def test_rate_faster_than_pipeline_rejected(ctx):
    nodes = _named(source=Counter(ComponentConfig(rate_hz=500), ctx), sink=SlowNode(ctx))
    with pytest.raises(GraphError, match="asks for 500 Hz but the pipeline ticks at 100 Hz: lower source.rate_hz"):
        build_graph(nodes, rate_hz=100)


def test_unfed_input_without_any_producer(ctx):
    with pytest.raises(GraphError, match="nothing produces it"):
        build_graph(_named(sink=SlowNode(ctx)))


def test_hand_frame_type_is_exported():
    assert HandFrame.__name__ == "HandFrame"
