"""The package's front door names the functions a script needs, imported on first use."""

from __future__ import annotations

import subprocess
import sys

import pytest

import foonql


@pytest.mark.parametrize("name", foonql.__all__)
def test_every_front_door_name_resolves(name):
    value = getattr(foonql, name)
    assert callable(value) or (name.isupper() and isinstance(value, (str, tuple, dict)))  # or a table, a file name


def test_unknown_names_raise():
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        foonql.nothing  # noqa: B018


def test_importing_the_package_loads_no_heavy_library():
    code = "import sys, foonql; print(sorted(m for m in ('rdflib', 'pybullet', 'scipy') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_a_script_through_the_front_door(recipes_dir):
    kb = foonql.open_kb()
    foonql.load(kb, [recipes_dir], show_progress=False)
    result, = foonql.Session(kb).run('MAKE "tomato" (sliced) GIVEN kitchen ;')
    assert result.found and result.task_tree.units[-1].motion.motion_type == "slice"
