"""The categories file of FOON-GEN: which category each object label stands as, derived from WordNet.

One label a line, tab-separated like the alias file
(:mod:`foonql.normalize.aliases`)::

    # label     category          synset of the category
    carrot      root vegetable    root_vegetable.n.01
    bowl        vessel            vessel.n.03

The third field is optional (where the category came from). Labels compare
as the FOON readers compare them (trimmed, case-folded); ``#`` lines and
blank lines are comments. Categories are one flat level: a label that names
a category is not given another one (``sauce`` cannot be a category and
stand as ``condiment``), a label is given one category only, and never
itself. ``foonql generalise -o FILE`` writes the derived file for the user
to edit; ``--categories FILE`` makes FoonQL's ``WITH GENERALISATION`` and
the benchmark use it.

Deriving categories (:func:`derive_categories`): each label stands for the
WordNet sense :class:`~foonql.normalize.similarity.Similarity` chose for it
(the senses file decides, when given); its category is the nearest hypernym
of that sense (1 to ``max_distance`` links up, ties to the deeper one, then
by name) that is at least ``min_depth`` deep (so never ``food`` or
``artifact``) and is a hypernym of the sense of at least one other label of
the network: a category groups labels the network has. A label whose own
sense is a category of others stands as that category too (``sugar`` and
``brown sugar`` both as ``sugar``); a category is named by its synset's first
lemma (``root_vegetable.n.01`` -> ``root vegetable``), or by the synset's
name when two categories would share a lemma.
"""

from __future__ import annotations

import os
from collections import defaultdict
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field

from foonql.model import FunctionalUnit, Subgraph, normalize_label
from foonql.normalize._tsv import TsvText, as_text, read_tsv_text, tsv_line
from foonql.normalize.index import OBJECT, iter_labels
from foonql.normalize.similarity import Similarity, default_similarity, read_senses
from foonql.normalize.wordnet import Sense, open_wordnet

__all__ = [
    "MIN_DEPTH",
    "MAX_DISTANCE",
    "Categories",
    "category_line",
    "parse_categories",
    "read_categories",
    "generate_categories",
    "write_categories",
    "derive_categories",
    "network_categories",
    "categories_for",
]

MIN_DEPTH = 7
"""The least depth of a category synset (``vegetable.n.01`` is 7, ``food.n.02`` 5, ``artifact.n.01`` 5)."""
MAX_DISTANCE = 3
"""The most hypernym links from a label's sense up to its category."""


@dataclass(frozen=True, slots=True)
class Categories:
    """Object label -> category, and the synset each category came from (where known).

    >>> categories = parse_categories("carrot\\tvegetable\\nzucchini\\tvegetable\\tvegetable.n.01")
    >>> categories.category("Carrot"), categories.category("salt"), categories.synsets
    ('vegetable', 'salt', {'vegetable': 'vegetable.n.01'})
    """

    mapping: dict[str, str] = field(default_factory=dict)
    synsets: dict[str, str] = field(default_factory=dict)
    origin: str = field(default="", compare=False)
    """Where they came from: the file's name, or how they were derived."""

    def category(self, label: str) -> str:
        """The category ``label`` stands as (``label`` itself when it has none)."""
        label = normalize_label(label)
        return self.mapping.get(label, label)

    def members(self) -> dict[str, list[str]]:
        """Each category with its labels, sorted."""
        found: dict[str, list[str]] = defaultdict(list)
        for label, category in sorted(self.mapping.items()):
            found[category].append(label)
        return dict(sorted(found.items()))

    def __iter__(self) -> Iterator[tuple[str, str]]:
        return iter(sorted(self.mapping.items()))

    def __len__(self) -> int:
        return len(self.mapping)


def category_line(label: str, category: str, synset: str | None = None) -> str:
    """The line of the categories file that makes ``label`` stand as ``category``."""
    return tsv_line((label, category) if synset is None else (label, category, synset))


def parse_categories(lines: str | Iterable[str], source: str = "<string>") -> Categories:
    """Parse the text of a categories file.

    Raises
    ------
    FoonFormatError
        At the first bad line: not 2 or 3 fields, an empty label or
        category, a label as its own category, a label given two
        categories, or a category that is itself given a category.
    """
    tsv = TsvText(as_text(lines), source)
    mapping: dict[str, str] = {}
    synsets: dict[str, str] = {}
    where: dict[str, int] = {}
    for lineno, fields in tsv.rows():
        if len(fields) not in (2, 3):
            raise tsv.error(lineno, min(len(fields), 3), "expected 2 or 3 fields separated by tabs "
                            f"(label, category, synset), found {len(fields)}")
        label, category = normalize_label(fields[0]), normalize_label(fields[1])
        for position, text in ((0, label), (1, category)):
            if not text:
                raise tsv.error(lineno, position, f"expected {'a label' if position == 0 else 'a category'}, "
                                "found an empty field")
        if label == category:
            raise tsv.error(lineno, 1, f"the label {label!r} is given as its own category")
        known = mapping.get(label)
        if known is not None and known != category:
            raise tsv.error(lineno, 1, f"the label {label!r} already stands as {known!r} "
                            f"(line {where[label]}), found {category!r}")
        mapping[label] = category
        where.setdefault(label, lineno)
        if len(fields) == 3 and fields[2]:
            synsets.setdefault(category, fields[2])
    for label, category in mapping.items():
        if category in mapping:
            raise tsv.error(where[category], 1, f"{category!r} is a category (line {where[label]}, "
                            f"for {label!r}) and cannot stand as {mapping[category]!r}")
    return Categories(mapping, synsets, source)


