"""Provenance by location: a source is its path relative to what was loaded plus the hash of its content."""

from __future__ import annotations

import shutil

from foonql.formats import check_foon
from foonql.kb import load, stats
from foonql.rdf import open_kb
from foonql.rdf.exchange import export_rdf, import_rdf
from tests.conftest import foon111_files
from tests.rdf.conftest import snapshot

EGG = "O1\tegg\t1\nS1\twhole\nM1\tcrack\t0:01\t0:02\nO1\tegg\t0\nS2\t{state}\n//\n"


def _write(folder, name: str, text: str):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_text(text, encoding="utf-8")
    return folder / name


def test_two_files_of_one_name_in_two_folders_are_two_sources(tmp_path):
    first = _write(tmp_path / "a", "eggs.txt", EGG.format(state="cracked"))
    second = _write(tmp_path / "b", "eggs.txt", EGG.format(state="broken") + EGG.format(state="split"))
    kb = open_kb()
    load(kb, [first], show_progress=False)
    load(kb, [second], show_progress=False)
    counts = stats(kb)
    assert (counts["sources"], counts["units_read"], counts["units"]) == (2, 3, 3)
    names = sorted(kb.source_files())
    assert names[0] == "eggs.txt" and names[1].startswith("eggs.txt [") and len(names[1]) == len("eggs.txt [") + 9
    assert sorted(sorted(unit.sources) for unit in kb.network()) == [[names[0]], [names[1]], [names[1]]]


def test_reloading_the_same_file_is_recognised_and_changes_nothing(tmp_path):
    path = _write(tmp_path / "a", "eggs.txt", EGG.format(state="cracked"))
    kb = open_kb()
    load(kb, [path], show_progress=False)
    before = snapshot(kb)
    copy = _write(tmp_path / "elsewhere", "eggs.txt", path.read_text(encoding="utf-8"))
    load(kb, [path, copy], show_progress=False)
    assert snapshot(kb) == before
    assert (stats(kb)["sources"], stats(kb)["units_read"]) == (1, 1)


def test_foon111_with_two_changed_copies_of_its_files_counts_113_sources(foon111_dir, tmp_path):
    copies = tmp_path / "copies"
    copies.mkdir()
    extra = 0
    for path in foon111_files()[:2]:
        text = path.read_text(encoding="utf-8")
        shutil.copy(path, copies / path.name)
        (copies / path.name).write_text(text + EGG.format(state="changed"), encoding="utf-8")
        extra += text.count("\nM") + text.startswith("M") + 1
    kb = open_kb()
    load(kb, [foon111_dir], show_progress=False)
    load(kb, [copies], show_progress=False)
    counts = stats(kb)
    assert counts["sources"] == 113
    assert counts["units_read"] == 2337 + extra


def test_sources_survive_an_rdf_round_trip(tmp_path):
    path = _write(tmp_path / "a", "eggs.txt", EGG.format(state="cracked"))
    kb = open_kb()
    load(kb, [path], show_progress=False)
    export_rdf(kb, tmp_path / "kb.ttl")
    again = open_kb()
    import_rdf(again, tmp_path / "kb.ttl")
    assert snapshot(again) == snapshot(kb)
    load(again, [path], show_progress=False)
    assert snapshot(again) == snapshot(kb)


def test_a_video_line_that_is_no_iri_passes_check_loads_and_is_kept(tmp_path):
    """Issue 15: ``# Source:\thttp://[x`` passed check, then load failed the whole batch naming no file."""
    videos = "# Source:\thttp://[x\n# Source:\thttps://video/1\n//\n"
    path = _write(tmp_path, "odd.txt", videos + EGG.format(state="cracked"))
    assert check_foon(path) == ([], [])
    kb = open_kb()
    load(kb, [path], show_progress=False)
    assert kb.source_files() == {"odd.txt": (1, ("http://[x", "https://video/1"))}
