"""Shared fixtures: the packaged FOON-111 dataset, the embedded recipes (nothing outside the checkout), and
servers that are no SPARQL endpoints."""

from __future__ import annotations

import http.server
import socket
import threading
from pathlib import Path

import pytest

from foonql.kb import dataset_dir
from foonql.kb import recipes_dir as packaged_recipes_dir

FOON111 = dataset_dir("foon-111")
RECIPES = packaged_recipes_dir()


def foon111_files() -> list[Path]:
    """The 111 FOON text files of the packaged dataset, sorted by name."""
    return sorted(FOON111.glob("*.txt"))


@pytest.fixture(scope="session")
def foon111_dir() -> Path:
    return FOON111


@pytest.fixture(scope="session")
def recipes_dir() -> Path:
    return RECIPES


@pytest.fixture
def silent_server():
    """A TCP port that accepts connections and never answers."""
    with socket.socket() as server:
        server.bind(("127.0.0.1", 0))
        server.listen(8)
        yield f"http://127.0.0.1:{server.getsockname()[1]}"


@pytest.fixture
def web_server(tmp_path):
    """A plain web server (not a SPARQL endpoint), as ``python -m http.server`` is."""
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args) -> None:
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Quiet)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()
