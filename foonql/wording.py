"""Words for messages: a counted noun agrees with its number; a character is named.

>>> counted(1, "unit"), counted(2, "unit"), counted(0, "new object node"), counted(1, "match", "matches")
('1 unit', '2 units', '0 new object nodes', '1 match')
>>> character_name("\\x0b"), character_name("\\u2028"), character_name("é")
('a vertical tab (U+000B)', 'a line separator (U+2028)', 'latin small letter e with acute (U+00E9)')
"""

from __future__ import annotations

import unicodedata

__all__ = ["counted", "character_name"]


def counted(count: int, noun: str, plural: str | None = None) -> str:
    """``"1 unit"``, ``"3 units"``: ``count`` and ``noun``, plural (``noun + "s"`` or ``plural``) unless 1."""
    return f"{count} {noun if count == 1 else plural or noun + 's'}"


_SPACES = {"\x0b": "a vertical tab", "\x0c": "a form feed", "\x85": "a next-line character",
           "\xa0": "a no-break space", "\u2028": "a line separator", "\u2029": "a paragraph separator",
           "\u200b": "a zero-width space", "\ufeff": "a byte-order mark", "\x00": "a NUL character"}


def character_name(char: str) -> str:
    """``char`` named for a message, with its code point: ``"a form feed (U+000C)"``."""
    name = _SPACES.get(char) or unicodedata.name(char, "").lower() or "a control character"
    return f"{name} (U+{ord(char):04X})"
