"""``LIKE`` patterns: the same answers as the regular expression they replaced, in linear time."""

from __future__ import annotations

import re

from hypothesis import given, settings
from hypothesis import strategies as st

from foonql.query.like import like_matcher


def _by_regex(pattern: str, text: str) -> bool:
    """The definition: ``%`` any run, ``_`` any one character, the rest itself, any case, the whole text."""
    body = "".join(".*" if char == "%" else "." if char == "_" else re.escape(char) for char in pattern)
    return re.fullmatch(body, text, re.IGNORECASE | re.DOTALL) is not None


@settings(max_examples=500, deadline=None)
@given(st.text(alphabet="ab%_", max_size=8), st.text(alphabet="abAB", max_size=10))
def test_like_answers_as_the_regular_expression(pattern, text):
    assert like_matcher(pattern)(text) == _by_regex(pattern, text)


def test_issue_15s_patterns_are_answered():
    """``"%%%%%%%%%%%%z"`` took the regular expression 11 s on a long label (14 `%`: 84 s)."""
    for percents in (12, 14, 40):
        matches = like_matcher("%" * percents + "z")
        assert not matches("a" * 5000) and matches("a" * 5000 + "z")
    spread = like_matcher("%a%" * 30 + "z")
    assert spread("a" * 5000 + "z") and not spread("a" * 29 + "z") and not spread("b" * 5000)


def test_underscores_and_case():
    assert like_matcher("t_m%TO")("tomato") and like_matcher("%Ö%")("crème brûlée ö")
    assert not like_matcher("_")("") and like_matcher("%")("") and not like_matcher("a_")("a")
