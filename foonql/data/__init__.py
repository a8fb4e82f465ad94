"""foonql's packaged data, found with :mod:`importlib.resources` wherever foonql is installed.

The repository keeps its data at its top: ``ontology/`` (vocabulary, SHACL shapes, the
utensil list), ``recipes/`` (the embedded knowledge base), ``motions/`` (the motion library)
and ``datasets/`` (FOON-111). In a checkout this package holds links to those folders; a
wheel carries copies of them here, so an installed foonql needs nothing beside it.

>>> (data_path("ontology") / "foon.ttl").is_file()
True
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from foonql.errors import FoonqlError

__all__ = ["data_path", "ONTOLOGY", "RECIPES", "MOTIONS", "DATASETS"]

ONTOLOGY = "ontology"
RECIPES = "recipes"
MOTIONS = "motions"
DATASETS = "datasets"


def data_path(*parts: str) -> Path:
    """The path of a packaged data file or folder: ``data_path("ontology", "foon.ttl")``.

    Raises :class:`~foonql.errors.FoonqlError` when the installation lacks it
    (a wheel built without its data, or a checkout whose links were not kept).
    """
    root = files(__name__)
    path = Path(str(root.joinpath(*parts)))
    if not path.exists():
        raise FoonqlError(f"foonql's packaged data has no {'/'.join(parts)} (looked in {root}); "
                         "reinstall foonql, or in a checkout restore the links in foonql/data/")
    return path
