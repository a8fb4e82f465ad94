"""What the command line writes: export formats by suffix, standard output, made folders, one-line
warnings and errors, counted nouns that agree with their number."""

from __future__ import annotations

import re
import warnings

import pytest

from foonql.cli import main

ONE_UNIT = "//\nO1\tcup\t0\nS1\tempty\nM1\tpick-and-place\t0:01\t0:02\nO1\tcup\t0\nS2\ton\t[table]\n//\n"
PLURAL_AFTER_ONE = re.compile(r"\b1 [a-z]+s\b")


@pytest.mark.parametrize("suffix, first", [(".ttl", "@prefix"), (".nt", "<https://"), (".jsonld", "["),
                                           (".txt", "# Source file:\t"), (".json", "{")])
def test_export_takes_its_format_from_the_suffix_and_says_so(tmp_path, capsys, suffix, first):
    target = tmp_path / f"kb{suffix}"
    assert main(["export", "-o", str(target)]) == 0
    assert target.read_text(encoding="utf-8").lstrip().startswith(first)
    assert "from its suffix" in capsys.readouterr().err


def test_export_refuses_a_suffix_that_contradicts_the_format(tmp_path, capsys):
    assert main(["export", "--format", "json", "-o", str(tmp_path / "kb.nt")]) == 1
    assert capsys.readouterr().err == (f"foonql: --format json contradicts the suffix of {tmp_path / 'kb.nt'}, "
                                       "which stands for ntriples\n")
    assert not (tmp_path / "kb.nt").exists()


def test_export_needs_a_format_it_can_tell(tmp_path, capsys):
    assert main(["export", "-o", str(tmp_path / "kb.rdf")]) == 1
    assert "cannot tell the format of" in capsys.readouterr().err


def test_export_to_standard_output(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["export", "--format", "foon", "-o", "-"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("# Source file:\t") and "\n//\n# Read from:\t" in out  # where each unit was read
    assert not (tmp_path / "-").exists()


@pytest.mark.parametrize("argv, written", [
    (["export", "-o", "{d}/x.ttl"], "{d}/x.ttl"),
    (["analyse", "projection", "-o", "{d}/p.npz"], "{d}/p.npz"),
    (["analyse", "frequency", "--plot", "{d}/f.png"], "{d}/f.png"),
    (["motion", "generate", "pour", "-o", "{d}/p.csv"], "{d}/p.csv"),
])
def test_a_command_makes_the_folder_of_what_it_writes(tmp_path, capsys, argv, written):
    folder = tmp_path / "new" / "folder"
    assert main([part.format(d=folder) for part in argv]) == 0
    assert (tmp_path / "new" / "folder" / written.format(d="x").split("/", 1)[1]).is_file()


def test_a_folder_given_as_an_output_file_is_one_line_of_error(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["export", "-o", str(tmp_path)])
    assert exit_.value.code == 2
    assert capsys.readouterr().err.splitlines()[-1].endswith(f"{tmp_path} is a folder; name a file to write")


def test_a_folder_that_cannot_be_made_is_named(tmp_path, capsys):
    (tmp_path / "file").write_text("", encoding="utf-8")
    with pytest.raises(SystemExit):
        main(["export", "-o", str(tmp_path / "file" / "x.ttl")])
    assert f"cannot make the folder {tmp_path / 'file'}" in capsys.readouterr().err


def test_warnings_reach_the_user_as_one_plain_line(monkeypatch, capsys):
    import foonql.cli._load as commands

    def warn(args):
        warnings.warn("no shape for 'basil' in the shape table; a generic box stands in", UserWarning)
        return 0

    monkeypatch.setattr(commands, "_run_stats", warn)
    assert main(["stats"]) == 0
    assert capsys.readouterr().err == "warning: no shape for 'basil' in the shape table; a generic box stands in\n"


def test_an_unexpected_error_is_one_line_not_a_traceback(monkeypatch, capsys):
    import foonql.cli._load as commands

    monkeypatch.delenv("FOONQL_DEBUG", raising=False)
    monkeypatch.setattr(commands, "_run_stats", lambda args: {}["missing"])
    assert main(["stats"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("foonql: internal error (KeyError: 'missing')")


def test_counted_nouns_agree_in_load_check_and_validate(tmp_path, capsys):
    source = tmp_path / "one.txt"
    source.write_text(ONE_UNIT, encoding="utf-8")
    store = tmp_path / "store"
    assert main(["load", str(source), "--kb", str(store)]) == 0
    loaded = capsys.readouterr().out
    assert loaded.startswith("1 unit read from 1 source: 1 new, 0 already known; 2 new object nodes; 1 unit in")
    assert main(["check", str(source)]) == 0
    main(["validate", "--kb", str(store)])
    out = loaded + capsys.readouterr().out
    assert not PLURAL_AFTER_ONE.findall(out), out
