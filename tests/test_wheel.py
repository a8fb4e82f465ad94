"""The wheel: built from this checkout, installed in a fresh virtual environment, run from elsewhere.

Nothing of the checkout is on the path of the installed foonql: its data
(ontology, recipes, motions, FOON-111, the shape table) must come inside the
wheel. The scripts it runs are copied out of the checkout first.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.slow

TUI_CHECK = """
import asyncio
from foonql.tui import FoonqlApp

async def main():
    app = FoonqlApp()
    async with app.run_test() as pilot:
        while app.described_generation < 0 and "cannot open" not in app.sub_title:
            await pilot.pause(0.05)
        print(app.sub_title)

asyncio.run(main())
"""


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> tuple[Path, Path]:
    """(the fresh environment's bin folder, a working folder outside the checkout)."""
    root = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--wheel-dir", str(root / "dist"),
                    str(ROOT)], check=True, cwd=root, capture_output=True)
    wheel, = (root / "dist").glob("foonql-*.whl")
    venv.create(root / "venv", with_pip=True)
    bin_dir = root / "venv" / "bin"
    subprocess.run([bin_dir / "python", "-m", "pip", "install", "--quiet", "--disable-pip-version-check", str(wheel)],
                   check=True, cwd=root, capture_output=True)
    work = root / "elsewhere"
    shutil.copytree(ROOT / "examples", work / "examples", ignore=shutil.ignore_patterns("output"))
    return bin_dir, work


def _foonql(installed, *args: str) -> subprocess.CompletedProcess:
    bin_dir, work = installed
    done = subprocess.run([bin_dir / "foonql", *args], cwd=work, capture_output=True, text=True)
    assert done.returncode == 0, f"foonql {' '.join(args)}: {done.stderr}"
    assert "Traceback" not in done.stderr
    return done


def test_the_installed_foonql_is_the_wheels_not_the_checkouts(installed):
    bin_dir, work = installed
    where = subprocess.run([bin_dir / "python", "-c", "import foonql.data; print(foonql.data.data_path('recipes'))"],
                           cwd=work, capture_output=True, text=True, check=True).stdout.strip()
    assert ROOT not in Path(where).resolve().parents and "site-packages" in where


def test_the_tour_runs_from_the_wheel(installed):
    kinds = [json.loads(line)["kind"] for line in
             _foonql(installed, "run", "examples/tour.fql", "--format", "json").stdout.splitlines()]
    assert {"make", "simulate", "generate", "centrality"} <= set(kinds)


def test_every_command_of_the_readme_runs_from_the_wheel(installed, tmp_path):
    recipe = tmp_path / "toast.txt"
    shutil.copy(ROOT / "examples" / "data" / "buttered_toast.txt", recipe)
    store = tmp_path / "store"
    assert "units" in _foonql(installed, "stats").stdout
    assert "2212" in _foonql(installed, "stats", "--kb", "foon-111").stdout
    _foonql(installed, "check", str(recipe))
    _foonql(installed, "load", str(recipe), "foon-111", "--kb", str(store))
    assert "0 violations" in _foonql(installed, "validate").stdout
    _foonql(installed, "export", "-o", str(tmp_path / "out" / "kb.ttl"))
    _foonql(installed, "normalize", str(recipe), "-o", str(tmp_path / "normalized"))
    _foonql(installed, "duplicates", str(recipe), "--no-wordnet")
    assert "bowl" in _foonql(installed, "analyse", "centrality", "--kb", "foon-111").stdout
    _foonql(installed, "draw", str(recipe), "-o", str(tmp_path / "toast.png"))
    assert "pour" in _foonql(installed, "motion", "list").stdout
    _foonql(installed, "motion", "generate", "pour", "--at", "1:x=1,y=0.5", "-o", str(tmp_path / "pour.csv"))
    assert "0 failed" in _foonql(installed, "test", "examples/make.fql").stdout
    report = tmp_path / "report.json"
    _foonql(installed, "simulate", "examples/simulate.fql", "--report", str(report))
    assert json.loads(report.read_text(encoding="utf-8"))["runs"]


def test_the_tui_opens_on_the_embedded_recipes_from_the_wheel(installed):
    bin_dir, work = installed
    done = subprocess.run([bin_dir / "python", "-c", TUI_CHECK], cwd=work, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "units" in done.stdout and "cannot open" not in done.stdout
