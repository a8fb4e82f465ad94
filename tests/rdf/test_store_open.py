"""Opening a knowledge base: folders that are not stores, missing ones, busy ones, unknown addresses,
and remote endpoints that hang, refuse, or are not SPARQL endpoints."""

from __future__ import annotations

import socket
import subprocess
import sys
import time

import pytest

from foonql.cli import main
from foonql.errors import StoreError
from foonql.rdf import open_kb

HOLD = "import sys, time, pyoxigraph as ox; s = ox.Store(sys.argv[1]); print('ready', flush=True); time.sleep(float(sys.argv[2]))"


def test_a_folder_that_is_not_a_store_is_refused(tmp_path):
    (tmp_path / "notes.txt").write_text("mine", encoding="utf-8")
    with pytest.raises(StoreError, match="is a folder but not a knowledge base"):
        open_kb(tmp_path)
    assert sorted(path.name for path in tmp_path.iterdir()) == ["notes.txt"]


def test_a_missing_folder_is_made_only_when_asked(tmp_path):
    with pytest.raises(StoreError, match=r"there is no knowledge base at .*typo \(--create makes a new one\)"):
        open_kb(tmp_path / "typo", create=False)
    assert not (tmp_path / "typo").exists()
    open_kb(tmp_path / "new", create=True).close()
    open_kb(tmp_path / "new", create=False).close()


def test_the_command_line_refuses_a_mistyped_folder_in_one_line(tmp_path, capsys):
    assert main(["stats", "--kb", str(tmp_path / "typo")]) == 1
    assert capsys.readouterr().err == (f"foonql: there is no knowledge base at {tmp_path / 'typo'} "
                                       "(--create makes a new one)\n")
    assert main(["stats", "--kb", str(tmp_path / "typo"), "--create"]) == 0


@pytest.mark.parametrize("spec", ["ftp://host/x", "file:///srv/x", "sparql://x"])
def test_an_address_of_another_scheme_is_refused(spec, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(StoreError, match="a knowledge base is a folder or an http"):
        open_kb(spec)
    assert not any(tmp_path.iterdir())


def _holder(folder, seconds: float) -> subprocess.Popen:
    holder = subprocess.Popen([sys.executable, "-c", HOLD, str(folder), str(seconds)], stdout=subprocess.PIPE, text=True)
    assert holder.stdout.readline().strip() == "ready"
    return holder


def test_a_store_in_use_names_the_process_using_it(tmp_path):
    open_kb(tmp_path / "kb").close()
    holder = _holder(tmp_path / "kb", 30)
    try:
        with pytest.raises(StoreError, match=rf"in use by process {holder.pid}; wait for it to finish"):
            open_kb(tmp_path / "kb", shared=False)
        kb = open_kb(tmp_path / "kb")  # shared: reads while the other process holds the store
        assert kb.unit_count() == 0
        with pytest.raises(StoreError, match=rf"in use by process {holder.pid}; wait for it to finish"):
            kb.update("INSERT DATA { <urn:a> <urn:b> <urn:c> }")
        kb.close()
    finally:
        holder.kill()
        holder.wait()


def test_wait_opens_the_store_once_the_other_process_is_done(tmp_path):
    open_kb(tmp_path / "kb").close()
    holder = _holder(tmp_path / "kb", 1.0)
    try:
        start = time.monotonic()
        open_kb(tmp_path / "kb", wait=20, shared=False).close()
        assert time.monotonic() - start < 20
    finally:
        holder.wait()


def test_a_remote_endpoint_that_never_answers_times_out(silent_server):
    kb = open_kb(silent_server, timeout=0.5)
    start = time.monotonic()
    with pytest.raises(StoreError, match=r"did not answer within 0.5 s \(set FOONQL_TIMEOUT to wait longer\)"):
        kb.unit_count()
    assert time.monotonic() - start < 5


def test_the_time_out_comes_from_the_environment(silent_server, monkeypatch):
    monkeypatch.setenv("FOONQL_TIMEOUT", "0.3")
    with pytest.raises(StoreError, match=r"within 0.3 s"):
        open_kb(silent_server).unit_count()
    monkeypatch.setenv("FOONQL_TIMEOUT", "soon")
    with pytest.raises(StoreError, match="FOONQL_TIMEOUT='soon': expected a number of seconds"):
        open_kb(silent_server)


def test_a_web_server_that_is_no_sparql_endpoint_is_said_to_be_so(web_server, capsys):
    with pytest.raises(StoreError, match=r"refused the query: HTTP 501"):
        open_kb(web_server, timeout=5).unit_count()
    assert main(["stats", "--kb", web_server]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "refused the query: HTTP 501" in err


def test_every_command_against_an_endpoint_that_never_answers_ends_in_one_line(silent_server, recipes_dir, tmp_path,
                                                                              monkeypatch, capsys):
    """Issue 15, item 2: a server that accepts and never answers hung every command."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("FOONQL_TIMEOUT", "0.3")
    for argv in (["stats"], ["load", str(recipes_dir)], ["export", "-o", "x.ttl"], ["validate"]):
        assert main([*argv, "--kb", silent_server]) == 1, argv
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "did not answer within 0.3 s" in err, (argv, err)


def test_a_load_into_a_web_server_that_is_no_sparql_endpoint_ends_in_one_line(web_server, recipes_dir, capsys):
    """Issue 15, item 2: ``python -m http.server`` as endpoint gave a TypeError traceback."""
    assert main(["load", str(recipes_dir), "--kb", web_server]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "HTTP 501" in err and "internal error" not in err, err


def test_a_closed_port_is_reported_after_the_retries(tmp_path):
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    with pytest.raises(StoreError, match=rf"cannot reach the SPARQL endpoint http://127.0.0.1:{port}"):
        open_kb(f"http://127.0.0.1:{port}", timeout=2).unit_count()


READ = "import sys; from foonql.rdf import open_kb; print(open_kb(sys.argv[1], create=False).triple_count())"


def test_readers_read_while_a_writer_holds_the_store_and_see_its_writes_after(tmp_path):
    kb = open_kb(tmp_path / "kb")
    kb.update("INSERT DATA { <urn:a> <urn:b> <urn:c> }")
    with kb.writing():
        kb.update("INSERT DATA { <urn:a> <urn:b> <urn:d> }")
        seen = subprocess.run([sys.executable, "-c", READ, str(tmp_path / "kb")], capture_output=True, text=True)
        assert seen.returncode == 0, seen.stderr
        assert int(seen.stdout) in (1, 2)  # the store as the writer last flushed it
    seen = subprocess.run([sys.executable, "-c", READ, str(tmp_path / "kb")], capture_output=True, text=True)
    assert int(seen.stdout) == 2
    assert kb.triple_count() == 2
    kb.close()


def test_two_shared_handles_write_in_turn(tmp_path):
    first, second = open_kb(tmp_path / "kb"), open_kb(tmp_path / "kb")
    first.update("INSERT DATA { <urn:a> <urn:b> <urn:c> }")
    second.update("INSERT DATA { <urn:a> <urn:b> <urn:d> }")
    assert second.triple_count() == 2
    first.close()
    second.close()
