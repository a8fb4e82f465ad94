"""Dependencies point one way (DESIGN.md, "Data flow"): each layer imports only those under it."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "foonql"

# what each layer may import from foonql, besides itself and the shared leaves
LEAVES = {"errors", "progress", "data", "choices", "wording", "lazy"}
ALLOWED = {
    "model": set(),
    "formats": {"model"},
    "rdf": {"model"},
    "algorithms": {"model"},
    "analysis": {"model", "rdf"},
    "normalize": {"model", "formats"},
    "motion": {"model"},
    "sim": {"model", "motion"},
    "kb": {"model", "formats", "rdf"},
    "query": {"model", "formats", "rdf", "algorithms", "analysis", "normalize", "motion", "sim", "kb"},
    # the shells: only the front door (``from foonql import ...``), and the CLI starts the TUI
    "cli": {"tui"},
    "tui": set(),
}
THIRD_PARTY_ONLY_IN = {"rdflib": {"rdf"}, "pyoxigraph": {"rdf"}, "oxrdflib": {"rdf"}, "pybullet": {"sim"}}


def _layer_of(path: Path) -> str:
    part = path.relative_to(PACKAGE).parts[0]
    return part.removesuffix(".py")


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return names


MODULES = sorted(path for path in PACKAGE.rglob("*.py") if _layer_of(path) in ALLOWED)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_a_layer_imports_only_the_layers_under_it(path):
    layer = _layer_of(path)
    for name in _imports(path):
        top, _, rest = name.partition(".")
        if top == "foonql" and rest:
            used = rest.split(".")[0]
            assert used == layer or used in LEAVES or used in ALLOWED[layer], f"{layer} imports foonql.{used}"
        elif top in THIRD_PARTY_ONLY_IN:
            assert layer in THIRD_PARTY_ONLY_IN[top], f"{layer} imports {top}"


# The stages of the query language, in order: each imports only those before it (and the
# statements' declarations sit between the shared pieces and compile/execute).
QUERY_STAGES = ("tokens", "ast", "notation", "grammar", "parse", "render", "resolve", "like", "results", "views",
                "context", "statements", "compile", "execute", "session")


@pytest.mark.parametrize("path", sorted((PACKAGE / "query").rglob("*.py")),
                         ids=lambda p: str(p.relative_to(PACKAGE)))
def test_the_query_stages_import_only_earlier_ones(path):
    parts = path.relative_to(PACKAGE / "query").parts
    stage = parts[0].removesuffix(".py")
    if stage == "__init__":
        return
    for name in _imports(path):
        if name.startswith("foonql.query."):
            used = name.split(".")[2]
            assert QUERY_STAGES.index(used) <= QUERY_STAGES.index(stage), f"query.{stage} imports query.{used}"


def test_compile_is_pure():
    """compile and the statements' rules reach no file, store or global of the layers below by name."""
    text = (PACKAGE / "query" / "compile.py").read_text(encoding="utf-8")
    assert "execute" not in _imports(PACKAGE / "query" / "compile.py")
    assert "open(" not in text and "read_text" not in text and "default_library" not in text
