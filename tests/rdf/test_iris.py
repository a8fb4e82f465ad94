"""foonql/rdf/iris.py and the caches of the layers a load runs through: every cache is bounded, so that a
long-running process (the TUI, a session, a fuzz run of 10,000 files) does not grow with what it has seen."""

from __future__ import annotations

import functools
import importlib

import pytest

from foonql.model import ObjectNode, State
from foonql.rdf.iris import node_hash


@pytest.mark.parametrize("module", ["foonql.rdf.iris", "foonql.rdf.convert", "foonql.model.nodes",
                                    "foonql.query.notation", "foonql.analysis.classify"])
def test_every_cache_is_bounded(module):
    caches = {name: value for name, value in vars(importlib.import_module(module)).items()
              if isinstance(value, functools._lru_cache_wrapper)}
    assert caches and all(value.cache_info().maxsize is not None for value in caches.values()), caches


def test_a_node_hash_is_its_level_3_key_s_whatever_the_cache_holds():
    egg = ObjectNode("egg", (State("whole"),))
    first = node_hash(egg)
    for count in range(3000):
        node_hash(ObjectNode(f"egg {count}", (State("whole"),)))
    assert node_hash(ObjectNode("egg", (State("whole"),))) == first and len(first) >= 16
