"""The dataflow graph: nodes, typed edges, and the checks that run before anything starts.

Edges are found by port type (a sink's ``command: OrcaJointPositions`` input is fed by the one node that outputs
``OrcaJointPositions``); explicit wiring (``pipeline.wiring``) settles the ambiguous cases.  Validation rejects a
graph with an unfed input, a type mismatch, two producers for one input, a cycle (other than through a sink's
state, which is read one tick late), or a node asked to run faster than the pipeline — each with one sentence
that names the node, the port and the fix.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from orca.errors import OrcaError
from orca.pipeline.component import AnyStream, Component, Kind, Port

#: How to fix "X is needed but Y is given": ``(needed type, given type) -> fix``.
FIX_HINTS: dict[tuple[str, str], str] = {
    ("OrcaJointPositions", "HandFrame"): "add retargeter=keyvector",
    ("HandFrame", "OrcaJointPositions"): "drop the retargeter (retargeter=none) or use a HandFrame source",
}


class GraphError(OrcaError):
    """The pipeline's wiring is invalid (raised before anything runs)."""


@dataclass(frozen=True)
class Edge:
    src: str  # node name
    src_port: str
    dst: str
    dst_port: str
    feedback: bool = False

    @property
    def stream(self) -> str:
        return f"{self.src}.{self.src_port}"


@dataclass
class Graph:
    """A validated graph: nodes in execution order and the edges between them."""

    nodes: dict[str, Component]
    order: list[str]
    edges: list[Edge]
    taps: dict[str, list[str]] = field(default_factory=dict)  # recorder node -> streams it records

    def inputs_of(self, node: str) -> list[Edge]:
        return [e for e in self.edges if e.dst == node]

    def streams(self) -> list[str]:
        return [f"{n}.{p}" for n in self.order for p in self.nodes[n].output_ports()]

    def describe(self) -> str:
        lines = [f"{n} ({self.nodes[n].kind.value} '{self.nodes[n].name}')" for n in self.order]
        lines += [f"  {e.stream} -> {e.dst}.{e.dst_port}{' (feedback)' if e.feedback else ''}" for e in self.edges]
        return "\n".join(lines)


def _tname(t: type) -> str:
    return getattr(t, "__name__", str(t))


def _label(node: Component) -> str:
    return f"{node.kind.value} '{node.name}'"


def _compatible(produced: type, wanted: type) -> bool:
    return wanted is AnyStream or (isinstance(produced, type) and issubclass(produced, wanted))


