"""The main index: every object, state and motion label of a set of subgraphs with one id each.

The consistency parser of the FOON paper [1]_ keeps "a main index of every
object, state and motion label with its id". Ids are chosen so that they
stay stable (docs/normalize.md, "How ids are chosen"):

1. A label of a base index (a previous run's ``index.tsv``) keeps its id.
2. Other labels, the most frequent first (ties: the first seen), take the
   id they carry most often in the inputs (ties: the first seen) that no
   label has taken yet, else their next most frequent one.
3. Labels left without an id get new ones after the largest id taken:
   first those written with ids (O, S and M lines), in the order first
   seen, then object labels that occur only in ingredient lists or as
   related objects (``{...}``, ``[...]``), which files write without ids.

So ids already consistent are kept as they are, and normalising the output
again assigns the same ids.

References
----------
.. [1] D. Paulius, Y. Huang, R. Milton, W. D. Buchanan, J. Sam and Y. Sun,
   "Functional Object-Oriented Network for Manipulation Learning", IROS 2016,
   section "Merging Subgraphs".
"""

from __future__ import annotations

import os
from collections import Counter
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from foonql.model import Subgraph, normalize_label
from foonql.normalize._tsv import TsvText, as_text, read_tsv_text, tsv_line

if TYPE_CHECKING:
    from foonql.normalize.aliases import Aliases

__all__ = [
    "OBJECT",
    "STATE",
    "MOTION",
    "KINDS",
    "INDEX_HEADER",
    "Occurrence",
    "LabelIndex",
    "iter_labels",
    "build_label_index",
    "parse_index",
    "read_index",
    "generate_index",
    "write_index",
]

OBJECT, STATE, MOTION = "object", "state", "motion"
KINDS = (OBJECT, STATE, MOTION)
INDEX_HEADER = ("kind", "id", "label", "count")


@dataclass(frozen=True, slots=True)
class Occurrence:
    """One label as it occurs in a file: its kind, label and id, and whether a file can write its id.

    Ingredients and related objects are object labels without an id
    (``has_id_field`` is False); O, S and M lines have an id field.
    """

    kind: str
    label: str
    label_id: int | None
    has_id_field: bool = True


def iter_labels(subgraph: Subgraph) -> Iterator[Occurrence]:
    """Every label occurrence of ``subgraph`` in file order: per unit its inputs, motion, outputs.

    An object yields its label, then for each state the state label, its
    ingredients (sorted) and its related object.
    """
    for unit in subgraph.units:
        for refs in (unit.inputs, None, unit.outputs):
            if refs is None:
                yield Occurrence(MOTION, unit.motion.motion_type, unit.motion.motion_id)
                continue
            for ref in refs:
                node = ref.node
                yield Occurrence(OBJECT, node.label, node.object_id)
                for state in node.states:
                    yield Occurrence(STATE, state.label, state.state_id)
                    for item in sorted(state.ingredients):
                        yield Occurrence(OBJECT, item, None, False)
                    if state.related:
                        yield Occurrence(OBJECT, state.related, None, False)


@dataclass(slots=True)
class LabelIndex:
    """Labels and their ids, per kind (``object``, ``state``, ``motion``), with occurrence counts.

    ``ids[kind]`` maps each label to its id, in id order; ``counts[kind]``
    how often each label occurs in the inputs the index was built from.
    """

    ids: dict[str, dict[str, int]] = field(default_factory=lambda: {kind: {} for kind in KINDS})
    counts: dict[str, Counter] = field(default_factory=lambda: {kind: Counter() for kind in KINDS})

    def id_of(self, kind: str, label: str) -> int:
        """The id of ``label``; KeyError when the index does not hold it."""
        return self.ids[kind][label]

    def __len__(self) -> int:
        return sum(len(labels) for labels in self.ids.values())


def _assign(seen: dict[str, Counter], counts: Counter, id_field: set[str], base: dict[str, int]) -> dict[str, int]:
    """The ids of one kind, by the three rules of the module docstring."""
    ids = dict(base)
    taken = {number: label for label, number in base.items()}
    first_seen = {label: order for order, label in enumerate(seen)}
    pending = []
    for label in sorted((label for label in seen if label not in ids), key=lambda item: (-counts[item], first_seen[item])):
        candidates = sorted(seen[label], key=lambda number: -seen[label][number])
        number = next((number for number in candidates if number not in taken), None)
        if number is None:
            pending.append(label)
        else:
            ids[label] = number
            taken[number] = label
    pending.sort(key=lambda label: (label not in id_field, first_seen[label]))
    next_id = max(taken, default=-1) + 1
    for label in pending:
        ids[label] = next_id
        next_id += 1
    return dict(sorted(ids.items(), key=lambda item: item[1]))


