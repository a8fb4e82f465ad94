"""Fixtures of the RDF tests: FOON-111 parsed once, and knowledge bases holding it."""

from __future__ import annotations

import pytest

from foonql.formats import read_foon
from foonql.kb import load
from foonql.rdf import open_kb
from tests.conftest import foon111_files


@pytest.fixture(scope="session")
def foon111_subgraphs(foon111_dir):
    return [read_foon(path) for path in foon111_files()]


@pytest.fixture(scope="session")
def foon111_kb(foon111_dir):
    """An in-memory knowledge base holding the merged FOON-111, loaded as users load it (do not modify it)."""
    kb = open_kb()
    load(kb, [foon111_dir], show_progress=False)
    return kb


def snapshot(kb) -> set[tuple]:
    """Every triple of ``kb`` as plain values, to compare stores before and after."""
    return set(kb.select("SELECT ?s ?p ?o WHERE { ?s ?p ?o }"))


@pytest.fixture(scope="session")
def oxigraph_endpoint(tmp_path_factory):
    """A real ``oxigraph serve`` on 127.0.0.1, for the session."""
    from tests.servers import oxigraph_server

    with oxigraph_server(tmp_path_factory.mktemp("oxigraph")) as url:
        yield url


@pytest.fixture(scope="session")
def virtuoso_endpoint(tmp_path_factory):
    """A real Virtuoso Open Source on 127.0.0.1, for the session (its knowledge base in a named graph)."""
    from tests.servers import virtuoso_server

    with virtuoso_server(tmp_path_factory.mktemp("virtuoso")) as url:
        yield url
