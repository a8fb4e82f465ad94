"""SQL ``LIKE`` patterns matched in time linear in the text for a given pattern.

A pattern is cut at its ``%`` into pieces; ``_`` in a piece is any one
character. The first piece must start the text, the last must end it, and
each piece between is taken at its leftmost place after the one before: a
leftmost place never rules out a match that a later one allows, so no
backtracking is needed. A regular expression ``.*a.*b.*z`` instead backtracks
in time polynomial in the text with a degree of the number of ``%``
(``"%%%%%%%%%%%%z"`` took 11 s). Letters are compared case-insensitively,
character by character.

>>> like_matcher("%tom_to%")("Chopped TOMATO slices")
True
>>> like_matcher("a%b")("abc")
False
"""

from __future__ import annotations

from collections.abc import Callable

__all__ = ["like_matcher"]


def _fold(text: str) -> str:
    """``text`` lower-cased one character to one character (so ``_`` still means one)."""
    return "".join(low if len(low := char.lower()) == 1 else char for char in text)


def _piece_at(piece: str, text: str, at: int) -> bool:
    """Does ``piece`` (``_`` any character) match ``text`` at offset ``at``?"""
    if at + len(piece) > len(text):
        return False
    return all(want == "_" or want == text[at + index] for index, want in enumerate(piece))


def _find(piece: str, text: str, start: int) -> int:
    """The leftmost offset from ``start`` where ``piece`` matches ``text``, or -1."""
    if "_" not in piece:
        return text.find(piece, start)
    anchor = max(piece.split("_"), key=len)  # the longest literal run narrows the candidates
    shift = piece.index(anchor)
    if not anchor:
        return start if start + len(piece) <= len(text) else -1
    found = text.find(anchor, start + shift)
    while found != -1:
        if _piece_at(piece, text, found - shift):
            return found - shift
        found = text.find(anchor, found + 1)
    return -1


def like_matcher(pattern: str) -> Callable[[str], bool]:
    """A test of whether a whole text matches the ``LIKE`` ``pattern`` (``%`` any run, ``_`` one), any case."""
    pieces = _fold(pattern).split("%")
    if len(pieces) == 1:
        only = pieces[0]
        return lambda text: len(text) == len(only) and _piece_at(only, _fold(text), 0)
    first, middle, last = pieces[0], [piece for piece in pieces[1:-1] if piece], pieces[-1]

    def match(text: str) -> bool:
        text = _fold(text)
        if len(text) < len(first) + len(last) or not _piece_at(first, text, 0):
            return False
        at, end = len(first), len(text) - len(last)
        if not _piece_at(last, text, end):
            return False
        for piece in middle:
            found = _find(piece, text, at)
            if found == -1 or found + len(piece) > end:
                return False
            at = found + len(piece)
        return True

    return match
