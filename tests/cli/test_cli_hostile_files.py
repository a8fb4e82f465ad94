"""The file faults of issue 15, item 6, each as a test: one line on standard error, no traceback, no
internal error, nothing of a file that is not FOON quoted, no script or input overwritten."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from foonql.cli import main

SECRET = "root:x:0:0:root:/root:/bin/bash\nDATABASE_PASSWORD=hunter2\n"
ONE_UNIT = "//\nO1\tcup\t0\nS1\tempty\nM1\tpick-and-place\t0:01\t0:02\nO1\tcup\t0\nS2\ton\t[table]\n//\n"


def _fails_in_one_line(argv: list[str], capsys) -> str:
    assert main(argv) == 1
    err = capsys.readouterr().err
    first = err.splitlines()[0]
    assert first.startswith("foonql: ") and "internal error" not in err and "Traceback" not in err, err
    return err


def _script(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def test_export_never_overwrites_its_own_script(tmp_path, capsys):
    script = _script(tmp_path, "self.fql", 'EXPORT FOON TO "self.fql" ;\n')
    err = _fails_in_one_line(["run", str(script)], capsys)
    assert "`self.fql` is the script; it is not overwritten" in err
    assert script.read_text(encoding="utf-8") == 'EXPORT FOON TO "self.fql" ;\n'


def test_export_never_overwrites_a_file_the_script_loaded(tmp_path, capsys):
    (tmp_path / "cup.txt").write_text(ONE_UNIT, encoding="utf-8")
    script = _script(tmp_path, "s.fql", 'LOAD "cup.txt" ; EXPORT TURTLE TO "cup.txt" ;\n')
    err = _fails_in_one_line(["run", str(script)], capsys)
    assert "`cup.txt` is a file this session has read" in err
    assert (tmp_path / "cup.txt").read_text(encoding="utf-8") == ONE_UNIT


def test_export_never_overwrites_a_file_of_a_loaded_folder(tmp_path, capsys):
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "cup.txt").write_text(ONE_UNIT, encoding="utf-8")
    script = _script(tmp_path, "s.fql", 'LOAD "in/" ; EXPORT FOON TO "in/cup.txt" ;\n')
    _fails_in_one_line(["run", str(script)], capsys)
    assert (tmp_path / "in" / "cup.txt").read_text(encoding="utf-8") == ONE_UNIT


@pytest.mark.parametrize("statement", ['KITCHEN k FROM "{path}" ;', 'COSTS c FROM "{path}" ;',
                                       'MAKE "water" GIVEN kitchen COSTS FROM "{path}" ;'])
def test_an_error_never_quotes_a_file_that_is_not_foon(tmp_path, capsys, statement):
    secret = tmp_path / "secret.txt"
    secret.write_text(SECRET, encoding="utf-8")
    script = _script(tmp_path, "s.fql", statement.format(path=secret) + "\n")
    err = _fails_in_one_line(["run", "--allow-paths", str(script)], capsys)
    assert "root:x" not in err and "hunter2" not in err


@pytest.mark.skipif(not Path("/proc/self/environ").exists(), reason="needs /proc")
def test_the_environment_is_not_quoted_from_proc(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("FOONQL_FUZZ_SECRET", "hunter2")
    script = _script(tmp_path, "s.fql", 'KITCHEN k FROM "/proc/self/environ" ;\n')
    err = _fails_in_one_line(["run", "--allow-paths", str(script)], capsys)
    assert "hunter2" not in err


def test_check_names_the_foon_file_that_is_not_foon_without_quoting_it(tmp_path, capsys):
    path = tmp_path / "passwd.txt"
    path.write_text(SECRET, encoding="utf-8")
    assert main(["check", str(path)]) == 1
    out = capsys.readouterr().out
    assert out.startswith("passwd.txt:1:1: not a FOON text") and "root:x" not in out


def test_paths_outside_the_script_folder_and_the_current_folder_need_allow_paths(tmp_path, capsys, monkeypatch):
    inside = tmp_path / "work"
    inside.mkdir()
    monkeypatch.chdir(inside)
    (tmp_path / "outside.txt").write_text(ONE_UNIT, encoding="utf-8")
    script = _script(inside, "s.fql", 'LOAD "../outside.txt" ;\n')
    err = _fails_in_one_line(["run", str(script)], capsys)
    assert "`../outside.txt` is outside the script's folder and the current folder" in err
    assert "--allow-paths" in err
    assert main(["run", "--allow-paths", str(script)]) == 0


@pytest.mark.parametrize("statement", ['FREQUENCY OF motions PLOT "../chart.png" ;',
                                       'GENERATE MOTION "pour" AT 1 (x = 1) PLOT "../chart.png" ;'])
def test_a_figure_outside_the_folders_is_refused_once(tmp_path, capsys, monkeypatch, statement):
    inside = tmp_path / "work"
    inside.mkdir()
    monkeypatch.chdir(inside)
    err = _fails_in_one_line(["run", str(_script(inside, "s.fql", statement + "\n"))], capsys)
    assert err.count("s.fql:1:1:") == 1 and err.count(statement) == 1, err  # the place and line said once
    assert not (tmp_path / "chart.png").exists()


def test_service_is_refused_unless_allowed(tmp_path, capsys):
    script = _script(tmp_path, "s.fql", 'SPARQL """SELECT * WHERE { SERVICE <http://127.0.0.1:9/x> '
                                        '{ ?s ?p ?o } }""" ;\n')
    err = _fails_in_one_line(["run", str(script)], capsys)
    assert "calls SERVICE http://127.0.0.1:9/x" in err and "--allow-service" in err


