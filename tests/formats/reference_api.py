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

__all__ = ["reference_api", "run_reference_loader"]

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


def run_reference_loader(api: Path, files: list[Path], *, patch_json: bool = False) -> dict:
    """Load ``files`` one after another with the reference loader; its unit and node counts (levels 3, 2, 1)."""
    done = subprocess.run([sys.executable, "-c", _RUNNER, str(api), "1" if patch_json else "0",
                           *map(str, files)], capture_output=True, text=True, cwd=files[0].parent,
                          timeout=1800, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])
