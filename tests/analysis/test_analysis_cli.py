"""``foonql analyse`` and ``foonql draw``."""

from __future__ import annotations

import csv
import io
import json

import pytest

from foonql import kb as knowledge
from foonql.analysis import read_adjacency
from foonql.cli import main


@pytest.fixture(scope="module")
def foon111_store(tmp_path_factory, foon111_dir):
    """FOON-111 in a persistent Oxigraph store, as ``--kb DIR`` opens it."""
    folder = tmp_path_factory.mktemp("foon111-kb")
    with knowledge.open_kb(folder) as kb:
        knowledge.load(kb, [foon111_dir], show_progress=False)
    return str(folder)


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.mark.slow
def test_foon111_from_a_store_folder(capsys, foon111_store, tmp_path):
    code, out, _ = _run(capsys, "analyse", "centrality", "--kb", foon111_store, "--top", "1", "--bottom", "0",
                        "--format", "json", "--plot", str(tmp_path / "c.png"))
    rows = json.loads(out)
    assert code == 0 and [(row["measure"], row["name"]) for row in rows] == [
        ("degree", "bowl"), ("eigenvector", "bowl"), ("katz", "bowl")]
    assert (tmp_path / "c.png").is_file()
    code, out, _ = _run(capsys, "analyse", "frequency", "--kb", foon111_store, "--top", "2", "--count",
                        "occurrences", "--format", "csv", "--composites", "apart")
    assert code == 0 and list(csv.reader(io.StringIO(out)))[1:] == [["pour", "479"], ["pick-and-place", "413"]]
    code, out, _ = _run(capsys, "analyse", "frequency", "--kb", foon111_store, "--top", "1")
    assert code == 0 and out.splitlines()[1].split() == ["490", "pour", "(21", "of", "them", "pour*)"]


def test_centrality_text_lists_top_and_bottom(capsys):
    code, out, _ = _run(capsys, "analyse", "centrality", "--measure", "katz", "--top", "3", "--bottom", "3")
    lines = out.splitlines()
    assert code == 0 and lines[0] == "katz centrality, level 1, undirected"
    assert len(lines) == 1 + 3 + 1 + 3 and lines[4] == "    ..."
    assert lines[1].split()[0] == "1" and lines[1].split()[2] == "utensil"


def test_frequency_json_and_chart(capsys, tmp_path):
    code, out, err = _run(capsys, "analyse", "frequency", "--of", "states", "--top", "4", "--format", "json",
                          "--plot", str(tmp_path / "states.svg"))
    rows = json.loads(out)
    assert code == 0 and len(rows) == 4 and rows[0]["count"] >= rows[-1]["count"]
    assert "<svg" in (tmp_path / "states.svg").read_text(encoding="utf-8")


def test_projection_writes_the_adjacency_matrix_and_node_list(capsys, tmp_path):
    code, out, err = _run(capsys, "analyse", "projection", "--level", "3", "-o", str(tmp_path / "p.npz"))
    assert code == 0 and "wrote" in err
    summary = dict(line.split(maxsplit=1) for line in out.splitlines())
    matrix, nodes = read_adjacency(tmp_path / "p.npz")
    assert int(summary["objects"]) == len(nodes) == matrix.shape[0]
    assert int(summary["edges"]) == matrix.nnz
    code, out, _ = _run(capsys, "analyse", "projection", "--format", "csv")
    assert out.splitlines()[0] == "source,target,units" and len(out.splitlines()) > 10


def test_options_that_do_not_apply_are_errors(capsys):
    code, _, err = _run(capsys, "analyse", "frequency", "--level", "2")
    assert code == 1 and "--level does not apply" in err
    code, _, err = _run(capsys, "analyse", "centrality", "--of", "motions")
    assert code == 1 and "--of does not apply" in err


def test_draw_a_file_and_a_kb_source(capsys, tmp_path, recipes_dir):
    code, out, _ = _run(capsys, "draw", str(recipes_dir / "guacamole.txt"), "-o", str(tmp_path / "g.png"))
    assert code == 0 and out.startswith("drew ") and (tmp_path / "g.png").is_file()
    code, out, _ = _run(capsys, "draw", "greek_salad.txt", "--motion", "slice", "-o", str(tmp_path / "s.svg"))
    assert code == 0 and out.startswith("drew 3 units")
    code, out, _ = _run(capsys, "draw", "greek_salad.txt", "--units", "1-2", "-o", str(tmp_path / "u.png"))
    assert code == 0 and out.startswith("drew 2 units")


def test_draw_errors(capsys, tmp_path):
    code, _, err = _run(capsys, "draw", "greek", "-o", str(tmp_path / "x.png"))
    assert code == 1 and "nearest known: greek_salad.txt" in err
    code, _, err = _run(capsys, "draw", "-o", str(tmp_path / "x.png"))
    assert code == 1 and "too many to draw" in err
    with pytest.raises(SystemExit):
        main(["draw", "greek_salad.txt", "--units", "one", "-o", str(tmp_path / "x.png")])