def test_an_allowed_service_that_is_no_sparql_endpoint_fails_in_one_line(tmp_path, capsys, web_server):
    """Issue 15, item 3: a reply that is not SPARQL gave a RuntimeError traceback."""
    script = _script(tmp_path, "s.fql", f'SPARQL """SELECT * WHERE {{ SERVICE <{web_server}/x> {{ ?s ?p ?o }} }}""" ;\n')
    err = _fails_in_one_line(["run", "--allow-service", str(script)], capsys)
    assert "s.fql:1:1: SPARQL failed: " in err.splitlines()[0] and "501" in err


def test_an_allowed_service_that_never_answers_times_out(tmp_path, capsys, silent_server, monkeypatch):
    """Oxigraph's SERVICE calls have no time-out of their own: the statement waited forever."""
    monkeypatch.setenv("FOONQL_TIMEOUT", "0.5")
    script = _script(tmp_path, "s.fql", f'SPARQL """SELECT * WHERE {{ SERVICE <{silent_server}/x> {{ ?s ?p ?o }} }}""" ;\n')
    err = _fails_in_one_line(["run", "--allow-service", str(script)], capsys)
    assert f"SPARQL failed: SERVICE {silent_server}/x did not answer within 0.5 s (set FOONQL_TIMEOUT" in err


def test_a_script_starting_with_a_byte_order_mark_runs(tmp_path, capsys):
    script = tmp_path / "bom.fql"
    script.write_bytes(b"\xef\xbb\xbfSTATS ;\n")
    assert main(["run", str(script)]) == 0


@pytest.mark.parametrize("data, offset", [(b"STATS \xff ;\n", 6), (b"\xef\xbb\xbfSTATS \xff ;\n", 9)])
def test_a_script_that_is_not_utf8_names_the_byte_offset(tmp_path, capsys, data, offset):
    script = tmp_path / "bad.fql"
    script.write_bytes(data)
    err = _fails_in_one_line(["run", str(script)], capsys)
    assert err == f"foonql: bad.fql: expected UTF-8 text, found byte 0xff at offset {offset}\n"


@pytest.mark.parametrize("name, data", [("deep.json", b"[" * 5000 + b"]" * 5000),
                                        ("digits.json", b'{"units": [' + b"9" * 5000 + b"]}"),
                                        ("bytes.json", b'{"units": \xff}'),
                                        ("surrogate.json", b'{"format": "foon", "units": [{"inputs": '
                                                           b'[{"label": "egg\\udfff"}]}]}')])
def test_check_load_and_normalize_refuse_hostile_json_in_one_line(tmp_path, capsys, name, data):
    path = tmp_path / name
    path.write_bytes(data)
    assert main(["check", str(path)]) == 1
    out = capsys.readouterr().out
    assert out.startswith(f"{name}:") and "Traceback" not in out
    _fails_in_one_line(["load", str(path), "--kb", str(tmp_path / "kb")], capsys)
    _fails_in_one_line(["normalize", str(path), "-o", str(tmp_path / "normalized")], capsys)  # crashed on egg\udfff


@pytest.mark.parametrize("statement", ['KITCHEN k FROM "{name}" ;', 'COSTS c FROM "{name}" ;'])
@pytest.mark.parametrize("name, data", [("deep.json", b"[" * 5000 + b"]" * 5000), ("bytes.json", b"[\xff]")])
def test_kitchen_and_cost_files_that_are_hostile_fail_in_one_line(tmp_path, capsys, statement, name, data):
    (tmp_path / name).write_bytes(data)
    script = _script(tmp_path, "s.fql", statement.format(name=name) + "\n")
    _fails_in_one_line(["run", str(script)], capsys)


def test_nesting_too_deep_is_a_syntax_error(tmp_path, capsys):
    script = _script(tmp_path, "deep.fql", "SHOW UNITS WHERE " + "(" * 60 + 'motion = "pour"' + ")" * 60 + " ;\n")
    err = _fails_in_one_line(["run", str(script)], capsys)
    assert "deep.fql:1:42: nested more than 24 levels deep" in err


@pytest.mark.skipif(not Path("/proc/self/mem").exists(), reason="needs /proc")
@pytest.mark.parametrize("command", ["check", "load"])
def test_a_file_that_cannot_be_read_eio_fails_in_one_line(tmp_path, capsys, command):
    link = tmp_path / "mem.txt"
    os.symlink("/proc/self/mem", link)  # reading it from offset 0 fails with EIO
    argv = [command, str(link)] + (["--kb", str(tmp_path / "kb")] if command == "load" else [])
    assert main(argv) == 1
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err + captured.out and "internal error" not in captured.err


def test_stats_of_a_kb_under_proc_fails_in_one_line(capsys):
    _fails_in_one_line(["stats", "--kb", "/proc/foonql-no-such-store"], capsys)


def _usage_error(argv: list[str], capsys) -> str:
    """An output path refused before any work, as a usage error: exit status 2, the reason last."""
    with pytest.raises(SystemExit) as stopped:
        main(argv)
    assert stopped.value.code == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return err.splitlines()[-1]


def test_export_to_a_folder_is_refused_before_any_work(tmp_path, capsys):
    assert _usage_error(["export", "-o", str(tmp_path)], capsys).endswith("is a folder; name a file to write")


def test_normalize_into_a_file_is_refused_before_any_work(tmp_path, capsys):
    (tmp_path / "cup.txt").write_text(ONE_UNIT, encoding="utf-8")
    (tmp_path / "out").write_text("a file", encoding="utf-8")
    last = _usage_error(["normalize", str(tmp_path / "cup.txt"), "-o", str(tmp_path / "out")], capsys)
    assert last.endswith("is a file; name a folder to write into")
