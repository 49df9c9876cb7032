"""The package's layers (scripts/import_graph.py): no import points up, and docs/developing.md shows the graph."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "import_graph.py"


@pytest.fixture(scope="module")
def graph():
    spec = importlib.util.spec_from_file_location("import_graph", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules["import_graph"] = module  # dataclasses look their module up while the script runs
    try:
        spec.loader.exec_module(module)
        yield module
    finally:
        sys.modules.pop("import_graph", None)


def test_no_import_points_up(graph):
    edges = graph.edges()
    ups = [f"{a} ({graph.LAYERS[graph.layer_of(a)].name}) -> {b} ({graph.LAYERS[graph.layer_of(b)].name})"
           for a, b in graph.up_edges(edges)]  # fmt: skip
    assert not ups, "imports that point up (move the code, or import the other way):\n" + "\n".join(ups)


def test_every_module_has_a_layer_and_the_graph_sees_real_imports(graph):
    mods = graph.modules()
    assert len(mods) > 100 and all(graph.layer_of(m) >= 0 for m in mods)
    edges = graph.edges()
    # a top-level import, a lazy one inside a function, and a lazy-name table
    assert ("orca.sources.webcam", "orca.tracking.camera") in edges
    assert ("orca.sources.webcam", "orca.hardware.cameras") in edges
    assert ("orca", "orca.hardware.hand") in edges


def test_an_up_edge_is_caught(graph, tmp_path):
    assert graph.up_edges([("orca.core.types", "orca.cli"), ("orca.cli", "orca.core.types")]) == [
        ("orca.core.types", "orca.cli")]  # fmt: skip
    # a module of a lower layer that imported the API layer would be flagged from its source text
    fake = tmp_path / "fake.py"
    fake.write_text("def f():\n    from orca.api.teleop import run\n")
    assert graph.imports(fake, set(graph.modules())) == {"orca.api.teleop"}
    # a relative import counts too (``from ..api import teleop`` inside orca/teleop/)
    rel = tmp_path / "probe.py"
    rel.write_text("from ..api import teleop\nfrom . import link\n")
    assert graph.imports(rel, set(graph.modules()), "orca.teleop.probe") == {"orca.api.teleop", "orca.teleop.link"}
    assert graph.up_edges([("orca.teleop.link", "orca.api.teleop")])


def test_docs_show_the_current_graph(graph):
    text = graph.DOC.read_text()
    assert graph.doc_with(graph.render(graph.edges()), text) == text, (
        "docs/developing.md's import graph is stale: run python scripts/import_graph.py --write"
    )