def build_label_index(subgraphs: Iterable[Subgraph], *, aliases: Aliases | None = None,
                base: LabelIndex | None = None) -> LabelIndex:
    """The index of every label of ``subgraphs``, after ``aliases``, keeping the ids of ``base``.

    Parameters
    ----------
    subgraphs : iterable of Subgraph
        The inputs, in the order their labels are "first seen".
    aliases : Aliases, optional
        Labels to replace by their canonical label first; an alias's ids
        count as ids its canonical label carries.
    base : LabelIndex, optional
        An earlier index whose labels keep their ids (and stay in the index).

    Examples
    --------
    >>> from foonql.formats import parse_foon
    >>> sub = parse_foon("O5\\tegg\\t1\\nS2\\twhole\\nM7\\tcrack\\nO\\tegg\\t0\\nS3\\tcracked\\n//")
    >>> build_label_index([sub]).ids
    {'object': {'egg': 5}, 'state': {'whole': 2, 'cracked': 3}, 'motion': {'crack': 7}}
    """
    index = LabelIndex()
    seen: dict[str, dict[str, Counter]] = {kind: {} for kind in KINDS}
    id_field: dict[str, set[str]] = {kind: set() for kind in KINDS}
    for subgraph in subgraphs:
        for occurrence in iter_labels(subgraph):
            kind = occurrence.kind
            label = aliases.canonical(kind, occurrence.label) if aliases else occurrence.label
            index.counts[kind][label] += 1
            numbers = seen[kind].setdefault(label, Counter())
            if occurrence.label_id is not None:
                numbers[occurrence.label_id] += 1
            if occurrence.has_id_field:
                id_field[kind].add(label)
    for kind in KINDS:
        index.ids[kind] = _assign(seen[kind], index.counts[kind], id_field[kind], base.ids[kind] if base else {})
    return index


def parse_index(lines: str | Iterable[str], source: str = "<string>") -> LabelIndex:
    """Parse the text of an index file (see :func:`generate_index`).

    Raises
    ------
    FoonFormatError
        For a missing header, an unknown kind, an id or count that is not
        a number, or a label or id listed twice for one kind.
    """
    tsv = TsvText(as_text(lines), source)
    index = LabelIndex()
    numbers: dict[str, set[int]] = {kind: set() for kind in KINDS}
    for lineno, fields in tsv.rows(INDEX_HEADER):
        if len(fields) != len(INDEX_HEADER):
            raise tsv.error(lineno, min(len(fields), 3), f"expected {len(INDEX_HEADER)} fields "
                            f"({tsv_line(INDEX_HEADER)}), found {len(fields)}")
        kind, number, label, count = fields
        if kind not in KINDS:
            raise tsv.error(lineno, 0, f"expected a kind ({', '.join(KINDS)}), found {kind!r}")
        for position, text in ((1, number), (3, count)):
            if not (text.isascii() and text.isdigit()):
                raise tsv.error(lineno, position, f"expected a number, found {text!r}")
        label = normalize_label(label)
        if not label:
            raise tsv.error(lineno, 2, "expected a label, found an empty field")
        if label in index.ids[kind]:
            raise tsv.error(lineno, 2, f"the {kind} label {label!r} is listed twice")
        if int(number) in numbers[kind]:
            raise tsv.error(lineno, 1, f"the {kind} id {number} is listed twice")
        numbers[kind].add(int(number))
        index.ids[kind][label] = int(number)
        index.counts[kind][label] = int(count)
    return index


def read_index(path: str | os.PathLike) -> LabelIndex:
    """Read the index file at ``path``."""
    tsv = read_tsv_text(path)
    return parse_index(tsv.text, tsv.source)


def generate_index(index: LabelIndex) -> Iterator[str]:
    """Yield the lines of the index file: a header, then ``kind, id, label, count`` by kind and id.

    >>> index = LabelIndex({"object": {"egg": 5}, "state": {}, "motion": {"crack": 7}},
    ...                    {"object": Counter(egg=2), "state": Counter(), "motion": Counter(crack=1)})
    >>> print("\\n".join(generate_index(index)).replace("\\t", " | "))
    kind | id | label | count
    object | 5 | egg | 2
    motion | 7 | crack | 1
    """
    yield tsv_line(INDEX_HEADER)
    for kind in KINDS:
        for label, number in sorted(index.ids[kind].items(), key=lambda item: item[1]):
            yield tsv_line((kind, number, label, index.counts[kind][label]))


def write_index(index: LabelIndex, path: str | os.PathLike) -> None:
    """Write the index file (UTF-8, LF line ends)."""
    with open(path, "w", encoding="utf-8", newline="\n") as file:
        file.writelines(line + "\n" for line in generate_index(index))
