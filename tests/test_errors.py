"""foonql/errors.py: long values in messages are shortened in one place, with an ellipsis and their length,
whichever reader, statement or command quotes them."""

from __future__ import annotations

import pytest

import foonql
from foonql.cli import main
from foonql.errors import (FoonFormatError, FoonqlError, FoonValueError, NoTaskTreeError, QuerySyntaxError, Span,
                           shorten, shorten_values)
from foonql.formats import check_foon

LONG = "x" * 5000


def _longest_word(message: str) -> int:
    return max(len(word) for line in message.splitlines() for word in line.split())


def test_shorten_keeps_short_values_and_cuts_long_ones_to_their_ends_with_the_length():
    assert shorten("tomato") == "tomato"
    cut = shorten("a" * 60 + "b" * 4940)
    assert cut.startswith("a" * 40) and cut.endswith("b" * 25 + " (5,000 characters)") and "..." in cut
    assert len(cut) < 110


@pytest.mark.parametrize("message", [
    f"no such file or folder: /data/{LONG}.txt",
    f"no object node is `{LONG}`",
    f"no object node is `{'tomato ' * 700}`; did you mean `egg`?",
    f"unexpected key '{LONG}'",
    f'no such state "{LONG}" here',
    f"an id of {'9' * 5000} digits",
])
def test_every_long_value_of_a_message_is_shortened_and_the_rest_kept(message):
    short = shorten_values(message)
    assert len(short) < 200 and " characters)" in short and "..." in short
    assert short.split()[0] == message.split()[0]
    if message.endswith("`egg`?"):
        assert short.endswith("(4,900 characters); did you mean `egg`?")


def test_short_messages_and_apostrophes_are_left_alone():
    message = "the script's folder holds 'soup' and the session's kitchen"
    assert shorten_values(message) == message
    assert shorten_values(f"{message} {'y' * 50}") == f"{message} {'y' * 50}"


@pytest.mark.parametrize("error", [FoonqlError(f"bad {LONG}"), FoonValueError(f"bad `{LONG}`"),
                                   NoTaskTreeError(f"no unit makes {LONG}", ("x",))])
def test_every_error_of_the_tree_shortens_its_message(error):
    assert len(str(error)) < 150 and "(5,0" in str(error)


def test_an_error_at_a_text_shortens_its_message_and_source_but_keeps_its_snippet_windowed():
    text = f'MAKE "{LONG}" ;'
    error = QuerySyntaxError(f"no node `{LONG}`", Span.at(text, 5, len(text) - 2, f"/{LONG}.fql"), text)
    head, line, caret = str(error).splitlines()
    assert len(head) < 250 and head.count("(5,0") == 2 and head.endswith(".fql (5,005 characters):1:6: no node "
                                                                          "`" + shorten(LONG)[:-19] + "` "
                                                                          "(5,000 characters)")
    assert error.message.startswith("no node `x") and len(error.message) < 120
    assert len(line) < 110 and len(caret) < 110


def test_a_foon_file_with_a_5000_character_related_object_is_refused_in_a_short_message(tmp_path):
    path = tmp_path / "long.txt"
    path.write_text(f"O1\tegg\t1\nS1\twhole\nM1\tcrack\t0:01\t0:02\nO2\tegg\t0\nS2\tin\t[{LONG}\n//\n",
                    encoding="utf-8")
    errors, _ = check_foon(path)
    assert isinstance(errors[0], FoonFormatError) and _longest_word(str(errors[0])) < 110
    assert "(5,001 characters)" in str(errors[0]).splitlines()[0]


def test_a_foon_warning_quoting_a_5000_character_time_is_short(tmp_path):
    path = tmp_path / "times.txt"
    path.write_text(f"O1\tegg\t1\nS1\twhole\nM1\tcrack\t<0:01,{LONG}\nO2\tegg\t0\nS2\tcracked\n//\n",
                    encoding="utf-8")
    errors, warnings = check_foon(path)
    assert not errors and len(warnings) == 2 and all(_longest_word(warning) < 110 for warning in warnings)
    assert all(len(warning) < 300 for warning in warnings)


def test_foonql_quotes_a_5000_character_label_shortened(tmp_path):
    with pytest.raises(FoonqlError) as caught:
        foonql.Session(base_dir=tmp_path).run(f'MAKE "{LONG}" GIVEN kitchen ;', "q.fql")
    assert "(5,000 characters)" in str(caught.value) and _longest_word(str(caught.value)) < 110


def test_the_command_line_shortens_a_5000_character_path_of_a_failing_file_operation(tmp_path, capsys):
    assert main(["check", str(tmp_path / f"{LONG}.txt")]) == 1
    err = capsys.readouterr().err
    assert err.startswith("foonql: ") and "characters)" in err and len(err) < 300, err


def test_the_command_line_shortens_a_5000_character_option_in_a_usage_error(capsys):
    with pytest.raises(SystemExit):
        main(["stats", f"--{LONG}"])
    err = capsys.readouterr().err
    assert "(5,002 characters)" in err and _longest_word(err) < 110