def build_graph(
    nodes: Mapping[str, Component], wiring: Mapping[str, str] | None = None, rate_hz: float | None = None
) -> Graph:
    """Connect ``nodes`` by port type (plus explicit ``wiring``) and validate; raises :class:`GraphError`."""
    wiring = dict(wiring or {})
    for dst_spec, src_spec in wiring.items():
        for spec in (dst_spec, src_spec):
            node, _, port_name = spec.partition(".")
            if node not in nodes or not port_name:
                raise GraphError(
                    f"pipeline.wiring entry '{dst_spec}: {src_spec}' names '{spec}', which is not a node.port; "
                    f"nodes are {', '.join(nodes)}"
                )

    outputs: dict[str, dict[str, type]] = {n: c.output_ports() for n, c in nodes.items()}
    edges: list[Edge] = []
    taps: dict[str, list[str]] = {}

    for name, comp in nodes.items():
        for port_name, port in comp.input_ports().items():
            if port.type is AnyStream:  # a recorder's tap: every stream except its own
                taps[name] = [f"{n}.{p}" for n, ports in outputs.items() if n != name for p in ports]
                continue
            key = f"{name}.{port_name}"
            if key in wiring:
                src, _, src_port = wiring[key].partition(".")
                if src_port not in outputs[src]:
                    raise GraphError(
                        f"pipeline.wiring feeds {_label(comp)}.{port_name} from '{wiring[key]}', but {src} has no "
                        f"output '{src_port}' (its outputs: {', '.join(outputs[src]) or 'none'})"
                    )
                produced = outputs[src][src_port]
                if not _compatible(produced, port.type):
                    raise GraphError(
                        f"{_label(comp)} needs {_tname(port.type)} on '{port_name}' but '{wiring[key]}' gives "
                        f"{_tname(produced)}: wire a port of type {_tname(port.type)}"
                    )
                edges.append(Edge(src, src_port, name, port_name, feedback=_is_feedback(nodes[src], port)))
                continue
            producers = [
                (n, p) for n, ports in outputs.items() if n != name for p, t in ports.items()
                if _compatible(t, port.type)
            ]  # fmt: skip
            if len(producers) > 1:
                options = ", ".join(f"{n}.{p}" for n, p in producers)
                raise GraphError(
                    f"{_label(comp)} input '{port_name}' ({_tname(port.type)}) could come from {options}: "
                    f"choose one with pipeline.wiring='{{{key}: {producers[0][0]}.{producers[0][1]}}}'"
                )
            if not producers:
                if port.optional:
                    continue
                raise GraphError(_unfed_message(comp, port_name, port, nodes, outputs))
            src, src_port = producers[0]
            edges.append(Edge(src, src_port, name, port_name, feedback=_is_feedback(nodes[src], port)))

    order = _topological_order(nodes, edges)
    if rate_hz is not None:
        for comp in nodes.values():
            r = getattr(comp.config, "rate_hz", None)
            if r is not None and r > rate_hz + 1e-9:
                raise GraphError(
                    f"{_label(comp)} asks for {r:g} Hz but the pipeline ticks at {rate_hz:g} Hz: lower "
                    f"{comp.node_name}.rate_hz or raise pipeline.rate_hz"
                )
    return Graph(nodes=dict(nodes), order=order, edges=edges, taps=taps)


def _is_feedback(src: Component, port: Port) -> bool:
    """An input declared ``feedback`` (a policy reading a sink's observation) is read one tick late."""
    return port.feedback


def _unfed_message(
    comp: Component, port_name: str, port: Port, nodes: Mapping[str, Component], outputs: Mapping[str, dict]
) -> str:
    wanted = _tname(port.type)
    given = [(n, p, _tname(t)) for n, ports in outputs.items() if n != comp.node_name for p, t in ports.items()]
    upstream = [g for g in given if nodes[g[0]].kind in (Kind.SOURCE, Kind.RETARGETER)]
    if upstream:
        n, _, t = upstream[0]
        fix = FIX_HINTS.get((wanted, t), f"use a source or retargeter that outputs {wanted}")
        return f"{_label(comp)} needs {wanted} but {_label(nodes[n])} gives {t}: {fix}"
    return f"{_label(comp)} needs {wanted} on '{port_name}' and nothing produces it: add a source that outputs {wanted}"


def _topological_order(nodes: Mapping[str, Component], edges: Sequence[Edge]) -> list[str]:
    deps: dict[str, set[str]] = {n: set() for n in nodes}
    for e in edges:
        if not e.feedback:
            deps[e.dst].add(e.src)
    # Stable order: sources, retargeters, sinks, envs, recorders, then config order within a kind.
    rank = {Kind.SOURCE: 0, Kind.RETARGETER: 1, Kind.ENV: 2, Kind.SINK: 3, Kind.RECORDER: 4}
    pending = sorted(nodes, key=lambda n: rank[nodes[n].kind])
    order: list[str] = []
    done: set[str] = set()
    while pending:
        ready = [n for n in pending if deps[n] <= done]
        if not ready:
            cycle = " -> ".join(pending)
            raise GraphError(
                f"the pipeline has a cycle through {cycle}: break it, or mark the input that reads a sink's "
                "state as feedback (Port(..., feedback=True))"
            )
        n = ready[0]  # one at a time, lowest kind first: recorders come after everything they tap
        order.append(n)
        done.add(n)
        pending.remove(n)
    return order
