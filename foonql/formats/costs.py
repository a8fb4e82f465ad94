"""Cost files: a JSON object of motion type -> the cost of one unit of that motion.

``COSTS name FROM "file" ;`` and ``MAKE ... COSTS FROM "file"`` read one; the
query compiler checks the motion types and the costs.

>>> parse_cost_table('{"pour": 2, "chop": 0.5}')
{'pour': 2, 'chop': 0.5}
"""

from __future__ import annotations

import os
from pathlib import Path

from foonql.errors import FoonFormatError, Span
from foonql.formats._common import read_text
from foonql.formats.kitchen import json_document

__all__ = ["parse_cost_table", "read_cost_table"]


def parse_cost_table(text: str, source: str = "<string>") -> dict[str, object]:
    """The JSON object of a cost file's ``text``, motion type -> cost, unchecked.

    Raises
    ------
    FoonFormatError
        When the text is not JSON, or not a JSON object.
    """
    table = json_document(text, source)
    if not isinstance(table, dict):
        raise FoonFormatError("a cost file holds a JSON object of motion type -> cost",
                              Span.at(text, 0, 1, source), text)
    return table


def read_cost_table(path: str | os.PathLike) -> dict[str, object]:
    """The JSON object of the cost file at ``path`` (see :func:`parse_cost_table`)."""
    path = Path(path)
    return parse_cost_table(read_text(path), path.name)
