"""Words for messages: a counted noun agrees with its number.

>>> counted(1, "unit"), counted(2, "unit"), counted(0, "new object node"), counted(1, "match", "matches")
('1 unit', '2 units', '0 new object nodes', '1 match')
"""

from __future__ import annotations

__all__ = ["counted"]


def counted(count: int, noun: str, plural: str | None = None) -> str:
    """``"1 unit"``, ``"3 units"``: ``count`` and ``noun``, plural (``noun + "s"`` or ``plural``) unless 1."""
    return f"{count} {noun if count == 1 else plural or noun + 's'}"
