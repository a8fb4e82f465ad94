"""Names a package re-exports, imported on first use (PEP 562), so that importing the package stays cheap.

>>> import foonql.analysis
>>> foonql.analysis.object_kind("tomato"), "object_kind" in dir(foonql.analysis)
('ingredient', True)
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Iterable, Mapping

__all__ = ["lazy_exports"]


def lazy_exports(package: str, homes: Mapping[str, Iterable[str]]) -> tuple[Callable, Callable, list[str]]:
    """The ``__getattr__``, ``__dir__`` and ``__all__`` of ``package`` for the names in the modules of ``homes``.

    ``homes`` maps a module to the names it defines; a name is imported from
    its module when first asked for, then kept in the package.
    """
    home_of = {name: module for module, names in homes.items() for name in names}
    namespace = sys.modules[package].__dict__

    def __getattr__(name: str):
        if name not in home_of:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(home_of[name]), name)
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        return sorted(home_of)

    return __getattr__, __dir__, list(home_of)
