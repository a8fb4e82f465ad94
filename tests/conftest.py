"""Shared fixtures: the packaged FOON-111 dataset and the embedded recipes (nothing outside the checkout)."""

from __future__ import annotations

from pathlib import Path

import pytest

from foonql.kb import dataset_dir
from foonql.kb import recipes_dir as packaged_recipes_dir

FOON111 = dataset_dir("foon-111")
RECIPES = packaged_recipes_dir()


def foon111_files() -> list[Path]:
    """The 111 FOON text files of the packaged dataset, sorted by name."""
    return sorted(FOON111.glob("*.txt"))


@pytest.fixture(scope="session")
def foon111_dir() -> Path:
    return FOON111


@pytest.fixture(scope="session")
def recipes_dir() -> Path:
    return RECIPES
