"""The motion library: loading, aliases, regeneration bit for bit."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import numpy as np
import pytest

from foonql.errors import MotionError
from foonql.motion import MOTION_SPECS, load_library, load_model, motions_dir, regenerate_motion
from foonql.motion.library import MotionLibrary, refit_motion
from tests.motion.stored_files import assert_same_motion_files

LIBRARY = Path(__file__).resolve().parents[2] / "motions"


def test_the_library_holds_a_model_per_demonstrated_type():
    library = load_library(LIBRARY)
    assert library.types == tuple(sorted(MOTION_SPECS))
    for model in library:
        assert model.length == 500 and model.n_trials == 20
        assert np.all(model.explained >= 0.95)


def test_the_default_folder_is_the_packaged_motions(monkeypatch, tmp_path):
    monkeypatch.delenv("FOONQL_MOTIONS", raising=False)
    assert motions_dir().resolve() == LIBRARY
    monkeypatch.setenv("FOONQL_MOTIONS", str(tmp_path))
    assert motions_dir() == tmp_path


@pytest.mark.parametrize("label, expected", [
    ("chop", "chop"), ("slice", "chop"), ("Cut", "chop"), ("dice", "chop"),
    ("stir", "stir"), ("mix", "mix"), ("whisk", "mix"), ("pick-and-place", "pick-and-place"),
    ("Pick  and place", "pick-and-place"), ("pour", "pour"), ("season", "sprinkle"),
])
def test_labels_and_aliases_find_their_model(label, expected):
    library = load_library(LIBRARY)
    assert library.resolve(label) == expected
    assert library.lookup(label).motion_type == expected
    assert label in library


def test_a_type_without_a_model_has_a_reason():
    library = load_library(LIBRARY)
    assert library.get("crack") is None and "crack" not in library
    with pytest.raises(MotionError, match=r"No motion model for 'crack'; the library has chop, mix"):
        library.lookup("crack")


def test_two_models_claiming_one_label_are_refused():
    pour = load_model(LIBRARY / "pour")
    chop = load_model(LIBRARY / "chop")
    clash = dataclasses.replace(chop, aliases=("drain",))
    with pytest.raises(MotionError, match="The label 'drain' names both"):
        MotionLibrary({"pour": pour, "chop": clash})


def test_an_empty_or_missing_folder(tmp_path):
    assert len(load_library(tmp_path)) == 0
    with pytest.raises(MotionError, match="no such motion library folder"):
        load_library(tmp_path / "missing")


def test_regenerating_one_type_reproduces_the_library(tmp_path):
    regenerate_motion("sprinkle", tmp_path)
    assert_same_motion_files(tmp_path / "sprinkle", LIBRARY / "sprinkle")


def test_refit_with_other_settings_and_unknown_settings(tmp_path):
    shutil.copytree(LIBRARY / "sprinkle", tmp_path / "sprinkle")
    model = refit_motion("sprinkle", tmp_path, n_harmonics=3, length=200)
    assert model.n_harmonics.tolist() == [3] * 6 and model.length == 200
    assert load_library(tmp_path).lookup("season").length == 200
    with pytest.raises(MotionError, match="Unknown fit settings: speed"):
        refit_motion("sprinkle", tmp_path, speed=2)
    with pytest.raises(MotionError, match="no demonstrations of 'pour'"):
        refit_motion("pour", tmp_path)
