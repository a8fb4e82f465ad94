"""``foonql load``, ``stats`` and ``export`` from the command line."""

from __future__ import annotations

import json

from foonql.cli import main
from foonql.formats import read_foon


def test_load_into_a_folder_then_stats_and_export(tmp_path, recipes_dir, capsys):
    kb = tmp_path / "kb"
    assert main(["load", str(recipes_dir), "--kb", str(kb)]) == 0
    out, err = capsys.readouterr()
    assert "units read from" in out and "\r" not in err
    assert main(["stats", "--kb", str(kb), "--format", "json"]) == 0
    counts = json.loads(capsys.readouterr().out)
    for key in ("units_read", "units", "object_nodes_level1", "object_nodes_level2", "object_nodes_level3",
                "motion_nodes", "motion_types", "edges", "sources"):
        assert isinstance(counts[key], int)
    merged = tmp_path / "merged.txt"
    assert main(["export", "--kb", str(kb), "--format", "foon", "-o", str(merged)]) == 0
    assert len(set(read_foon(merged).units)) == counts["units"]  # each unit once per file it was read in


def test_stats_without_kb_uses_the_embedded_recipes(capsys):
    assert main(["stats"]) == 0
    assert "units_read" in capsys.readouterr().out


def test_a_broken_file_is_reported_with_its_place(tmp_path, capsys):
    broken = tmp_path / "broken.txt"
    broken.write_text("S1\tempty\n", encoding="utf-8")
    assert main(["load", str(broken)]) == 1
    assert capsys.readouterr().err.startswith("foonql: broken.txt:1:1:")


def test_validate_the_embedded_recipes(capsys):
    assert main(["validate"]) == 0
    assert capsys.readouterr().out.strip().endswith("0 violations, 0 warnings")
