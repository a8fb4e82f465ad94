"""SPARQL servers the tests start on 127.0.0.1: ``oxigraph serve`` and Virtuoso Open Source.

Each runs in a folder of its own on free ports and is stopped when its
context ends. A missing binary skips the tests that need it, naming the
package to install, except in CI (``CI=true``), where it fails them: CI
installs both (``.ci/run``).
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.parse
import urllib.request
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

__all__ = ["oxigraph_server", "virtuoso_server", "free_port"]

VIRTUOSO_GRAPH = "urn:x-foonql:test"
"""The graph the tests' knowledge base lives in on Virtuoso (which has no writable default graph)."""


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _missing(what: str, install: str) -> None:
    message = f"{what} is not installed ({install})"
    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(f"{message}: CI installs it, so this is an error")
    pytest.skip(message)


def _wait_until_answering(url: str, server: subprocess.Popen, seconds: float, what: str) -> None:
    deadline = time.monotonic() + seconds
    query = urllib.parse.urlencode({"query": "ASK {}"})
    while True:
        try:
            urllib.request.urlopen(f"{url}?{query}", timeout=2).read()
            return
        except OSError:
            if server.poll() is not None or time.monotonic() > deadline:
                server.kill()
                pytest.fail(f"{what} did not start")
            time.sleep(0.2)


def _stop(server: subprocess.Popen) -> None:
    server.terminate()
    try:
        server.wait(timeout=20)
    except subprocess.TimeoutExpired:
        server.kill()
        server.wait()


@contextmanager
def oxigraph_server(folder: Path) -> Iterator[str]:
    """``oxigraph serve`` on a store in ``folder``; yields its base address."""
    # the server comes with the test extra, beside this interpreter (a venv need not be on PATH)
    path = os.pathsep.join([os.path.dirname(sys.executable), os.environ.get("PATH", "")])
    binary = shutil.which("oxigraph", path=path)
    if binary is None:
        pytest.fail("the oxigraph server is not installed (pip install oxigraph)")
    port = free_port()
    server = subprocess.Popen([binary, "serve", "--location", str(folder), "--bind", f"127.0.0.1:{port}"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    try:
        _wait_until_answering(f"{url}/query", server, 20, "oxigraph serve")
        yield url
    finally:
        _stop(server)


_VIRTUOSO_INI = """\
[Database]
DatabaseFile = {db}/virtuoso.db
ErrorLogFile = {db}/virtuoso.log
LockFile = {db}/virtuoso.lck
TransactionFile = {db}/virtuoso.trx
xa_persistent_file = {db}/virtuoso.pxa
[TempDatabase]
DatabaseFile = {db}/virtuoso-temp.db
TransactionFile = {db}/virtuoso-temp.trx
[Parameters]
ServerPort = 127.0.0.1:{sql_port}
DisableUnixSocket = 1
DirsAllowed = .
NumberOfBuffers = 20000
MaxDirtyBuffers = 15000
[HTTPServer]
ServerPort = 127.0.0.1:{http_port}
ServerRoot = {db}
ServerThreads = 4
MaxClientConnections = 8
[SPARQL]
ResultSetMaxRows = 10000000
MaxQueryExecutionTime = 600
MaxQueryCostEstimationTime = 600
"""


@contextmanager
def virtuoso_server(folder: Path) -> Iterator[str]:
    """Virtuoso Open Source (``virtuoso-t``) with a database in ``folder``; yields its SPARQL address.

    The address names :data:`VIRTUOSO_GRAPH` as its ``default-graph-uri``;
    the anonymous SPARQL user is granted updates, as a deployment would grant
    them to foonql's user.
    """
    binary, isql = shutil.which("virtuoso-t"), shutil.which("isql-vt")
    if binary is None or isql is None:
        _missing("Virtuoso Open Source", "apt-get install virtuoso-opensource")
    sql_port, http_port = free_port(), free_port()
    config = folder / "virtuoso.ini"
    config.write_text(_VIRTUOSO_INI.format(db=folder, sql_port=sql_port, http_port=http_port), encoding="utf-8")
    server = subprocess.Popen([binary, "-f", "-c", str(config)], cwd=folder,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{http_port}/sparql"
    try:
        _wait_until_answering(url, server, 90, "virtuoso-t")
        grant = subprocess.run([isql, f"127.0.0.1:{sql_port}", "dba", "dba", 'exec=GRANT SPARQL_UPDATE TO "SPARQL";'],
                               capture_output=True, text=True, timeout=60)
        if grant.returncode != 0:
            pytest.fail(f"cannot grant SPARQL updates on Virtuoso: {grant.stdout}{grant.stderr}")
        yield f"{url}?{urllib.parse.urlencode({'default-graph-uri': VIRTUOSO_GRAPH})}"
    finally:
        _stop(server)
