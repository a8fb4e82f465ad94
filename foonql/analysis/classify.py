"""Utensil or ingredient: the tag that centrality tables and charts put on every object.

The rule reads an editable list, ``ontology/utensils.txt``:

1. a label listed with a leading ``!`` is an ingredient;
2. otherwise a listed label is a utensil;
3. otherwise a label whose last word is listed is a utensil (``mixing bowl``
   by ``bowl``);
4. everything else is an ingredient.

"Utensil" is meant broadly: every object that is not food (tools,
containers, cookware, appliances, wraps, furniture, the hand).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from foonql.data import ONTOLOGY, data_path
from foonql.errors import FoonValueError
from foonql.model import normalize_label

__all__ = ["UTENSILS_FILE", "KINDS", "UtensilRule", "read_utensil_rule", "utensil_rule", "object_kind"]

UTENSILS_FILE = data_path(ONTOLOGY, "utensils.txt")
KINDS = ("utensil", "ingredient")


@dataclass(frozen=True, slots=True)
class UtensilRule:
    """The utensil list: labels (or last words) of utensils, and labels that are ingredients anyway.

    >>> rule = UtensilRule(frozenset({"bowl", "tea bag"}), frozenset({"bowl of soup"}))
    >>> [rule.kind(label) for label in ("Mixing  Bowl", "bowl of soup", "tomato")]
    ['utensil', 'ingredient', 'ingredient']
    """

    utensils: frozenset[str]
    ingredients: frozenset[str] = frozenset()

    def kind(self, label: str) -> str:
        """``"utensil"`` or ``"ingredient"`` for an object label, by the rule of this module."""
        label = normalize_label(label)
        if label in self.ingredients:
            return "ingredient"
        if label in self.utensils or label.rpartition(" ")[2] in self.utensils:
            return "utensil"
        return "ingredient"


def read_utensil_rule(path: str | os.PathLike = UTENSILS_FILE) -> UtensilRule:
    """Read a utensil list: one label a line, ``!label`` for an ingredient, ``#`` comments.

    Raises
    ------
    FoonValueError
        When the file cannot be read.
    """
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as error:
        raise FoonValueError(f"cannot read the utensil list {path}: {error.strerror}") from error
    utensils: set[str] = set()
    ingredients: set[str] = set()
    for line in text.splitlines():
        entry = line.partition("#")[0].strip()
        if entry.startswith("!"):
            ingredients.add(normalize_label(entry[1:]))
        elif entry:
            utensils.add(normalize_label(entry))
    return UtensilRule(frozenset(utensils), frozenset(ingredients - {""}))


@lru_cache(maxsize=8)
def _cached_rule(path: str, mtime_ns: int) -> UtensilRule:
    return read_utensil_rule(path)


def utensil_rule(path: str | os.PathLike | None = None) -> UtensilRule:
    """The rule of ``path`` (default ``ontology/utensils.txt``), read again when the file changes."""
    path = Path(UTENSILS_FILE if path is None else path)
    try:
        mtime = path.stat().st_mtime_ns
    except OSError as error:
        raise FoonValueError(f"cannot read the utensil list {path}: {error.strerror}") from error
    return _cached_rule(str(path), mtime)


def object_kind(label: str, rule: UtensilRule | None = None) -> str:
    """``"utensil"`` or ``"ingredient"`` for an object label, by ``rule`` (default: the project list).

    >>> object_kind("cutting board"), object_kind("tea bag"), object_kind("tomato")
    ('utensil', 'ingredient', 'ingredient')
    """
    return (rule or utensil_rule()).kind(label)