def read_categories(path: str | os.PathLike) -> Categories:
    """Read the categories file at ``path``."""
    tsv = read_tsv_text(path)
    return parse_categories(tsv.text, tsv.source)


def generate_categories(categories: Categories) -> Iterator[str]:
    """The lines of the categories file of ``categories``, grouped by category, with a header comment."""
    yield "# foonql categories: label<TAB>category<TAB>synset of the category (edit, then pass --categories)"
    for category, labels in categories.members().items():
        yield f"# {category}: {len(labels)} label{'s' if len(labels) != 1 else ''}"
        for label in labels:
            yield category_line(label, category, categories.synsets.get(category))


def write_categories(categories: Categories, path: str | os.PathLike) -> None:
    """Write the categories file of ``categories`` to ``path``."""
    with open(path, "w", encoding="utf-8", newline="\n") as file:
        file.writelines(f"{line}\n" for line in generate_categories(categories))


def _category_synset(sense: Sense, covers: Mapping[str, int], min_depth: int, max_distance: int) -> str | None:
    """The nearest hypernym of ``sense`` deep enough and shared with another label, or None."""
    candidates = [(distance, -depth, name) for name, (distance, depth) in sense.hypernyms.items()
                  if 1 <= distance <= max_distance and depth >= min_depth and covers[name] >= 2]
    return min(candidates)[2] if candidates else None


def derive_categories(labels: Iterable[str], sense_of: Callable[[str], Sense | None], *,
                      min_depth: int = MIN_DEPTH, max_distance: int = MAX_DISTANCE) -> Categories:
    """The category of each of ``labels`` from the WordNet hypernyms of its sense (``sense_of(label)``).

    ``sense_of`` gives a label's chosen sense, or None (the label then has
    no category); :meth:`Similarity.chosen <foonql.normalize.similarity.Similarity.chosen>`
    is the one to use. See the module's docstring for the rule.

    Examples
    --------
    >>> def sense(name, *parents):
    ...     return Sense(name, "noun.food", 1, {name: (0, 9), **{p: (i, 8 - i) for i, p in enumerate(parents, 1)}})
    >>> senses = {"carrot": sense("carrot.n.03", "root_vegetable.n.01", "vegetable.n.01"),
    ...           "potato": sense("potato.n.01", "root_vegetable.n.01", "vegetable.n.01"),
    ...           "salt": sense("salt.n.02", "flavorer.n.01")}
    >>> list(derive_categories(senses, senses.get))
    [('carrot', 'root vegetable'), ('potato', 'root vegetable')]
    """
    senses = {}
    for label in dict.fromkeys(map(normalize_label, labels)):
        sense = sense_of(label)
        if sense is not None:
            senses[label] = sense
    covers: dict[str, int] = defaultdict(int)
    for sense in senses.values():
        for name in sense.hypernyms:
            covers[name] += 1
    chosen = {label: _category_synset(sense, covers, min_depth, max_distance) for label, sense in senses.items()}
    used = {name for name in chosen.values() if name}
    # a label whose own sense is a category of others stands as that category
    chosen.update({label: sense.name for label, sense in senses.items() if sense.name in used})
    lemmas: dict[str, set[str]] = defaultdict(set)
    for name in used:
        lemmas[name.split(".")[0].replace("_", " ")].add(name)
    names = {name: lemma if len(lemmas[lemma]) == 1 else name for lemma, group in lemmas.items() for name in group}
    mapping = {label: names[name] for label, name in chosen.items() if name and names[name] != label}
    # categories stay one level: a label that names a category is not given another
    named = set(mapping.values())
    mapping = {label: category for label, category in mapping.items() if label not in named}
    named = set(mapping.values())
    synsets = {names[name]: name for name in used if names[name] in named}
    return Categories(dict(sorted(mapping.items())), dict(sorted(synsets.items())),
                      f"WordNet hypernyms, depth >= {min_depth}, at most {max_distance} links up")


def network_categories(units: Iterable[FunctionalUnit], similarity: Similarity, *,
                       min_depth: int = MIN_DEPTH, max_distance: int = MAX_DISTANCE) -> Categories:
    """The categories of every object label of ``units`` (own, ingredient, related), by ``similarity``'s senses.

    Without WordNet (``similarity.available`` False) no label has a sense, so
    there are no categories.
    """
    labels = [item.label for item in iter_labels(Subgraph("", tuple(units))) if item.kind == OBJECT]
    found = derive_categories(labels, lambda label: similarity.chosen(label).sense,
                              min_depth=min_depth, max_distance=max_distance)
    similarity.save()
    return found


def categories_for(units: Iterable[FunctionalUnit], *, categories_file: str | os.PathLike | None = None,
                   senses_file: str | os.PathLike | None = None, similarity: Similarity | None = None,
                   min_depth: int = MIN_DEPTH, max_distance: int = MAX_DISTANCE) -> Categories:
    """The categories a command uses: the file's when given, else derived for ``units`` from WordNet.

    The labels' senses are ``similarity``'s, else those a ``senses_file`` (a
    senses file of :mod:`foonql.normalize.similarity`) decides, else the
    automatic choice.
    """
    if categories_file is not None:
        return read_categories(categories_file)
    if similarity is None:
        similarity = (default_similarity() if senses_file is None
                      else Similarity(open_wordnet(), read_senses(senses_file)))
    return network_categories(units, similarity, min_depth=min_depth, max_distance=max_distance)
