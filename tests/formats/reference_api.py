"""Running the reference FOON tools' loader (foon_api's FOON_graph_analyser) on files foonql wrote.

The reference code is not part of foonql: a test using it names a checkout of
https://github.com/davidpaulius/foon_api in the environment variable
``FOONQL_REFERENCE_API`` and is skipped when there is none. The loader runs in
a child process (it keeps its FOON in module globals, prints progress bars and
ends the interpreter on a bad line) and reports its counts as JSON.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

__all__ = ["reference_api", "run_reference_loader", "run_reference_loader_each", "run_reference_centrality"]

_RUNNER = r"""
import contextlib, io, json, sys
sys.path.insert(0, sys.argv[1])
patch_json = sys.argv[2] == "1"
with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
    import FOON_classes
    import FOON_graph_analyser as fga
    if patch_json:
        # FGA 6e1b1b2 reads an input node of a JSON file with FOON.Object(objectN=...), a
        # keyword its Object does not take; accept it as the label so the rest of the loader runs.
        _init = FOON_classes.Object.__init__
        def _object_init(self, objectID=None, objectLabel=None, objectPortion=False, objectN=None):
            _init(self, objectID, objectLabel if objectN is None else objectN, objectPortion)
        FOON_classes.Object.__init__ = _object_init
    error = None
    try:
        for path in sys.argv[3:]:
            fga._constructFOON(path)
    except SystemExit as stop:
        error = str(stop)
    except Exception as failure:
        error = f"{type(failure).__name__}: {failure}"
print(json.dumps({"error": error, "units": [len(fga.FOON_lvl3), len(fga.FOON_lvl2), len(fga.FOON_lvl1)],
                  "nodes": [len([n for n in fga.nodes_lvl3 if isinstance(n, FOON_classes.Object)]),
                            len([n for n in fga.nodes_lvl2 if isinstance(n, FOON_classes.Object)]),
                            len([n for n in fga.nodes_lvl1 if isinstance(n, FOON_classes.Object)])]}))
"""


def reference_api() -> Path:
    """The checkout of foon_api named by ``FOONQL_REFERENCE_API``; skip the test when there is none."""
    location = os.environ.get("FOONQL_REFERENCE_API")
    if not location:
        pytest.skip("the reference FOON tools are not at hand: set FOONQL_REFERENCE_API to a checkout of "
                    "https://github.com/davidpaulius/foon_api (commit 6e1b1b2) to run this test")
    path = Path(location)
    if not (path / "FOON_graph_analyser.py").is_file():
        pytest.skip(f"FOONQL_REFERENCE_API={location} holds no FOON_graph_analyser.py")
    return path


_EACH = r"""
import contextlib, io, json, sys
sys.path.insert(0, sys.argv[1])
counts = {}
with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
    import FOON_graph_analyser as fga
    for path in sys.argv[2:]:
        fga._resetFOON()
        fga._constructFOON(path)
        counts[path] = len(fga.FOON_lvl3)
print(json.dumps(counts))
"""


def run_reference_loader_each(api: Path, files: list[Path]) -> dict[str, int]:
    """Load each of ``files`` alone with the reference loader; its level-3 unit count by file name."""
    done = subprocess.run([sys.executable, "-c", _EACH, str(api), *map(str, files)], capture_output=True,
                          text=True, cwd=files[0].parent, timeout=1800, check=True)
    return {Path(path).name: count for path, count in json.loads(done.stdout.strip().splitlines()[-1]).items()}


def run_reference_loader(api: Path, files: list[Path], *, patch_json: bool = False) -> dict:
    """Load ``files`` one after another with the reference loader; its unit and node counts (levels 3, 2, 1)."""
    done = subprocess.run([sys.executable, "-c", _RUNNER, str(api), "1" if patch_json else "0",
                           *map(str, files)], capture_output=True, text=True, cwd=files[0].parent,
                          timeout=1800, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


_CENTRALITY = r"""
import contextlib, io, json, sys
import numpy as np
sys.path.insert(0, sys.argv[1])
with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
    import FOON_classes
    import FOON_graph_analyser as fga
    for path in sys.argv[3:]:
        fga._constructFOON(path)
    fga._buildOneModeProjections()
results = {}
for level in map(int, sys.argv[2].split(",")):
    objects = [fga.objects_oneModeProjection_lvl1, fga.objects_oneModeProjection_lvl2,
               fga.objects_oneModeProjection_lvl3][level - 1]
    search = [fga.FOON_oneModeProjection_lvl1, fga.FOON_oneModeProjection_lvl2,
              fga.FOON_oneModeProjection_lvl3][level - 1]
    with contextlib.redirect_stdout(io.StringIO()):
        M = fga._populateAdjacencyMatrix(level)
    # As _calculateCentrality computes them, but reading the eigenvector as a column (its fault is a row).
    values, vectors = np.linalg.eig(M)
    top = np.argmax(values)
    eigenvector = np.real(vectors[:, top])
    eigenvector = eigenvector * np.sign(eigenvector.sum()) / np.linalg.norm(eigenvector)
    alpha = 1 / (values[top] + 0.25)
    katz = np.real(np.linalg.solve(np.eye(len(M)) - M * alpha, np.ones((len(M), 1)))).ravel()
    degree = [len(search[index]) for index in range(len(objects))]
    def key(node):
        states = sorted([str(s[1]).strip().lower(), None if s[2] is None else str(s[2]).strip().lower()]
                        for s in node.getStatesList()) if level > 1 else []
        ingredients = sorted({str(i).strip().lower() for i in node.getIngredients()} - {""}) if level == 3 else []
        return [node.getObjectLabel().strip().lower(), states, ingredients]
    results[level] = {"keys": [key(node) for node in objects], "eigenvalue": float(np.real(values[top])),
                      "degree": degree, "eigenvector": eigenvector.tolist(), "katz": katz.tolist()}
print(json.dumps(results))
"""


def run_reference_centrality(api: Path, files: list[Path], levels: tuple[int, ...] = (1, 2, 3)) -> dict:
    """The reference's degree, eigenvector (read as a column) and Katz centrality at each level.

    Returns, by level, each object's key (label, sorted [state, related object]
    pairs from level 2, ingredients at level 3) and its three scores, in the
    reference's object order.
    """
    done = subprocess.run([sys.executable, "-c", _CENTRALITY, str(api), ",".join(map(str, levels)),
                           *map(str, files)], capture_output=True, text=True, cwd=files[0].parent,
                          timeout=3600, check=True)
    return {int(level): result for level, result in json.loads(done.stdout.strip().splitlines()[-1]).items()}
