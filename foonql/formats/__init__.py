"""File formats: FOON text and three FOON JSON dialects to and from the model.

Each format has networkx's four functions (``parse_*`` from text, ``read_*``
from a path, ``generate_*`` to text, ``write_*`` to a path) and a
``validate_*`` that reports every problem; kitchen files (object nodes) and
cost files (motion type -> cost) have their readers too; :func:`read_subgraph` and
:func:`check_foon` pick the format from a file's suffix.
"""

from foonql.formats.costs import parse_cost_table, read_cost_table
from foonql.formats.kitchen import generate_kitchen, parse_kitchen, read_kitchen, write_kitchen
from foonql.formats._files import FOON_SUFFIXES, check_foon, iter_foon_files, read_subgraph
from foonql.formats.fga_json import (
    generate_fga_json,
    parse_fga_json,
    read_fga_json,
    validate_fga_json,
    write_fga_json,
)
from foonql.formats.foon_json import (
    generate_foon_json,
    parse_foon_json,
    read_foon_json,
    validate_foon_json,
    write_foon_json,
)
from foonql.formats.foon_txt import generate_foon, parse_foon, read_foon, validate_foon, write_foon
from foonql.formats.ttg_json import (
    generate_ttg_json,
    parse_ttg_json,
    read_ttg_json,
    validate_ttg_json,
    write_ttg_json,
)

__all__ = [
    "FOON_SUFFIXES",
    "check_foon",
    "generate_fga_json",
    "generate_foon",
    "generate_foon_json",
    "generate_kitchen",
    "generate_ttg_json",
    "iter_foon_files",
    "parse_fga_json",
    "parse_foon",
    "parse_foon_json",
    "parse_kitchen",
    "parse_cost_table",
    "read_foon",
    "read_foon_json",
    "read_kitchen",
    "read_cost_table",
    "parse_ttg_json",
    "read_fga_json",
    "read_ttg_json",
    "read_subgraph",
    "validate_fga_json",
    "validate_foon",
    "validate_foon_json",
    "validate_ttg_json",
    "write_fga_json",
    "write_foon",
    "write_foon_json",
    "write_kitchen",
    "write_ttg_json",
]
